//! Step 6, sequencing: what carries each unit, and the order to lay them.
//!
//! A unit is carried by the units of the course below whose x- and y-extents overlap its own by
//! more than [`SUPPORT_OVERLAP`] (a lintel is a unit of the course below like any other). The order
//! is course by course from the base, and inside a course by
//! increasing distance of the unit's centre from the layout line, ties to the smaller x: units
//! near the line first, so tolerances run out to the ends. Every carrying unit lies in a lower
//! course, so this order never lays a unit before its supports.

use super::{Course, Unit, EPS};

/// The least overlap, mm, for a unit or a lintel to carry the unit above: well above the spec's
/// 1 µm rounding, so that units meeting end to end over a zero joint are not each other's
/// support by accident of rounding. `asmc verify` uses the same contract.
pub const SUPPORT_OVERLAP: f64 = 0.01;

/// Fills each unit's `supports` (indices into `supports_out`). A lintel more than one course
/// high is in the course it starts in, but carries the course over its top: `tall` lists such
/// lintels as (their top course, unit index).
pub fn supports(courses: &[Course], tall: &[(usize, u32)], units: &mut [Unit], supports_out: &mut Vec<u32>) {
    for (c, pair) in courses.windows(2).enumerate() {
        let (below, above) = (&pair[0], &pair[1]);
        let mut first = below.units.start as usize;
        for a in above.units.start as usize..above.units.end as usize {
            let (x0, x1, y) = (units[a].x[0], units[a].x[1], units[a].y);
            while first < below.units.end as usize && units[first].x[1] <= x0 + SUPPORT_OVERLAP {
                first += 1;
            }
            let start = supports_out.len() as u32;
            let mut b = first;
            while b < below.units.end as usize && units[b].x[0] < x1 - SUPPORT_OVERLAP {
                // A leaf carries only what lies on it, not the leaf beside it; strips of
                // different pieces (a 1½-brick wall's) leave shorter units after `first`.
                let on = units[b].y[0] < y[1] - SUPPORT_OVERLAP
                    && units[b].y[1] > y[0] + SUPPORT_OVERLAP
                    && units[b].x[1] > x0 + SUPPORT_OVERLAP;
                if on {
                    supports_out.push(b as u32);
                }
                b += 1;
            }
            for &(_, lintel) in tall.iter().filter(|t| t.0 == c) {
                let l = &units[lintel as usize];
                if l.x[0] < x1 - SUPPORT_OVERLAP && l.x[1] > x0 + SUPPORT_OVERLAP {
                    supports_out.push(lintel);
                }
            }
            units[a].supports = start..supports_out.len() as u32;
        }
    }
}

/// The laying order: indices into `units`.
pub fn order(courses: &[Course], units: &[Unit], x_ref: f64, out: &mut Vec<u32>) {
    for course in courses {
        let (start, end) = (course.units.start as usize, course.units.end as usize);
        let centre = |i: usize| (units[i].x[0] + units[i].x[1]) / 2.0;
        // Units are sorted by x, so distances fall to the line and rise after it: merge the two
        // runs outwards from the line.
        let split = start + units[start..end].partition_point(|u| (u.x[0] + u.x[1]) / 2.0 < x_ref);
        let (mut left, mut right) = (split, split);
        while left > start || right < end {
            let take_left = match (left > start, right < end) {
                (true, true) => x_ref - centre(left - 1) <= centre(right) - x_ref + EPS,
                (l, _) => l,
            };
            if take_left {
                left -= 1;
                out.push(left as u32);
            } else {
                out.push(right as u32);
                right += 1;
            }
        }
    }
}
