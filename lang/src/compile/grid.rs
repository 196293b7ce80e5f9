//! Step 2, the layout line and the course grid.
//!
//! The layout line `x_ref` is where the pattern is locked to the wall; the tiling direction
//! says which way linear tiling runs and which way course offsets shift.
//!
//! The course grid is the gauge rod (*Schichtenmaß*): course heights are chosen so that sills
//! (a course's top), heads (the next course's bottom) and the wall's top fall on course lines.
//! Between two such lines (a stretch) the difference is spread over the stretch's bed joints
//! inside `bed_joint_range`; where that cannot reach, levelling courses of units cut to one
//! height fill it. A line the gauge cannot meet is left off it and reported.

use super::checks;
use super::openings::LocalOpening;
use super::{CourseKind, EPS};
use crate::asmrep::{Align, AsmRep, LengthRange, Levelling, Mode, RuleSpans, Top};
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

/// The gauge rod's rules (`layout.gauge`) and what of the other rules it needs, in mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GaugeRules {
    /// h_u.
    pub unit_height: f64,
    /// j_b, the nominal bed joint.
    pub bed_joint: f64,
    /// Every bed joint stays inside it.
    pub bed_joint_range: LengthRange,
    pub levelling: Levelling,
    /// h' of a levelling course is at least this (and less than h_u).
    pub levelling_min: f64,
    /// An opening edge this close to a course line counts as on it.
    pub tolerance: f64,
    pub top: Top,
    /// The courses a lintel takes over a head: no levelling course among them.
    pub lintel_courses: usize,
}

impl GaugeRules {
    pub fn new(rules: &AsmRep) -> GaugeRules {
        let gauge = &rules.layout.gauge;
        GaugeRules {
            unit_height: rules.block.height,
            bed_joint: rules.pattern.bed_joint,
            bed_joint_range: gauge.bed_joint_range,
            levelling: gauge.levelling,
            levelling_min: gauge.levelling_min,
            tolerance: gauge.tolerance,
            top: gauge.top,
            lintel_courses: rules.lintel.courses as usize,
        }
    }
}

/// A course line the gauge is asked to meet.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Edge {
    /// Opening `i`'s sill: a course's top.
    Sill(usize),
    /// Opening `i`'s head: the bottom of the course over it (the lintel's).
    Head(usize),
    /// The wall's top: the top course's top.
    Top,
    /// Level `i`: the top of a lower wall bonded to this one, which the two walls' courses
    /// share up to it (a gable over the eaves walls at its corners): a course's top.
    Level(usize),
}

/// Which face of a course a line is. At one height a course's top lies under the next
/// course's bottom (a bed joint between), so `Top` sorts first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
enum Side {
    Top,
    Bottom,
}

impl Edge {
    fn side(self) -> Side {
        match self {
            Edge::Head(_) => Side::Bottom,
            Edge::Sill(_) | Edge::Top | Edge::Level(_) => Side::Top,
        }
    }
}

/// One course's height band and kind.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Band {
    pub z_min: f64,
    pub z_max: f64,
    pub kind: CourseKind,
}

/// How the courses up to one course line the gauge meets were laid.
#[derive(Debug, Clone, PartialEq)]
pub struct Stretch {
    /// The courses between the line before and this one.
    pub courses: std::ops::Range<usize>,
    /// The edges on the line it ends on (several, where they lie within the tolerance).
    pub edges: Vec<Edge>,
    /// The course line it ends on, mm.
    pub line: f64,
    /// Its bed joints, all equal; how many it has (those under its courses, and the one over
    /// its last course when it ends under a head).
    pub joint: f64,
    pub joints: usize,
    /// Its levelling courses (empty if none), all cut to `levelling_height`.
    pub levelling: std::ops::Range<usize>,
    pub levelling_height: f64,
}

/// Why the gauge left a course line off.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Unmet {
    /// No courses of whole height with bed joints in range, nor levelling courses, fill the
    /// `distance` from the course line before it (at `from`).
    NoFit { from: f64, distance: f64 },
    /// Meeting it would leave no courses that reach the wall's top over it.
    BlocksTop,
}

/// A course line the gauge left off: the courses are cut around the opening there.
#[derive(Debug, Clone, PartialEq)]
pub struct Missed {
    pub edges: Vec<Edge>,
    /// The height of the line asked for, mm.
    pub z: f64,
    pub why: Unmet,
}

/// The courses of one wall, from the base up: the gauge rod's result.
#[derive(Debug, Clone, PartialEq)]
pub struct CourseGrid {
    bands: Vec<Band>,
    pub count: usize,
    /// What it was built with; its `tolerance` is the cutting's and the checks' as well.
    pub rules: GaugeRules,
    pub stretches: Vec<Stretch>,
    pub missed: Vec<Missed>,
}

/// A course line to meet: the edges it stands for, where it may lie and where it should.
#[derive(Debug, Clone)]
struct Target {
    side: Side,
    edges: Vec<Edge>,
    lo: f64,
    hi: f64,
    at: f64,
}

/// The line a stretch starts from.
#[derive(Debug, Clone, Copy)]
struct Line {
    z: f64,
    side: Side,
    /// Over a head: the lintel's courses come first.
    head: bool,
}

/// How one stretch is laid: `courses` courses, `levelling` of them cut to `height`, all
/// `joints` bed joints `joint`, reaching `reach` above its start.
#[derive(Debug, Clone, Copy)]
struct Plan {
    courses: usize,
    levelling: usize,
    height: f64,
    joint: f64,
    joints: usize,
    reach: f64,
}

/// A levelling course thinner than this is no course; it also bounds the search.
const LEVELLING_FLOOR: f64 = 1.0;

impl CourseGrid {
    pub fn new(rules: &GaugeRules, wall_height: f64, openings: &[LocalOpening]) -> CourseGrid {
        Self::with_levels(rules, wall_height, openings, &[])
    }

    /// The grid meeting `levels` (heights, mm) as well: each is met as the wall's top is, so a
    /// lower wall's courses and this one's are the same courses up to its top.
    pub fn with_levels(
        rules: &GaugeRules,
        wall_height: f64,
        openings: &[LocalOpening],
        levels: &[f64],
    ) -> CourseGrid {
        let targets = targets(rules, wall_height, openings, levels);
        let mut grid = CourseGrid {
            bands: Vec::new(),
            count: 0,
            rules: *rules,
            stretches: Vec::new(),
            missed: Vec::new(),
        };
        // Each met target with the line its stretch started from and its plan.
        let mut met: Vec<(usize, Line, Plan)> = Vec::new();
        let mut from = Line {
            z: 0.0,
            side: Side::Bottom,
            head: false,
        };
        let mut t = 0;
        while t < targets.len() {
            let target = &targets[t];
            if let Some(plan) = plan(rules, from, target) {
                met.push((t, from, plan));
                from = Line {
                    z: from.z + plan.reach,
                    side: target.side,
                    head: target.side == Side::Bottom,
                };
                t += 1;
                continue;
            }
            // A level is a lower wall's top, whose grid gives up the line under it too.
            let is_top = target
                .edges
                .iter()
                .any(|e| matches!(e, Edge::Top | Edge::Level(_)));
            match met.pop() {
                // The wall's top comes first: give up the line under it instead, and retry.
                Some((before, start, _)) if is_top => {
                    grid.missed.push(Missed {
                        edges: targets[before].edges.clone(),
                        z: targets[before].at,
                        why: Unmet::BlocksTop,
                    });
                    from = start;
                }
                last => {
                    met.extend(last);
                    grid.missed.push(Missed {
                        edges: target.edges.clone(),
                        z: target.at,
                        why: Unmet::NoFit {
                            from: from.z,
                            distance: target.at - from.z,
                        },
                    });
                    t += 1;
                }
            }
        }
        grid.missed.sort_by(|a, b| a.z.total_cmp(&b.z));
        for (t, start, plan) in met {
            let first = grid.bands.len();
            let (line, levelling) = lay_stretch(rules, start, targets[t].side, &plan, &mut grid.bands);
            grid.stretches.push(Stretch {
                courses: first..grid.bands.len(),
                edges: targets[t].edges.clone(),
                line,
                joint: plan.joint,
                joints: plan.joints,
                levelling: first + levelling.start..first + levelling.end,
                levelling_height: plan.height,
            });
        }
        // Over the last line met, courses at the nominal pitch while they fit (today's grid
        // where nothing is asked for; the open top).
        let mut z = match grid.stretches.last() {
            None => 0.0,
            Some(s) if s.edges[0].side() == Side::Top => s.line + rules.bed_joint,
            Some(s) => s.line,
        };
        if grid
            .stretches
            .last()
            .is_none_or(|s| !s.edges.contains(&Edge::Top))
        {
            while z + rules.unit_height <= wall_height + EPS {
                grid.bands.push(Band {
                    z_min: z,
                    z_max: z + rules.unit_height,
                    kind: CourseKind::Regular,
                });
                z += rules.unit_height + rules.bed_joint;
            }
        }
        grid.count = grid.bands.len();
        grid
    }

    /// The height band `[z_min, z_max]` of course `c`.
    pub fn band(&self, course: usize) -> (f64, f64) {
        let b = &self.bands[course];
        (b.z_min, b.z_max)
    }

    pub fn kind(&self, course: usize) -> CourseKind {
        self.bands[course].kind
    }

    pub fn bands(&self) -> &[Band] {
        &self.bands
    }

    /// The top of the top course (0 when no course fits).
    pub fn top(&self) -> f64 {
        self.bands.last().map_or(0.0, |b| b.z_max)
    }
}

/// The course lines to meet, by height: sills and heads off the base and the top, and the top
/// when it is closed. Edges of one side closer together than the tolerance are one line, which
/// may lie anywhere within the tolerance of each (never over the wall's top) and should lie
/// midway, or on the top.
fn targets(rules: &GaugeRules, height: f64, openings: &[LocalOpening], levels: &[f64]) -> Vec<Target> {
    let tol = rules.tolerance;
    let mut edges: Vec<(f64, Edge)> = Vec::with_capacity(2 * openings.len() + levels.len() + 1);
    for (i, o) in openings.iter().enumerate() {
        if o.z_min > tol {
            edges.push((o.z_min, Edge::Sill(i)));
        }
        if o.z_max < height - tol {
            edges.push((o.z_max, Edge::Head(i)));
        }
    }
    for (i, &z) in levels.iter().enumerate() {
        if z > tol && z < height - tol {
            edges.push((z, Edge::Level(i)));
        }
    }
    if rules.top == Top::Closed {
        edges.push((height, Edge::Top));
    }
    edges.sort_by(|a, b| a.0.total_cmp(&b.0));
    let mut targets: Vec<Target> = Vec::new();
    for side in [Side::Top, Side::Bottom] {
        let mut run: Vec<(f64, Edge)> = Vec::new();
        for &(z, edge) in edges.iter().filter(|e| e.1.side() == side) {
            if run.first().is_some_and(|first| z - first.0 >= tol) {
                targets.push(merged(&run, side, tol, height));
                run.clear();
            }
            run.push((z, edge));
        }
        if !run.is_empty() {
            targets.push(merged(&run, side, tol, height));
        }
    }
    targets.sort_by(|a, b| a.at.total_cmp(&b.at).then(a.side.cmp(&b.side)));
    targets
}

/// One line for edges of one side (by height) within the tolerance of the first.
fn merged(run: &[(f64, Edge)], side: Side, tol: f64, height: f64) -> Target {
    let (low, high) = (run[0].0, run[run.len() - 1].0);
    let edges: Vec<Edge> = run.iter().map(|e| e.1).collect();
    // A lower wall's top is met as that wall meets it: on it, or under it.
    let level = run.iter().find(|e| matches!(e.1, Edge::Level(_))).map(|e| e.0);
    let (at, ceiling) = match level {
        _ if edges.contains(&Edge::Top) => (height, height),
        Some(z) => (z, z),
        None => ((low + high) / 2.0, height),
    };
    Target {
        side,
        edges,
        lo: (high - tol).max(0.0),
        hi: (low + tol).min(ceiling),
        at,
    }
}

/// The best way to lay the stretch from `from` to a line in `to`'s window, if any: fewest
/// levelling courses first; then reaching `to.at` exactly, with joints nearest the nominal;
/// else the nearest line in the window.
fn plan(rules: &GaugeRules, from: Line, to: &Target) -> Option<Plan> {
    let (h, nominal, range) = (rules.unit_height, rules.bed_joint, rules.bed_joint_range);
    let least = rules.levelling_min.max(LEVELLING_FLOOR).min(h);
    let (lo, hi, want) = (to.lo - from.z, to.hi - from.z, to.at - from.z);
    // Joints: one between each two courses, one over the course top it starts from, one under
    // the course bottom it ends on. So n courses have n + extra − 1 joints.
    let extra = usize::from(from.side == Side::Top) + usize::from(to.side == Side::Bottom);
    let lintel = if from.head { rules.lintel_courses } else { 0 };
    let shortest =
        |n: usize, k: usize| (n - k) as f64 * h + k as f64 * least + (n + extra - 1) as f64 * range.min;
    let mut k = 0;
    loop {
        let n_first = if k == 0 {
            1 - extra.min(1)
        } else {
            (k + lintel).max(1 - extra.min(1))
        };
        if shortest(n_first, k) > hi + EPS {
            return None;
        }
        let mut best: Option<(Plan, bool, f64)> = None;
        let mut n = n_first;
        while shortest(n, k) <= hi + EPS {
            let joints = n + extra - 1;
            let regular = (n - k) as f64 * h;
            let solve_joint = |height: f64| {
                if joints == 0 {
                    nominal
                } else {
                    ((want - regular - k as f64 * height) / joints as f64).clamp(range.min, range.max)
                }
            };
            let (height, joint) = if k == 0 {
                (h, solve_joint(0.0))
            } else {
                // Joints at the nominal where the levelling height can take the rest.
                let exact = (want - regular - joints as f64 * nominal) / k as f64;
                if (least..=h).contains(&exact) {
                    (exact, nominal)
                } else {
                    let height = exact.clamp(least, h);
                    (height, solve_joint(height))
                }
            };
            let reach = regular + k as f64 * height + joints as f64 * joint;
            if reach >= lo - EPS && reach <= hi + EPS {
                let miss = (reach - want).abs();
                let exact = miss <= EPS;
                let cost = if !exact {
                    miss
                } else if joints == 0 {
                    0.0
                } else {
                    (joint - nominal).abs()
                };
                let better = best
                    .as_ref()
                    .is_none_or(|b| (exact && !b.1) || (exact == b.1 && cost < b.2 - EPS));
                if better {
                    let plan = Plan {
                        courses: n,
                        levelling: k,
                        height,
                        joint,
                        joints,
                        reach,
                    };
                    best = Some((plan, exact, cost));
                }
            }
            n += 1;
        }
        if let Some((plan, _, _)) = best {
            return Some(plan);
        }
        k += 1;
    }
}

/// Appends the stretch's bands from `from` to a line on `to`'s side; returns that line and
/// which of the stretch's courses are levelling courses.
fn lay_stretch(
    rules: &GaugeRules,
    from: Line,
    to: Side,
    plan: &Plan,
    bands: &mut Vec<Band>,
) -> (f64, std::ops::Range<usize>) {
    let skip = if from.head { rules.lintel_courses } else { 0 };
    let levelling = match (plan.levelling, rules.levelling) {
        (0, _) => 0..0,
        (k, Levelling::Base) => skip..skip + k,
        (k, Levelling::Top) => plan.courses - k..plan.courses,
    };
    if plan.courses == 0 {
        return (from.z + plan.joints as f64 * plan.joint, levelling);
    }
    let mut z = from.z + if from.side == Side::Top { plan.joint } else { 0.0 };
    for i in 0..plan.courses {
        let (height, kind) = if levelling.contains(&i) {
            (plan.height, CourseKind::Levelling)
        } else {
            (rules.unit_height, CourseKind::Regular)
        };
        bands.push(Band {
            z_min: z,
            z_max: z + height,
            kind,
        });
        z += height + plan.joint;
    }
    let top = z - plan.joint;
    let line = if to == Side::Bottom { z } else { top };
    (line, levelling)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn nf() -> GaugeRules {
        let rules: AsmRep = serde_json::from_str(super::super::tests::RULES_B).unwrap();
        GaugeRules::new(&rules)
    }

    /// 248 × 300 × 249 mm blocks with 1 mm bed joints.
    fn blocks() -> GaugeRules {
        let mut rules: AsmRep = serde_json::from_str(super::super::tests::RULES_B).unwrap();
        (rules.block.height, rules.pattern.bed_joint) = (249.0, 1.0);
        // What the checker lowers for these blocks: 1 mm − 2 mm (not below 0) .. 1 mm + 4 mm.
        rules.layout.gauge.bed_joint_range = LengthRange { min: 0.0, max: 5.0 };
        rules.layout.gauge.levelling_min = 83.0;
        GaugeRules::new(&rules)
    }

    fn opening(id: &str, z_min: f64, z_max: f64) -> LocalOpening {
        LocalOpening {
            id: id.into(),
            x_min: 500.0,
            x_max: 1500.0,
            z_min,
            z_max,
        }
    }

    fn tops(grid: &CourseGrid) -> Vec<f64> {
        grid.bands().iter().map(|b| b.z_max).collect()
    }

    fn bottoms(grid: &CourseGrid) -> Vec<f64> {
        grid.bands().iter().map(|b| b.z_min).collect()
    }

    fn on(lines: &[f64], z: f64) -> bool {
        lines.iter().any(|l| (l - z).abs() <= 1e-9)
    }

    /// Every bed joint inside the range; every course of the unit's height or a levelling
    /// course no lower than levelling_min.
    fn assert_courses_legal(grid: &CourseGrid, g: &GaugeRules) {
        let bands = grid.bands();
        assert!(bands[0].z_min.abs() <= 1e-9, "course 0 starts on the base");
        for pair in bands.windows(2) {
            let joint = pair[1].z_min - pair[0].z_max;
            let range = g.bed_joint_range;
            assert!(
                joint >= range.min - 1e-9 && joint <= range.max + 1e-9,
                "bed joint {joint} in {bands:?}"
            );
        }
        for b in bands {
            let h = b.z_max - b.z_min;
            match b.kind {
                CourseKind::Regular => assert!((h - g.unit_height).abs() <= 1e-9),
                CourseKind::Levelling => {
                    assert!(h >= g.levelling_min - 1e-9 && h < g.unit_height)
                }
            }
        }
    }

    #[test]
    fn a_lower_walls_top_is_met_as_that_wall_meets_it() {
        // Eaves walls of 2,740 mm (off the 83 mm pitch) with a sill at 900, and a gable over
        // them to 4,620: the gable's courses are the eaves walls' up to their top.
        let g = nf();
        let sill = [opening("w", 900.0, 2100.0)];
        let eaves = CourseGrid::new(&g, 2740.0, &sill);
        let gable = CourseGrid::with_levels(&g, 4620.0, &sill, &[2740.0]);
        assert!((eaves.top() - 2740.0).abs() < 1e-9, "{}", eaves.top());
        assert_eq!(&gable.bands()[..eaves.count], eaves.bands());
        assert!(gable.count > eaves.count + 20);
        assert!(gable.stretches.iter().any(|s| s.edges == [Edge::Level(0)]));
        assert_courses_legal(&gable, &g);
    }

    #[test]
    fn without_targets_courses_stack_at_the_nominal_pitch() {
        let g = GaugeRules {
            top: Top::Open,
            ..nf()
        };
        let grid = CourseGrid::new(&g, 3000.0, &[]);
        assert_eq!(grid.count, 36);
        assert_eq!(grid.band(10), (830.0, 901.0));
        assert_eq!(grid.top(), 2976.0);
        assert!(grid.stretches.is_empty() && grid.missed.is_empty());
    }

    #[test]
    fn nf_bed_joints_put_a_900_mm_sill_and_a_3000_mm_top_on_course_lines() {
        let g = nf();
        let grid = CourseGrid::new(&g, 3000.0, &[opening("W1", 900.0, 2100.0)]);
        assert_courses_legal(&grid, &g);
        // The fixed pitch put course 10 at 830–901, 1 mm over the sill.
        let (z0, z1) = grid.band(10);
        assert!(
            (z0 - 829.0).abs() < 1e-9 && (z1 - 900.0).abs() < 1e-9,
            "{z0} {z1}"
        );
        assert!((grid.top() - 3000.0).abs() < 1e-9);
        assert!(on(&bottoms(&grid), 2100.0), "the head is a course's bottom");
        assert!(grid.missed.is_empty());
        let joints: Vec<f64> = grid.stretches.iter().map(|s| s.joint).collect();
        assert!((joints[0] - 11.9).abs() < 1e-9, "{joints:?}");
        assert!(grid.bands().iter().all(|b| b.kind == CourseKind::Regular));
    }

    #[test]
    fn blocks_of_249_mm_need_levelling_courses_for_sills_at_800_and_950_mm() {
        let g = blocks();
        assert_eq!((g.bed_joint_range.min, g.bed_joint_range.max), (0.0, 5.0));
        // Heads on the courses' pitch over the sill at 950 (4 · 250 + 1) and under the top.
        let openings = [opening("A", 800.0, 1951.0), opening("B", 950.0, 1951.0)];
        let grid = CourseGrid::new(&g, 2700.0, &openings);
        assert_courses_legal(&grid, &g);
        let tops = tops(&grid);
        assert!(on(&tops, 800.0) && on(&tops, 950.0), "{tops:?}");
        assert!((grid.top() - 2700.0).abs() < 1e-9);
        assert!(grid.missed.is_empty(), "{:?}", grid.missed);
        let levelling: Vec<(usize, f64)> = (0..grid.count)
            .filter(|&c| grid.kind(c) == CourseKind::Levelling)
            .map(|c| (c, grid.band(c).1 - grid.band(c).0))
            .collect();
        // Two cut to 149.5 mm at the base fill 800 mm; one of 149 mm the 150 mm between sills.
        let expected = [(0, 149.5), (1, 149.5), (4, 149.0)];
        assert_eq!(levelling.len(), expected.len(), "{levelling:?}");
        for ((c, h), (ec, eh)) in levelling.iter().zip(expected) {
            assert!(*c == ec && (h - eh).abs() < 1e-9, "{levelling:?}");
        }
    }

    #[test]
    fn levelling_at_the_top_goes_under_the_line_it_meets() {
        let g = GaugeRules {
            levelling: Levelling::Top,
            ..blocks()
        };
        let grid = CourseGrid::new(&g, 2700.0, &[opening("A", 800.0, 2000.0)]);
        assert_courses_legal(&grid, &g);
        assert!(on(&tops(&grid), 800.0));
        let first = &grid.stretches[0];
        assert_eq!(first.levelling, 2..4, "under the sill, not on the base");
    }

    #[test]
    fn a_door_to_the_floor_asks_for_no_line_at_its_sill() {
        let g = nf();
        let grid = CourseGrid::new(&g, 3000.0, &[opening("D", 0.0, 2010.0)]);
        assert_courses_legal(&grid, &g);
        let edges: Vec<&[Edge]> = grid.stretches.iter().map(|s| &s.edges[..]).collect();
        assert_eq!(edges, [&[Edge::Head(0)][..], &[Edge::Top][..]]);
        assert!(on(&bottoms(&grid), 2010.0));
    }

    #[test]
    fn an_opening_reaching_the_top_asks_for_no_line_at_its_head() {
        let g = nf();
        let grid = CourseGrid::new(&g, 3000.0, &[opening("O", 1000.0, 3000.0)]);
        let edges: Vec<&[Edge]> = grid.stretches.iter().map(|s| &s.edges[..]).collect();
        assert_eq!(edges, [&[Edge::Sill(0)][..], &[Edge::Top][..]]);
        assert!(on(&tops(&grid), 1000.0));
    }

    #[test]
    fn an_open_top_stops_at_the_last_course_that_fits() {
        let g = GaugeRules {
            top: Top::Open,
            ..nf()
        };
        let grid = CourseGrid::new(&g, 3000.0, &[opening("W1", 900.0, 2100.0)]);
        assert_courses_legal(&grid, &g);
        assert!(on(&tops(&grid), 900.0) && on(&bottoms(&grid), 2100.0));
        // Over the head the nominal pitch: 2100 + 10 · 83 + 71 = 3001 does not fit.
        let top = 2100.0 + 9.0 * 83.0 + 71.0;
        assert!((grid.top() - top).abs() < 1e-9, "{}", grid.top());
    }

    #[test]
    fn edges_closer_than_the_tolerance_are_one_line_within_it_of_each() {
        let g = GaugeRules {
            tolerance: 5.0,
            ..nf()
        };
        let openings = [opening("A", 900.0, 2100.0), opening("B", 904.0, 2100.0)];
        let grid = CourseGrid::new(&g, 3000.0, &openings);
        assert_eq!(grid.stretches[0].edges, [Edge::Sill(0), Edge::Sill(1)]);
        assert!((grid.stretches[0].line - 902.0).abs() < 1e-9);
        assert!(grid.missed.is_empty());
    }

    #[test]
    fn a_sill_closer_to_a_head_than_a_course_fits_is_left_off() {
        let g = nf();
        // B's sill 40 mm over A's head: less than a course, more than a joint.
        let openings = [opening("A", 900.0, 1500.0), opening("B", 1540.0, 2100.0)];
        let grid = CourseGrid::new(&g, 3000.0, &openings);
        assert_courses_legal(&grid, &g);
        assert_eq!(grid.missed.len(), 1, "{:?}", grid.missed);
        assert_eq!(grid.missed[0].edges, [Edge::Sill(1)]);
        let from = match grid.missed[0].why {
            Unmet::NoFit { from, .. } => from,
            Unmet::BlocksTop => panic!("{:?}", grid.missed),
        };
        assert!((from - 1500.0).abs() < 1e-9);
        assert!((grid.top() - 3000.0).abs() < 1e-9);
    }

    #[test]
    fn the_top_is_kept_over_a_head_just_under_it() {
        let g = nf();
        // 50 mm over the head: no room for the lintel's course, so the head gives way.
        let grid = CourseGrid::new(&g, 3000.0, &[opening("A", 900.0, 2950.0)]);
        assert_courses_legal(&grid, &g);
        assert_eq!(grid.missed.len(), 1);
        assert_eq!(grid.missed[0].edges, [Edge::Head(0)]);
        assert_eq!(grid.missed[0].why, Unmet::BlocksTop);
        assert!((grid.top() - 3000.0).abs() < 1e-9);
    }

    #[test]
    fn an_edge_within_the_tolerance_is_met_without_levelling() {
        let g = nf();
        // 72 mm: one course of 71 mm is 1 mm short, inside the 3 mm tolerance.
        let grid = CourseGrid::new(&g, 3000.0, &[opening("A", 72.0, 2100.0)]);
        assert_eq!(grid.band(0), (0.0, 71.0));
        assert_eq!(grid.kind(0), CourseKind::Regular);
        assert!(grid.missed.is_empty());
    }
}
