//! Step 5, opening subtraction: courses that meet an opening are split at its jambs.
//!
//! A course band meets an opening when their z-intervals overlap by more than the gauge rod's
//! tolerance (an edge that close to a course line counts as on it); the course is then cut
//! over the opening's whole x-span, even where the opening covers only part of the band (a sill
//! or head the gauge could not put on a course line; reported by [`super::checks`]). Pieces of
//! at least s_min stay as cut units; shorter ones are dropped and reported. A jamb, like a wall
//! end, carries no joint: a piece cut at a jamb ends flush with it.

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

/// A piece shorter than s_min that was dropped beside an opening.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sliver {
    pub course: usize,
    pub x_min: f64,
    pub x_max: f64,
}

/// Subtracts `cuts` (merged, increasing) from `pieces` (increasing, disjoint), appending the
/// fragments of at least `min_cut` to `kept` and the shorter ones to `slivers`.
pub fn subtract(
    course: usize,
    pieces: &[(f64, f64)],
    cuts: &[(f64, f64)],
    min_cut: f64,
    kept: &mut Vec<(f64, f64)>,
    slivers: &mut Vec<Sliver>,
) {
    let mut first_cut = 0;
    for &(x0, x1) in pieces {
        while first_cut < cuts.len() && cuts[first_cut].1 <= x0 + EPS {
            first_cut += 1;
        }
        let mut from = x0;
        let mut was_cut = false;
        for &(c0, c1) in cuts[first_cut..].iter().take_while(|c| c.0 < x1 - EPS) {
            was_cut = true;
            if c0 > from + EPS {
                keep_or_drop(course, from, c0, min_cut, kept, slivers);
            }
            from = from.max(c1);
        }
        if !was_cut {
            kept.push((x0, x1));
        } else if x1 > from + EPS {
            keep_or_drop(course, from, x1, min_cut, kept, slivers);
        }
    }
}

/// A pier between two openings (or an opening and a wall end) where every piece was dropped,
/// though it is at least s_min wide: lay it as the fewest equal cut units no longer than the
/// unit, instead of leaving a gap a unit fits in. (Two slivers either side of a head joint in a
/// narrow pier would otherwise leave up to 2·s_min + j_h empty.) The slivers it replaces are
/// taken back out of `slivers`.
pub fn fill_piers(
    course: usize,
    length: f64,
    cuts: &[(f64, f64)],
    rules: &super::edge::EdgeRules,
    kept: &mut Vec<(f64, f64)>,
    slivers: &mut Vec<Sliver>,
) {
    if cuts.is_empty() {
        return;
    }
    let bounds = std::iter::once(0.0)
        .chain(cuts.iter().flat_map(|c| [c.0, c.1]))
        .chain(std::iter::once(length));
    let bounds: Vec<f64> = bounds.collect();
    let mut added = false;
    for pier in bounds.chunks(2) {
        let (a, b) = (pier[0], pier[1]);
        // Only stretches with a jamb on both sides: a wall end next to a dropped piece is the
        // edge policy's, which never leaves s_min free there.
        let bounded = a > EPS && b < length - EPS;
        if !bounded || b - a < rules.min_cut - EPS || kept.iter().any(|k| k.1 > a + EPS && k.0 < b - EPS) {
            continue;
        }
        let before = kept.len();
        super::edge::equal_pieces(a, b, super::edge::fewest_pieces(b - a, rules), rules.joint, kept);
        if kept[before..].iter().all(|p| p.1 - p.0 >= rules.min_cut - EPS) {
            slivers.retain(|s| !(s.course == course && s.x_min >= a - EPS && s.x_max <= b + EPS));
            added = true;
        } else {
            kept.truncate(before);
        }
    }
    if added {
        kept.sort_by(|x, y| x.0.total_cmp(&y.0));
    }
}

fn keep_or_drop(
    course: usize,
    x0: f64,
    x1: f64,
    min_cut: f64,
    kept: &mut Vec<(f64, f64)>,
    slivers: &mut Vec<Sliver>,
) {
    if x1 - x0 >= min_cut - EPS {
        kept.push((x0, x1));
    } else {
        slivers.push(Sliver {
            course,
            x_min: x0,
            x_max: x1,
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::codes::Code;

    #[test]
    fn a_unit_across_a_jamb_keeps_its_long_part_and_drops_its_sliver() {
        let mut kept = Vec::new();
        let mut slivers = Vec::new();
        let pieces = [(1260.0, 1500.0), (1460.0, 1700.0), (2680.0, 2920.0)];
        let cuts = [(1500.0, 2700.0)];
        subtract(3, &pieces, &cuts, 60.0, &mut kept, &mut slivers);
        assert_eq!(kept, vec![(1260.0, 1500.0), (2700.0, 2920.0)]);
        assert_eq!(
            slivers,
            vec![Sliver {
                course: 3,
                x_min: 1460.0,
                x_max: 1500.0
            }]
        );
    }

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
