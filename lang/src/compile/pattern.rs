//! Step 3, pattern instantiation: the nominal whole units of one course.
//!
//! Each course is tiled along a *run*: a stretch of the wall in run coordinates `u`, where
//! `x = origin + dir · u` and u = 0 is the layout line. Working in u makes grid and linear mode,
//! and tiling towards +x or −x, one computation.

use super::grid::LayoutLine;
use super::EPS;
use crate::asmrep::{Anchor, AsmRep, Bond};

/// The stretch of one course that is tiled, in run coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Run {
    /// x of u = 0 (the layout line).
    pub origin: f64,
    /// +1 or −1.
    pub dir: f64,
    /// The tiled stretch `[start, end]` in u (start < end), inside the wall.
    pub start: f64,
    pub end: f64,
}

impl Run {
    /// The run of every course: the whole wall, or (linear mode on a face) the part of the wall
    /// from the layout line on.
    pub fn new(line: &LayoutLine, wall_length: f64) -> Run {
        let to_u = |x: f64| (x - line.x_ref) * line.dir;
        let (a, b) = (to_u(0.0), to_u(wall_length));
        let (mut start, end) = (a.min(b), a.max(b));
        if line.starts_at_line {
            start = start.max(0.0);
        }
        Run {
            origin: line.x_ref,
            dir: line.dir,
            start,
            end: end.max(start),
        }
    }

    /// The wall-local x extent of the run interval `[u0, u1]`.
    pub fn to_x(&self, u0: f64, u1: f64) -> (f64, f64) {
        let (a, b) = (self.origin + self.dir * u0, self.origin + self.dir * u1);
        (a.min(b), a.max(b))
    }
}

/// Where the pattern puts unit starts in course `course`, in run coordinates: every
/// `phase + k · m_x`. The anchor locks a unit's centre, a unit's start face or a head joint's
/// centre to the layout line; running bond then shifts course c by frac(c · α) · m_x.
pub fn course_phase(rules: &AsmRep, course: usize) -> f64 {
    let unit = rules.block.length;
    let joint = rules.pattern.head_joint;
    let anchor = match rules.layout.anchor {
        Anchor::UnitCenter => -unit / 2.0,
        Anchor::UnitEdge => 0.0,
        Anchor::JointCenter => joint / 2.0,
    };
    let offset = match rules.pattern.bond {
        // Stack bond has no offset whatever α says (the checker reports α ≠ 0 with it).
        Bond::Stack => 0.0,
        Bond::Running => (course as f64 * rules.pattern.offset).fract(),
    };
    anchor + offset * rules.block.module_x(&rules.pattern)
}

/// The whole units of a course that lie inside its run: starts `first + i · module`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WholeUnits {
    pub first: f64,
    pub count: usize,
    pub module: f64,
    pub length: f64,
}

impl WholeUnits {
    pub fn new(run: &Run, phase: f64, length: f64, module: f64) -> WholeUnits {
        let k_first = ((run.start - phase - EPS) / module).ceil();
        let k_last = ((run.end - length - phase + EPS) / module).floor();
        let count = if k_last >= k_first {
            (k_last - k_first) as usize + 1
        } else {
            0
        };
        WholeUnits {
            first: phase + k_first * module,
            count,
            module,
            length,
        }
    }

    pub fn start(&self, i: usize) -> f64 {
        self.first + i as f64 * self.module
    }

    /// ρ at the start of the run: the space before the first whole unit.
    pub fn start_remainder(&self, run: &Run) -> f64 {
        (self.first - run.start).max(0.0)
    }

    /// ρ at the end of the run: the space after the last whole unit.
    pub fn end_remainder(&self, run: &Run) -> f64 {
        (run.end - (self.start(self.count - 1) + self.length)).max(0.0)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn run(start: f64, end: f64) -> Run {
        Run {
            origin: 0.0,
            dir: 1.0,
            start,
            end,
        }
    }

    #[test]
    fn the_worked_example_course_0_has_three_whole_units_centred_on_500() {
        let units = WholeUnits::new(&run(0.0, 1000.0), 500.0 - 120.0, 240.0, 250.0);
        assert_eq!((units.first, units.count), (130.0, 3));
        assert_eq!(units.start_remainder(&run(0.0, 1000.0)), 130.0);
        assert_eq!(units.end_remainder(&run(0.0, 1000.0)), 130.0);
    }

    #[test]
    fn a_run_towards_minus_x_maps_back_to_increasing_x() {
        let r = Run {
            origin: 5990.0,
            dir: -1.0,
            start: 0.0,
            end: 5990.0,
        };
        assert_eq!(r.to_x(0.0, 240.0), (5750.0, 5990.0));
    }
}
