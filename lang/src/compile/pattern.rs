//! Step 3, pattern instantiation: where the pattern puts the head joints of each course, and
//! the stretch of the wall that is laid.
//!
//! The anchor locks a unit's centre, a unit's end face or a head joint's centre to the layout
//! line; running bond then shifts course c by frac(c · α) · m_x along the tiling direction, a
//! bond with headers by its course's shift.
//! The nominal joints of a course are one arithmetic progression in x whichever way it is
//! tiled, so grid and linear mode, and tiling towards +x or −x, are one computation.

use super::edge::Nominal;
use super::grid::LayoutLine;
use super::leaves::CourseRule;
use crate::asmrep::{Anchor, AsmRep};

/// Where the pattern puts unit starts in course `course`, in run coordinates u (u = 0 on the
/// layout line, increasing in the tiling direction): every `phase + k · module`. The anchor is
/// a stretcher's (a header course's quarter-brick shift is against the stretchers' joints).
pub(crate) fn course_phase(rules: &AsmRep, course: &CourseRule) -> f64 {
    let unit = rules.block.length;
    let joint = rules.pattern.head_joint;
    let anchor = match rules.layout.anchor {
        Anchor::UnitCenter => -unit / 2.0,
        Anchor::UnitEdge => 0.0,
        Anchor::JointCenter => joint / 2.0,
    };
    anchor + course.shift * rules.block.module_x(&rules.pattern)
}

/// The nominal head-joint centres of course `course`, wall-local x.
pub fn nominal_joints(rules: &AsmRep, line: &LayoutLine, course: usize) -> Nominal {
    nominal_joints_of(rules, line, &CourseRule::of(rules, course))
}

/// The nominal head-joint centres of what `rule` lays (a course, or a strip of one), wall-local x.
pub fn nominal_joints_of(rules: &AsmRep, line: &LayoutLine, rule: &CourseRule) -> Nominal {
    let half = rules.pattern.head_joint / 2.0;
    // The joint before a unit's start in u, mapped to x: towards −x it is the joint after the
    // unit's end there, at the same distance from the line.
    Nominal {
        first: line.x_ref + line.dir * (course_phase(rules, rule) - half),
        module: rule.unit_along(rules) + rules.pattern.head_joint,
    }
}

/// The stretch `[x0, x1]` of the wall that is laid: all of it, or (linear mode on a face) the
/// part from the layout line on, away from the face. Empty (x0 ≥ x1) when the line is off the
/// wall on that side.
pub fn laid_extent(line: &LayoutLine, wall_length: f64) -> (f64, f64) {
    let x_ref = line.x_ref.clamp(0.0, wall_length);
    match (line.starts_at_line, line.dir > 0.0) {
        (false, _) => (0.0, wall_length),
        (true, true) => (x_ref, wall_length),
        (true, false) => (0.0, x_ref),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn line(x_ref: f64, dir: f64) -> LayoutLine {
        LayoutLine {
            x_ref,
            dir,
            starts_at_line: true,
            opening: None,
            face_x: Some(x_ref),
        }
    }

    #[test]
    fn the_worked_example_centres_course_0_on_500_and_shifts_course_1_by_half_a_module() {
        let rules: AsmRep = serde_json::from_str(super::super::tests::RULES_B).unwrap();
        let centre = LayoutLine {
            starts_at_line: false,
            ..line(500.0, 1.0)
        };
        // A unit 380 .. 620: joints at 375 and 625.
        assert_eq!(nominal_joints(&rules, &centre, 0).first, 375.0);
        assert_eq!(nominal_joints(&rules, &centre, 1).first, 500.0);
    }

    #[test]
    fn tiling_towards_minus_x_from_a_face_puts_a_unit_flush_with_it() {
        let rules: AsmRep = serde_json::from_str(super::super::tests::RULES_B).unwrap();
        let rules = AsmRep {
            layout: crate::asmrep::Layout {
                anchor: Anchor::UnitEdge,
                ..rules.layout
            },
            ..rules
        };
        // Face at 5990, units 5750 .. 5990: a joint at 5745.
        let nominal = nominal_joints(&rules, &line(5990.0, -1.0), 0);
        assert_eq!(nominal.first, 5995.0);
        assert_eq!(laid_extent(&line(5990.0, -1.0), 6000.0), (0.0, 5990.0));
        assert_eq!(laid_extent(&line(10.0, 1.0), 6000.0), (10.0, 6000.0));
    }
}
