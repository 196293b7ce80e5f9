//! Step 2, the layout line and the course grid.
//!
//! The layout line `x_ref` is where the pattern is locked to the wall; the tiling direction
//! says which way linear tiling runs and which way course offsets shift. Courses are stacked
//! from the base at `m_z = h_u + j_b` without vertical cutting.

use super::checks;
use crate::asmrep::{Align, AsmRep, Mode, RuleSpans};
use crate::diagnostic::Diagnostic;
use crate::elem::ElemRep;

/// Where and how each course is tiled.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LayoutLine {
    /// x_ref after the shift δ, wall-local mm.
    pub x_ref: f64,
    /// +1 or −1: the tiling direction along the wall axis. Always +1 on centre lines; away from
    /// the face for `finish_face`, so that the pattern starts at the face.
    pub dir: f64,
    /// Linear mode on a face: the wall between the face and x_ref (the shift δ) stays empty, and
    /// tiling starts flush at x_ref. On a centre line both directions are tiled from x_ref alike,
    /// so linear mode lays the same units as grid mode there.
    pub starts_at_line: bool,
    /// Index of the opening whose centre is the line (`opening_center`).
    pub opening: Option<usize>,
    /// The reference structure's face, wall-local x, when the wall has one.
    pub face_x: Option<f64>,
}

/// Resolves x_ref from the rule's `align`, `opening`, `shift` and `mode`. `None` (with an error
/// in `diagnostics`) when the wall lacks what the rule refers to.
pub fn layout_line(
    rules: &AsmRep,
    spans: &RuleSpans,
    elem: &ElemRep,
    diagnostics: &mut Vec<Diagnostic>,
) -> Option<LayoutLine> {
    let layout = &rules.layout;
    let length = elem.wall.length;
    let (x_ref, dir, opening) = match layout.align {
        Align::WallCenter => (length / 2.0 + layout.shift, 1.0, None),
        Align::OpeningCenter => {
            let index = choose_opening(rules, spans, elem, diagnostics)?;
            let o = &elem.openings[index];
            ((o.x_min + o.x_max) / 2.0 + layout.shift, 1.0, Some(index))
        }
        Align::FinishFace => {
            let Some(reference) = &elem.reference else {
                diagnostics.push(checks::finish_face_without_reference(spans, &elem.wall.id));
                return None;
            };
            // A face in the far half of the wall is at its end: tile back towards the start.
            let dir = if reference.face_x > length / 2.0 {
                -1.0
            } else {
                1.0
            };
            // Linear mode lays only the side away from the face: a face inside the wall would
            // leave the rest of it empty.
            let behind = if dir > 0.0 {
                reference.face_x
            } else {
                length - reference.face_x
            };
            if layout.mode == Mode::Linear && behind > layout.edge.joint_range.max {
                diagnostics.push(checks::face_inside_wall(spans, &elem.wall, reference.face_x));
                return None;
            }
            (reference.face_x + dir * layout.shift, dir, None)
        }
    };
    Some(LayoutLine {
        x_ref,
        dir,
        starts_at_line: layout.mode == Mode::Linear && layout.align == Align::FinishFace,
        opening,
        face_x: elem.reference.as_ref().map(|r| r.face_x),
    })
}

/// The opening named by `layout.opening` (by id or name), else the first along the wall.
fn choose_opening(
    rules: &AsmRep,
    spans: &RuleSpans,
    elem: &ElemRep,
    diagnostics: &mut Vec<Diagnostic>,
) -> Option<usize> {
    if elem.openings.is_empty() {
        diagnostics.push(checks::no_opening_for_center(spans, &elem.wall.id));
        return None;
    }
    if let Some(wanted) = &rules.layout.opening {
        let found = elem
            .openings
            .iter()
            .position(|o| &o.id == wanted || o.name.as_deref() == Some(wanted.as_str()));
        if found.is_none() {
            diagnostics.push(checks::unknown_opening(spans, wanted, elem));
        }
        return found;
    }
    let first = (0..elem.openings.len())
        .min_by(|&a, &b| {
            let (oa, ob) = (&elem.openings[a], &elem.openings[b]);
            oa.x_min.total_cmp(&ob.x_min).then_with(|| oa.id.cmp(&ob.id))
        })
        .expect("there is at least one opening");
    if elem.openings.len() > 1 {
        diagnostics.push(checks::first_opening_chosen(spans, elem, first));
    }
    Some(first)
}

/// The courses that fit in the wall height.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CourseGrid {
    /// m_z = h_u + j_b.
    pub module: f64,
    /// h_u.
    pub unit_height: f64,
    pub count: usize,
}

impl CourseGrid {
    pub fn new(rules: &AsmRep, wall_height: f64) -> CourseGrid {
        let module = rules.block.module_z(&rules.pattern);
        let unit_height = rules.block.height;
        let fit = ((wall_height - unit_height + super::EPS) / module).floor();
        let count = if fit < 0.0 { 0 } else { fit as usize + 1 };
        CourseGrid {
            module,
            unit_height,
            count,
        }
    }

    /// The height band `[z_min, z_max]` of course `c`.
    pub fn band(&self, course: usize) -> (f64, f64) {
        let z_min = course as f64 * self.module;
        (z_min, z_min + self.unit_height)
    }

    /// The top of the top course (0 when no course fits).
    pub fn top(&self) -> f64 {
        match self.count {
            0 => 0.0,
            n => self.band(n - 1).1,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_3000_mm_wall_of_nf_with_12_mm_bed_joints_has_36_courses() {
        let rules: AsmRep = serde_json::from_str(super::super::tests::RULES_B).unwrap();
        let grid = CourseGrid::new(&rules, 3000.0);
        assert_eq!(grid.count, 36);
        assert_eq!(grid.band(10), (830.0, 901.0));
        assert_eq!(grid.top(), 2976.0);
    }
}
