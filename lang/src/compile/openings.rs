//! Step 5, openings: the stretches of each course they take, whose jambs are stopped ends.
//!
//! A course band meets an opening when their z-intervals overlap by more than the gauge rod's
//! tolerance (an edge that close to a course line counts as on it); the course is then cut
//! over the opening's whole x-span, even where the opening covers only part of the band (a sill
//! or head the gauge could not put on a course line; reported by [`super::checks`]). A jamb,
//! like a wall end, carries no joint: the edge policy lays the segment up to it flush.

use super::EPS;
use crate::diagnostic::Diagnostic;
use crate::elem::ElemRep;

/// An opening as a wall-local box, mm, clipped to the wall.
#[derive(Debug, Clone, PartialEq)]
pub struct LocalOpening {
    pub id: String,
    pub x_min: f64,
    pub x_max: f64,
    pub z_min: f64,
    pub z_max: f64,
}

impl LocalOpening {
    /// Whether the opening cuts the course with height band `[z0, z1]`: their heights overlap
    /// by more than `tolerance` (the gauge rod's; `asmc verify` uses the same contract).
    pub fn meets_band(&self, z0: f64, z1: f64, tolerance: f64) -> bool {
        self.z_max.min(z1) - self.z_min.max(z0) > tolerance
    }
}

/// The ElemRep's openings that lie in the wall, clipped to it, in the ElemRep's order. Openings
/// with impossible bounds are errors; openings outside the wall are reported and ignored.
pub fn local_openings(elem: &ElemRep, diagnostics: &mut Vec<Diagnostic>) -> Vec<LocalOpening> {
    let wall = &elem.wall;
    let mut out = Vec::with_capacity(elem.openings.len());
    for o in &elem.openings {
        let bounds = [o.x_min, o.x_max, o.z_min, o.z_max];
        if bounds.iter().any(|v| !v.is_finite()) || o.x_min >= o.x_max || o.z_min >= o.z_max {
            diagnostics.push(super::checks::bad_opening(wall, o));
            continue;
        }
        let clipped = LocalOpening {
            id: o.id.clone(),
            x_min: o.x_min.max(0.0),
            x_max: o.x_max.min(wall.length),
            z_min: o.z_min.max(0.0),
            z_max: o.z_max.min(wall.height),
        };
        if clipped.x_min >= clipped.x_max - EPS || clipped.z_min >= clipped.z_max - EPS {
            diagnostics.push(super::checks::opening_outside(wall, o));
            continue;
        }
        out.push(clipped);
    }
    out
}

/// The x-spans `[x0, x1]` cut out of the course band `[z0, z1]` (see
/// [`LocalOpening::meets_band`]), merged where openings touch or overlap, in increasing x.
/// `out` is cleared first.
pub fn course_cuts(openings: &[LocalOpening], z0: f64, z1: f64, tolerance: f64, out: &mut Vec<(f64, f64)>) {
    out.clear();
    out.extend(
        openings
            .iter()
            .filter(|o| o.meets_band(z0, z1, tolerance))
            .map(|o| (o.x_min, o.x_max)),
    );
    merge_spans(out);
}

/// The stretches of `(from, to)` that no span of `spans` (sorted by start) covers, wider than
/// `min_width`, in x order.
pub fn free_stretches(
    (from, to): (f64, f64),
    spans: &[(f64, f64)],
    min_width: f64,
) -> impl Iterator<Item = (f64, f64)> + '_ {
    let ends = spans.iter().copied().chain(std::iter::once((to, to)));
    ends.scan(from, move |cursor, (x0, x1)| {
        let stretch = (*cursor, x0.min(to));
        *cursor = cursor.max(x1);
        Some(stretch)
    })
    .filter(move |&(a, b)| b > a + min_width)
}

/// Sorts x-spans and merges those that touch or overlap.
pub fn merge_spans(out: &mut Vec<(f64, f64)>) {
    out.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let mut merged = 0;
    for i in 0..out.len() {
        if merged > 0 && out[i].0 <= out[merged - 1].1 + EPS {
            out[merged - 1].1 = out[merged - 1].1.max(out[i].1);
        } else {
            out[merged] = out[i];
            merged += 1;
        }
    }
    out.truncate(merged);
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::codes::Code;

    #[test]
    fn openings_are_clipped_to_the_wall_and_those_outside_it_ignored() {
        let mut elem: ElemRep = serde_json::from_str(
            r#"{"wall": {"id": "W", "name": null, "ifc_class": "IfcWall", "origin": [0, 0, 0],
                "x_axis": [1, 0, 0], "y_axis": [0, 1, 0], "z_axis": [0, 0, 1],
                "length": 2000, "height": 1000, "thickness": 115}, "openings": []}"#,
        )
        .unwrap();
        let opening = |id: &str, x_min: f64, x_max: f64| crate::elem::Opening {
            id: id.into(),
            name: None,
            filling: None,
            x_min,
            x_max,
            z_min: -50.0,
            z_max: 800.0,
        };
        elem.openings = vec![
            opening("A", -100.0, 300.0),
            opening("B", 2500.0, 2600.0),
            opening("C", 900.0, 800.0),
        ];
        let mut diagnostics = Vec::new();
        let local = local_openings(&elem, &mut diagnostics);
        assert_eq!(local.len(), 1);
        assert_eq!(
            (local[0].x_min, local[0].x_max, local[0].z_min),
            (0.0, 300.0, 0.0)
        );
        let codes: Vec<Code> = diagnostics.iter().map(|d| d.code).collect();
        assert_eq!(codes, vec![Code::W0518, Code::E0517]);
    }

    #[test]
    fn touching_openings_merge_into_one_cut() {
        let o = |x_min: f64, x_max: f64| LocalOpening {
            id: "o".into(),
            x_min,
            x_max,
            z_min: 0.0,
            z_max: 2000.0,
        };
        let mut cuts = Vec::new();
        course_cuts(
            &[o(2000.0, 2500.0), o(1000.0, 2000.0), o(3000.0, 3100.0)],
            0.0,
            71.0,
            3.0,
            &mut cuts,
        );
        assert_eq!(cuts, vec![(1000.0, 2500.0), (3000.0, 3100.0)]);
        course_cuts(&[o(2000.0, 2500.0)], 2000.0, 2071.0, 3.0, &mut cuts);
        assert!(cuts.is_empty(), "a course on the head does not meet the opening");
    }

    #[test]
    fn an_edge_within_the_tolerance_of_a_course_line_does_not_cut_the_course() {
        let sill = LocalOpening {
            id: "W1".into(),
            x_min: 1000.0,
            x_max: 2000.0,
            z_min: 900.0,
            z_max: 2100.0,
        };
        // Course 10 of NF at the fixed pitch: its top 1 mm over the sill.
        assert!(!sill.meets_band(830.0, 901.0, 3.0));
        assert!(sill.meets_band(830.0, 901.0, 0.5));
    }
}
