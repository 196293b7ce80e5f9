//! What walls joining this one take from its courses (issue 14). At a bonded corner, tee or
//! crossing the two walls take the square they share in turns, course by course; where this
//! wall does not run through, the other wall's units fill a stretch of its course, and the
//! compiler lays around it as it lays around a jamb. The building
//! ([`crate::building::plan`]) works the stretches out; a wall laid alone has none.

use super::grid::LayoutLine;
use super::leaves::CourseRule;
use super::openings::LocalOpening;
use super::pattern;
use crate::asmrep::AsmRep;

/// Everything a building asks of one wall's layout beyond its rules and geometry.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Joins {
    /// The stretches other walls take, by x.
    pub stops: Vec<JoinStop>,
    /// Where a bonded corner anchors the bond, replacing the rules' layout line: the bond
    /// turns the corner only if it starts from it.
    pub anchor: Option<JoinAnchor>,
    /// The sills and heads the gauge rod meets when the wall is bonded to others: theirs and
    /// its own, so that the courses of bonded walls are the same courses.
    pub gauge_openings: Option<Vec<LocalOpening>>,
    /// The tops of lower walls bonded to it, which its courses meet too.
    pub gauge_levels: Vec<GaugeLevel>,
}

/// The top of a lower wall bonded to this one: a course line of both walls.
#[derive(Debug, Clone, PartialEq)]
pub struct GaugeLevel {
    /// The lower wall's id.
    pub wall: String,
    /// Its top, wall-local z, mm.
    pub z: f64,
}

/// A stretch of the wall's courses another wall's units take.
#[derive(Debug, Clone, PartialEq)]
pub struct JoinStop {
    /// The other wall's id.
    pub with: String,
    /// Wall-local x, mm: the other wall's band and the head joint(s) beside it.
    pub x: [f64; 2],
    pub courses: Courses,
    /// The other wall is lower and has only the courses under this one: above it this wall
    /// keeps its stretch (`None`: they are as high).
    pub below: Option<usize>,
}

/// A wall tie in a bed joint across a butt joint: wall-local x of the wall end, z of the joint's
/// middle, mm.
#[derive(Debug, Clone, PartialEq)]
pub struct Tie {
    pub with: String,
    pub x: f64,
    pub z: f64,
}

/// The courses a stop is in, by their index from the base.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Courses {
    Even,
    Odd,
    All,
}

impl Courses {
    pub fn holds(self, course: usize) -> bool {
        match self {
            Courses::Even => course % 2 == 0,
            Courses::Odd => course % 2 == 1,
            Courses::All => true,
        }
    }

    /// [`Courses::holds`] in a wall whose courses reach only `below` (`None`: all of them).
    pub fn holds_below(self, course: usize, below: Option<usize>) -> bool {
        self.holds(course) && below.is_none_or(|n| course < n)
    }

    /// As the spec writes it.
    pub fn name(self) -> &'static str {
        match self {
            Courses::Even => "even",
            Courses::Odd => "odd",
            Courses::All => "all",
        }
    }

    /// The other parity (`All` stays `All`).
    pub fn other(self) -> Courses {
        match self {
            Courses::Even => Courses::Odd,
            Courses::Odd => Courses::Even,
            Courses::All => Courses::All,
        }
    }
}

/// A unit's end face at `x` in the courses of `through`'s parity, the bond tiling away from it
/// in `dir` (+1 from the wall's start, −1 from its end).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JoinAnchor {
    pub x: f64,
    pub dir: f64,
    /// A course whose unit ends at `x` (0 or 1: the parity the wall runs through in).
    pub through: usize,
}

impl JoinAnchor {
    /// The layout line that puts a unit's end face at the corner in the through courses.
    pub fn layout_line(&self, rules: &AsmRep, face_x: Option<f64>) -> LayoutLine {
        let phase = pattern::course_phase(rules, &CourseRule::of(rules, self.through));
        LayoutLine {
            x_ref: self.x - self.dir * phase,
            dir: self.dir,
            starts_at_line: false,
            opening: None,
            face_x,
        }
    }
}

impl JoinStop {
    /// Whether the other wall takes the stretch in course `course`.
    pub fn holds(&self, course: usize) -> bool {
        self.courses.holds_below(course, self.below)
    }

    /// The centres of the head joints between this wall's units and the other wall's at the
    /// stop's ends (`joint` wide, inside the stop), but at the laid stretch's own ends: joints
    /// the courses above and below must keep the overlap from, as from their own.
    pub fn joints(&self, joint: f64, (x_lo, x_hi): (f64, f64)) -> impl Iterator<Item = f64> {
        let left = (self.x[0] > x_lo + super::EPS).then_some(self.x[0] + joint / 2.0);
        let right = (self.x[1] < x_hi - super::EPS).then_some(self.x[1] - joint / 2.0);
        left.into_iter().chain(right)
    }
}

/// The head-joint centres ([`JoinStop::joints`]) of the stops in course `course`.
pub fn course_stop_joints(
    joins: &Joins,
    course: usize,
    joint: f64,
    laid: (f64, f64),
) -> impl Iterator<Item = f64> + '_ {
    joins
        .stops
        .iter()
        .filter(move |s| s.holds(course))
        .flat_map(move |s| s.joints(joint, laid))
}

/// The x-spans the stops of course `course` take, appended to `out` (not merged).
pub fn course_stops(joins: &Joins, course: usize, out: &mut Vec<(f64, f64)>) {
    out.extend(
        joins
            .stops
            .iter()
            .filter(|s| s.holds(course))
            .map(|s| (s.x[0], s.x[1])),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_anchor_puts_a_joint_at_the_corner_in_its_through_courses() {
        let rules: AsmRep = serde_json::from_str(super::super::tests::RULES_B).unwrap();
        let half = rules.pattern.head_joint / 2.0;
        for through in [0, 1] {
            let anchor = JoinAnchor {
                x: 0.0,
                dir: 1.0,
                through,
            };
            let line = anchor.layout_line(&rules, None);
            let nominal = pattern::nominal_joints(&rules, &line, through);
            let phase = (nominal.first + half).rem_euclid(nominal.module);
            assert!(
                phase.abs() < 1e-9 || (phase - nominal.module).abs() < 1e-9,
                "{phase}"
            );
            // The other parity is half a module off: its joints fall a half bond from the corner.
            let other = pattern::nominal_joints(&rules, &line, 1 - through);
            let off = (other.first + half).rem_euclid(other.module);
            assert!((off - other.module / 2.0).abs() < 1e-9, "{off}");
        }
        let from_end = JoinAnchor {
            x: 4990.0,
            dir: -1.0,
            through: 0,
        };
        let nominal = pattern::nominal_joints(&rules, &from_end.layout_line(&rules, None), 0);
        assert!(((nominal.first - half - 4990.0).rem_euclid(nominal.module)).abs() < 1e-9);
    }

    #[test]
    fn stops_hold_in_their_courses_only_and_under_a_lower_walls_top() {
        let joins = Joins {
            stops: vec![
                JoinStop {
                    with: "B".into(),
                    x: [0.0, 125.0],
                    courses: Courses::Odd,
                    below: None,
                },
                JoinStop {
                    with: "C".into(),
                    x: [900.0, 1030.0],
                    courses: Courses::All,
                    below: Some(3),
                },
            ],
            ..Joins::default()
        };
        let mut out = Vec::new();
        course_stops(&joins, 2, &mut out);
        assert_eq!(out, [(900.0, 1030.0)]);
        out.clear();
        course_stops(&joins, 3, &mut out);
        assert_eq!(out, [(0.0, 125.0)]);
        out.clear();
        // C, a lower wall, has courses 0 to 2 only: this wall keeps its stretch above.
        course_stops(&joins, 1, &mut out);
        assert_eq!(out, [(0.0, 125.0), (900.0, 1030.0)]);
    }
}
