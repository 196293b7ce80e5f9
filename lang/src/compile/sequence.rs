//! Step 6, sequencing: what carries each unit, and the order to lay them.
//!
//! A unit is carried by the units of the course below whose x- and y-extents overlap its own by
//! more than [`SUPPORT_OVERLAP`] (a lintel is a unit of the course below like any other). Those
//! supports are the precedence graph: nothing is laid before what carries it.
//!
//! The order is the rules' strategy (`sequence.strategy`):
//! * `centre_out`, the paper's: course by course from the base, and inside a course by
//!   increasing distance of the unit's centre from the layout line, ties to the smaller x: units
//!   near the line first, so tolerances run out to the ends.
//! * `leads_first`, a mason's: the wall in lifts of `lead + 1` courses; in each lift the leads
//!   (the ends of every stretch of a course: wall ends, jambs, a reference face) first, racked
//!   back half a unit a course, then the infill course by course, back and forth.
//! * `reach_windows`, a robot's on a track or a mobile base: the wall in lifts (at most
//!   `lead + 1` courses, fewer where racking would carry a window past the reach), each swept
//!   window by window (back and forth from lift to lift), every window racked back so that what
//!   one station lays fits in the reach.
//!
//! A strategy only ranks the units; the order is then the precedence graph's topological order
//! that follows the ranks wherever the graph allows (Kahn's algorithm, the lowest rank first),
//! so no strategy ever lays a unit before its supports, whatever the wall.
use super::{Course, Unit, EPS};
use crate::asmrep::{Sequence, Strategy};
use std::cmp::Reverse;
use std::collections::BinaryHeap;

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

/// What the order asks of whoever lays it, as the spec and `compile`'s summary report it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Laying {
    /// mm: the distance along the wall from each unit's centre to the next one's, summed.
    pub travel: f64,
    /// How many places a base of the rules' reach stands at to follow the order, moving only
    /// when the next unit is out of reach.
    pub stations: u32,
    /// The largest number of courses laid units stand above the lowest unfinished course.
    pub lead_ahead: u32,
}

impl Laying {
    /// How often the base moves: between each two stations.
    pub fn moves(&self) -> u32 {
        self.stations.saturating_sub(1)
    }
}

/// What the strategies need to know of the bond.
#[derive(Debug, Clone, Copy)]
pub struct Bonding {
    /// mm: how far a lead or window is racked back a course (half a module; 0 in stack bond).
    pub rake: f64,
    /// mm: a module m_x, the length a lead keeps at its top.
    pub module: f64,
    /// mm: a space between units wider than this ends a stretch of a course (J_range's max).
    pub widest_joint: f64,
}

/// The laying order (indices into `units`, in `out`) and what it asks.
pub fn order(
    rules: &Sequence,
    bonding: Bonding,
    layout: (&[Course], &[Unit], &[u32]),
    x_ref: f64,
    out: &mut Vec<u32>,
) -> Laying {
    let (courses, units, supports) = layout;
    match rules.strategy {
        // Valid by construction: course by course.
        Strategy::CentreOut => centre_out(courses, units, x_ref, out),
        Strategy::LeadsFirst => {
            let lift = rules.lead.saturating_add(1) as usize;
            let wanted = leads_first(courses, units, supports, bonding, lift);
            by_rank(units, supports, &wanted, out);
        }
        Strategy::ReachWindows => {
            let lift = rules.lead.saturating_add(1) as usize;
            let wanted = reach_windows(courses, units, bonding, rules.reach, lift);
            by_rank(units, supports, &wanted, out);
        }
    }
    measure(rules, courses, units, out)
}

/// `wanted` as a laying order (in `out`): kept wherever it lays nothing before what carries
/// it, and what it asks. For an order chosen elsewhere (re-planning lays what is built first).
pub fn reorder(
    rules: &Sequence,
    layout: (&[Course], &[Unit], &[u32]),
    wanted: &[u32],
    out: &mut Vec<u32>,
) -> Laying {
    let (courses, units, supports) = layout;
    by_rank(units, supports, wanted, out);
    measure(rules, courses, units, out)
}

fn centre_out(courses: &[Course], units: &[Unit], x_ref: f64, out: &mut Vec<u32>) {
    for course in courses {
        let (start, end) = (course.units.start as usize, course.units.end as usize);
        let centre = |i: usize| centre_x(&units[i]);
        // Units are sorted by x, so distances fall to the line and rise after it: merge the two
        // runs outwards from the line.
        let split = start + units[start..end].partition_point(|u| centre_x(u) < x_ref);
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

fn centre_x(u: &Unit) -> f64 {
    (u.x[0] + u.x[1]) / 2.0
}

/// The topological order of the precedence graph (each unit after its supports) that takes
/// the lowest-ranked unit laid next whenever several may be: `wanted` itself when it is valid.
fn by_rank(units: &[Unit], supports: &[u32], wanted: &[u32], out: &mut Vec<u32>) {
    let n = units.len();
    let mut rank = vec![0u32; n];
    for (r, &u) in wanted.iter().enumerate() {
        rank[u as usize] = r as u32;
    }
    // Dependents of each unit, compressed: what laying it may free.
    let mut waiting = vec![0u32; n];
    let mut first = vec![0u32; n + 1];
    for u in units {
        for &s in &supports[u.supports.start as usize..u.supports.end as usize] {
            first[s as usize + 1] += 1;
        }
    }
    for i in 0..n {
        first[i + 1] += first[i];
    }
    let mut next = first.clone();
    let mut dependents = vec![0u32; first[n] as usize];
    for (i, u) in units.iter().enumerate() {
        waiting[i] = u.supports.len() as u32;
        for &s in &supports[u.supports.start as usize..u.supports.end as usize] {
            dependents[next[s as usize] as usize] = i as u32;
            next[s as usize] += 1;
        }
    }
    let mut ready: BinaryHeap<Reverse<(u32, u32)>> = (0..n as u32)
        .filter(|&i| waiting[i as usize] == 0)
        .map(|i| Reverse((rank[i as usize], i)))
        .collect();
    while let Some(Reverse((_, u))) = ready.pop() {
        out.push(u);
        for &d in &dependents[first[u as usize] as usize..first[u as usize + 1] as usize] {
            waiting[d as usize] -= 1;
            if waiting[d as usize] == 0 {
                ready.push(Reverse((rank[d as usize], d)));
            }
        }
    }
}

/// The courses of `courses` from the base, `lift` at a time.
fn lifts(courses: &[Course], lift: usize) -> impl Iterator<Item = std::ops::Range<usize>> + '_ {
    let lift = lift.max(1);
    (0..courses.len())
        .step_by(lift)
        .map(move |c0| c0..(c0 + lift).min(courses.len()))
}

/// The units of a course, back and forth: by x in even courses, against it in odd ones.
fn back_and_forth(c: usize, units: impl DoubleEndedIterator<Item = u32>, out: &mut Vec<u32>) {
    if c % 2 == 0 {
        out.extend(units);
    } else {
        out.extend(units.rev());
    }
}

const INFILL: u32 = u32::MAX;

/// A mason's ranks: in each lift, the leads at the ends of every stretch, left to right, each
/// course by course from the base and from its end inwards; then the infill back and forth.
fn leads_first(
    courses: &[Course],
    units: &[Unit],
    supports: &[u32],
    bonding: Bonding,
    lift: usize,
) -> Vec<u32> {
    let mut wanted = Vec::with_capacity(units.len());
    let mut lead_of = vec![INFILL; units.len()];
    // (where the lead's end is in 0.1 mm, which side, course, distance from its end, unit)
    let mut in_leads: Vec<(i64, bool, usize, i64, u32)> = Vec::new();
    for range in lifts(courses, lift) {
        let top = range.end - 1;
        let mut ends: Vec<(i64, bool)> = Vec::new();
        for c in range.clone() {
            let reach = bonding.module + (top - c) as f64 * bonding.rake + EPS;
            let course = &courses[c];
            for (s0, s1, stretch) in stretches(units, course, bonding.widest_joint) {
                for u in stretch {
                    let x = units[u as usize].x;
                    let end = if x[1] <= s0 + reach {
                        (s0, false)
                    } else if x[0] >= s1 - reach {
                        (s1, true)
                    } else {
                        continue;
                    };
                    let key = ((end.0 * 10.0).round() as i64, end.1);
                    lead_of[u as usize] = lead_index(&mut ends, key);
                }
            }
        }
        // A lead laid on infill would wait for it: what carries a lead is in the lead.
        for c in range.clone().rev() {
            for u in courses[c].units.clone() {
                let lead = lead_of[u as usize];
                if lead == INFILL {
                    continue;
                }
                let unit = &units[u as usize];
                for &s in &supports[unit.supports.start as usize..unit.supports.end as usize] {
                    if units[s as usize].course as usize >= range.start && lead_of[s as usize] == INFILL {
                        lead_of[s as usize] = lead;
                    }
                }
            }
        }
        in_leads.clear();
        for c in range.clone() {
            for u in courses[c].units.clone() {
                let lead = lead_of[u as usize];
                if lead != INFILL {
                    let (x, right) = ends[lead as usize];
                    let d = (centre_x(&units[u as usize]) * 10.0).round() as i64 - x;
                    in_leads.push((x, right, c, if right { -d } else { d }, u));
                }
            }
        }
        in_leads.sort_unstable();
        wanted.extend(in_leads.iter().map(|l| l.4));
        for c in range {
            let infill = courses[c]
                .units
                .clone()
                .filter(|&u| lead_of[u as usize] == INFILL);
            back_and_forth(c, infill, &mut wanted);
        }
    }
    wanted
}

/// The index of lead `key` among `ends`, added if new.
fn lead_index(ends: &mut Vec<(i64, bool)>, key: (i64, bool)) -> u32 {
    match ends.iter().position(|&e| e == key) {
        Some(i) => i as u32,
        None => {
            ends.push(key);
            (ends.len() - 1) as u32
        }
    }
}

/// The stretches of a course: runs of units with no space wider than `widest_joint` between
/// them, each with its start, its end and its units.
fn stretches(units: &[Unit], course: &Course, widest_joint: f64) -> Vec<(f64, f64, std::ops::Range<u32>)> {
    let mut out = Vec::new();
    let mut start = course.units.start;
    let mut reach = f64::NEG_INFINITY;
    for u in course.units.clone() {
        let x = units[u as usize].x;
        if u > start && x[0] > reach + widest_joint + EPS {
            out.push((units[start as usize].x[0], reach, start..u));
            start = u;
        }
        reach = if u == start { x[1] } else { reach.max(x[1]) };
    }
    if start < course.units.end {
        out.push((units[start as usize].x[0], reach, start..course.units.end));
    }
    out
}

/// A robot's ranks: lifts as high as racking lets one station's units fit in `reach` (at most
/// `highest` courses), each swept window by window, the sweep turning from lift to lift; in a
/// window, course by course from the base, back and forth.
fn reach_windows(
    courses: &[Course],
    units: &[Unit],
    bonding: Bonding,
    reach: f64,
    highest: usize,
) -> Vec<u32> {
    let mut wanted = Vec::with_capacity(units.len());
    let lift = if bonding.rake > 0.0 {
        ((reach / (2.0 * bonding.rake)).floor() as usize).clamp(1, highest.max(1))
    } else {
        highest.max(1)
    };
    let width = (reach - (lift - 1) as f64 * bonding.rake).max(reach / 2.0);
    let (x0, x1) = units
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), u| {
            (lo.min(u.x[0]), hi.max(u.x[1]))
        });
    let mut windows: Vec<(u32, usize, u32)> = Vec::new();
    for (l, range) in lifts(courses, lift).enumerate() {
        let forward = l % 2 == 0;
        windows.clear();
        for c in range.clone() {
            let racked = (c - range.start) as f64 * bonding.rake;
            for u in courses[c].units.clone() {
                let x = centre_x(&units[u as usize]);
                let along = if forward { x - x0 } else { x1 - x };
                let window = ((along + racked) / width).floor().max(0.0) as u32;
                windows.push((window, c, u));
            }
        }
        // Stable: by window, then course, each course by x.
        windows.sort_by_key(|&(w, c, _)| (w, c));
        let mut i = 0;
        while i < windows.len() {
            let (w, c, _) = windows[i];
            let j = i + windows[i..].iter().take_while(|e| (e.0, e.1) == (w, c)).count();
            let run = windows[i..j].iter().map(|e| e.2);
            // Back and forth inside the window, starting from the side the sweep came from.
            let from_left = forward == ((c - range.start) % 2 == 0);
            if from_left {
                wanted.extend(run);
            } else {
                wanted.extend(run.rev());
            }
            i = j;
        }
    }
    wanted
}

/// The travel, stations and lead of `order`.
fn measure(rules: &Sequence, courses: &[Course], units: &[Unit], order: &[u32]) -> Laying {
    let reach = rules.reach;
    let mut laying = Laying {
        travel: 0.0,
        stations: 0,
        lead_ahead: 0,
    };
    let mut left: Vec<u32> = courses.iter().map(|c| c.units.len() as u32).collect();
    let (mut lowest, mut highest) = (0usize, 0usize);
    let (mut lo, mut hi, mut last) = (f64::INFINITY, f64::NEG_INFINITY, None::<f64>);
    for &u in order {
        let unit = &units[u as usize];
        let x = centre_x(unit);
        if let Some(previous) = last {
            laying.travel += (x - previous).abs();
        }
        last = Some(x);
        if x.max(hi) - x.min(lo) > reach + EPS || laying.stations == 0 {
            laying.stations += 1;
            (lo, hi) = (x, x);
        } else {
            (lo, hi) = (lo.min(x), hi.max(x));
        }
        let c = unit.course as usize;
        left[c] -= 1;
        highest = highest.max(c);
        while lowest < left.len() && left[lowest] == 0 {
            lowest += 1;
        }
        if lowest < left.len() {
            laying.lead_ahead = laying.lead_ahead.max(highest.saturating_sub(lowest) as u32);
        }
    }
    laying
}
