//! Step 5b, lintels: where each opening's lintel lies, before the courses are laid.
//!
//! A lintel lies on the course line over an opening's head (the gauge rod puts a course's
//! bottom there), `lintel.courses` courses high, and reaches at least `lintel.bearing` past
//! each jamb. Its ends are then moved out to the next head joint of the course's pattern, so
//! that the units beside it stay whole and the joints at its ends are the pattern's (which keep
//! the overlap with the courses next to it); where that would run into the wall's end, the
//! laid stretch's end or another opening, the lintel stops there instead, and a bearing that
//! stays short of the rule is reported. Openings whose lintels would meet share one.

use super::edge::Nominal;
use super::grid::CourseGrid;
use super::openings::{free_stretches, LocalOpening};
use super::EPS;
use crate::asmrep::AsmRep;

/// One lintel: its courses, its extent and the openings it spans.
#[derive(Debug, Clone, PartialEq)]
pub struct Lintel {
    /// The course it lies in (its bottom is the head), and how many it is high.
    pub course: usize,
    pub courses: usize,
    pub x: [f64; 2],
    /// Indices into the wall's openings, in the order their lintels start (x order).
    pub openings: Vec<u32>,
    /// The bearing at each end, when shorter than the rule's (cut short by what is there).
    pub short: [Option<f64>; 2],
}

impl Lintel {
    /// Whether it takes (part of) course `c`.
    pub fn in_course(&self, c: usize) -> bool {
        (self.course..self.course + self.courses).contains(&c)
    }
}

/// The lintels of a wall, by course and then x. `nominal(c)` is the pattern of course `c`;
/// `extent` the stretch of the wall that is laid; `overlap` how far a lintel's end joint keeps
/// from the end joints of lintels right below it (the course laid between them keeps it from
/// everything else).
pub fn plan(
    rules: &AsmRep,
    grid: &CourseGrid,
    openings: &[LocalOpening],
    wall_height: f64,
    extent: (f64, f64),
    overlap: f64,
    nominal: impl Fn(usize) -> Nominal,
) -> Vec<Lintel> {
    let tolerance = grid.rules.tolerance;
    let (joint, bearing, min_cut) = (
        rules.pattern.head_joint,
        rules.lintel.bearing,
        rules.layout.edge.min_cut,
    );
    // Openings at the top carry nothing; nor do those where nothing is laid (linear mode's
    // stretch behind the layout line). The others get the course over their head: on it, or (a
    // head the gauge could not meet) the next one. Lower lintels are planned first, so that a
    // higher one stops at them where they share a course.
    let mut carried: Vec<(usize, usize)> = openings
        .iter()
        .enumerate()
        .filter(|(_, o)| {
            let laid_over = o.x_max > extent.0 + EPS && o.x_min < extent.1 - EPS;
            o.z_max < wall_height - tolerance && laid_over
        })
        .filter_map(|(i, o)| {
            let course = (0..grid.count).find(|&c| grid.band(c).0 >= o.z_max - tolerance)?;
            Some((course, i))
        })
        .collect();
    carried.sort_unstable();
    let mut lintels: Vec<Lintel> = Vec::new();
    for (course, i) in carried {
        let o = &openings[i];
        let courses = (rules.lintel.courses as usize).clamp(1, grid.count - course);
        let (z0, z1) = (grid.band(course).0, grid.band(course + courses - 1).1);
        // What the lintel may not run into: the laid stretch's ends and other openings there.
        // Openings still open at this height beside this one (or within its span, taller)
        // stop the lintel at their jambs, so it may come in pieces; one that holds this one
        // whole carries it with its own lintel.
        let mut others: Vec<(f64, f64)> = openings
            .iter()
            .enumerate()
            .filter(|&(j, p)| j != i && p.meets_band(z0, z1, tolerance))
            .map(|(_, p)| (p.x_min, p.x_max))
            .collect();
        // Lintels of lower openings reaching into these courses are there already; those
        // starting in the same course are merged with this one instead (below).
        let spanned = course..course + courses;
        others.extend(
            lintels
                .iter()
                .filter(|l| {
                    l.course != course && l.course + l.courses > spanned.start && l.course < spanned.end
                })
                .map(|l| (l.x[0], l.x[1])),
        );
        if others
            .iter()
            .any(|&(x0, x1)| x0 <= o.x_min + EPS && x1 >= o.x_max - EPS)
        {
            continue;
        }
        let pattern = nominal(course);
        let wanted = [o.x_min - bearing, o.x_max + bearing];
        others.sort_by(|a, b| a.0.total_cmp(&b.0));
        let below: Vec<f64> = lintels
            .iter()
            .filter(|l| l.course + l.courses == course)
            .flat_map(|l| [l.x[0] - joint / 2.0, l.x[1] + joint / 2.0])
            .collect();
        let ends = Ends {
            pattern: &pattern,
            joint,
            room: min_cut + joint,
            below: &below,
            overlap,
        };
        for (lo, hi) in free_stretches(extent, &others, EPS) {
            if hi <= o.x_min + EPS || lo >= o.x_max - EPS {
                continue;
            }
            let x = ends.place(wanted, (lo, hi));
            let short_at = |got: f64| (got < bearing - EPS).then_some(got.max(0.0));
            lintels.push(Lintel {
                course,
                courses,
                x,
                openings: vec![i as u32],
                short: [short_at(o.x_min - x[0]), short_at(x[1] - o.x_max)],
            });
        }
    }
    lintels.sort_by(|a, b| a.course.cmp(&b.course).then(a.x[0].total_cmp(&b.x[0])));
    merge_meeting(&mut lintels, min_cut + 2.0 * joint);
    lintels
}

/// Where a lintel's ends go in its course.
struct Ends<'a> {
    pattern: &'a Nominal,
    joint: f64,
    /// A unit of `min_cut` and its joint: less than this between an end and its limit is
    /// taken into the lintel.
    room: f64,
    /// The end joints of lintels right below, and how far to keep from them.
    below: &'a [f64],
    overlap: f64,
}

/// How many pattern joints further out an end may move to keep clear of a lintel's below.
const MOVES: i32 = 3;

impl Ends<'_> {
    /// Each end moved out from the `wanted` one to the pattern's next head joint clear of the
    /// lintels below, inside the limits `(lo, hi)`; else the wanted end, else the limit.
    fn place(&self, wanted: [f64; 2], (lo, hi): (f64, f64)) -> [f64; 2] {
        let (p, half) = (self.pattern, self.joint / 2.0);
        // The pattern's joint beyond each wanted end; the face is half a joint inside it.
        let k_left = ((wanted[0] - half - p.first) / p.module + EPS).floor();
        let k_right = ((wanted[1] + half - p.first) / p.module - EPS).ceil();
        let clear = |centre: f64| {
            self.below
                .iter()
                .all(|&y| (y - centre).abs() >= self.overlap - EPS)
        };
        let fits_left = |x: f64| x - lo >= self.room - EPS && clear(x - half);
        let fits_right = |x: f64| hi - x >= self.room - EPS && clear(x + half);
        let left = (0..=MOVES)
            .map(|m| p.first + (k_left - m as f64) * p.module + half)
            .find(|&x| fits_left(x))
            .unwrap_or(if wanted[0] - lo >= self.room - EPS {
                wanted[0]
            } else {
                lo
            });
        let right = (0..=MOVES)
            .map(|m| p.first + (k_right + m as f64) * p.module - half)
            .find(|&x| fits_right(x))
            .unwrap_or(if hi - wanted[1] >= self.room - EPS {
                wanted[1]
            } else {
                hi
            });
        [left.max(lo), right.min(hi)]
    }
}

/// Lintels of one course that overlap (openings that overlap, or one over another), or that
/// are closer than `room` (no unit fits between them with its joints), share one lintel spanning
/// both, unless what stopped them short lies between.
fn merge_meeting(lintels: &mut Vec<Lintel>, room: f64) {
    let mut merged: Vec<Lintel> = Vec::with_capacity(lintels.len());
    for l in lintels.drain(..) {
        match merged.last_mut() {
            Some(last)
                if last.course == l.course
                    && last.courses == l.courses
                    && (l.x[0] < last.x[1] + EPS
                        // Ends stopped short by an opening between them stay apart.
                        || (l.x[0] - last.x[1] < room - EPS
                            && last.short[1].is_none()
                            && l.short[0].is_none())) =>
            {
                if l.x[1] > last.x[1] {
                    last.x[1] = l.x[1];
                    last.short[1] = l.short[1];
                }
                for o in l.openings {
                    if !last.openings.contains(&o) {
                        last.openings.push(o);
                    }
                }
            }
            _ => merged.push(l),
        }
    }
    *lintels = merged;
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::compile::grid::GaugeRules;

    fn rules() -> AsmRep {
        serde_json::from_str(super::super::tests::RULES_B).unwrap()
    }

    fn window(x_min: f64, x_max: f64) -> LocalOpening {
        LocalOpening {
            id: "W".into(),
            x_min,
            x_max,
            z_min: 900.0,
            z_max: 2100.0,
        }
    }

    fn plan_for(openings: &[LocalOpening], length: f64) -> Vec<Lintel> {
        let rules = rules();
        let grid = CourseGrid::new(&GaugeRules::new(&rules), 3000.0, openings);
        let nominal = |_| Nominal {
            first: 5.0,
            module: 250.0,
        };
        plan(&rules, &grid, openings, 3000.0, (0.0, length), 40.0, nominal)
    }

    #[test]
    fn a_lintel_bears_at_least_100_mm_and_ends_on_the_pattern() {
        let lintels = plan_for(&[window(1500.0, 2700.0)], 6000.0);
        assert_eq!(lintels.len(), 1);
        let l = &lintels[0];
        // 1400 → the pattern's face at 1260 (joint 1255); 2800 → 2750 - 5... the face before
        // the joint at 3005 is 3000.
        assert_eq!(l.x, [1260.0, 3000.0]);
        assert!(l.x[0] <= 1400.0 && l.x[1] >= 2800.0);
        assert_eq!(l.short, [None, None]);
    }

    #[test]
    fn a_bearing_cut_short_by_the_wall_end_is_reported() {
        let lintels = plan_for(&[window(40.0, 1000.0)], 6000.0);
        assert_eq!(lintels[0].x[0], 0.0);
        assert_eq!(lintels[0].short[0], Some(40.0));
    }

    #[test]
    fn a_lintel_end_keeps_the_overlap_from_a_lintel_end_right_below() {
        let upper = window(1500.0, 2700.0);
        // Alone, its right end joint is the pattern's at 3005 (its face at 3000).
        let alone = &plan_for(std::slice::from_ref(&upper), 6000.0)[0];
        assert_eq!(alone.x[1], 3000.0);
        // A lower opening whose lintel, one course down, starts at that same joint.
        let grid = CourseGrid::new(&GaugeRules::new(&rules()), 3000.0, std::slice::from_ref(&upper));
        let lower = LocalOpening {
            id: "L".into(),
            x_min: 3110.0,
            x_max: 3600.0,
            z_min: 900.0,
            z_max: grid.band(alone.course - 1).0,
        };
        let lintels = plan_for(&[lower, upper], 6000.0);
        let (below, above) = (&lintels[0], &lintels[1]);
        assert_eq!(below.course + 1, above.course);
        assert_eq!(below.x[0] - 5.0, 3005.0);
        // The upper lintel reaches on to the next pattern joint: 3255, its face at 3250.
        assert_eq!(above.x[1], 3250.0);
    }

    #[test]
    fn openings_whose_lintels_would_meet_share_one() {
        let lintels = plan_for(&[window(1000.0, 1500.0), window(1600.0, 2200.0)], 6000.0);
        assert_eq!(lintels.len(), 1);
        assert_eq!(lintels[0].openings, vec![0, 1]);
    }
}
