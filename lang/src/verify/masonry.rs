//! The masonry checks: whether the wall can be built as a mason would, beyond the spec being
//! consistent. Every failure names the course, the place and the rule it breaks.
//!
//! * head joints of adjacent courses at least `pattern.overlap` apart (not for stack bond), on
//!   each face of a wall of several leaves;
//! * no collar joint (between leaves) through more courses than the bond's courses allow;
//! * closers only next to a stopped end, none shorter than a queen closer;
//! * no hole: nothing left open in a course wider than J_range's maximum but an opening, a
//!   lintel or what the rules leave open (`shift`, `pier` gaps);
//! * bed joints inside the bed-joint range, and no wider gap under a sill, over a head or at the
//!   top (unless the top is left open);
//! * a lintel over every opening below the top, at its head, bearing far enough each side,
//!   `lintel.courses` courses high;
//! * every unit above the base bearing on what is under it over at least half its length, and
//!   on a lintel where it lies over an opening.

use super::{
    carries, covered, cuts_course, facing, figure_in_message, in_message, local_box, mm, overlap, Band, Bx,
    CourseUnits, Facing, HeadJoint, Report, TOL,
};
use crate::asmrep::{AsmRep, Bond, CourseLay, LengthRange, NarrowPier, Top};
use crate::codes::Code;
use crate::spec::{SpecGap, SpecKind, SpecUnit, TaskSpec};

/// The codes of the masonry checks; the verifier's other codes check that the spec is
/// consistent.
pub const MASONRY_CODES: &[Code] = &[
    Code::E0619,
    Code::E0620,
    Code::E0621,
    Code::E0622,
    Code::E0623,
    Code::E0624,
    Code::E0625,
    Code::E0626,
    Code::E0627,
    Code::E0628,
    Code::E0629,
    Code::E0631,
    Code::E0632,
    Code::E0633,
];

/// The rules the masonry checks read, in mm.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct MasonryRules {
    pub bond: Bond,
    /// `pattern.overlap`: the least distance between head joints of adjacent courses.
    pub overlap: f64,
    /// `layout.gauge.bed_joint_range`.
    pub bed_joints: LengthRange,
    /// `layout.gauge.tolerance`: how far an opening edge may be from a course line.
    pub tolerance: f64,
    /// `layout.gauge.top = open`: the space over the top course is left (for a slab joint).
    pub top_open: bool,
    /// `lintel.bearing`: how far a lintel reaches past each jamb.
    pub bearing: f64,
    /// `lintel.courses`: how many courses high a lintel is.
    pub lintel_courses: usize,
    /// `layout.edge.narrow_pier = leave`: piers narrower than `min_cut` are left for in-situ work.
    pub leave_narrow_piers: bool,
    /// (w_u − j_h) / 2: a queen closer's width along the wall, the least a closer may be.
    pub queen_closer: f64,
    /// l_u + j_h: how far from a stopped end a closer may lie.
    pub module: f64,
    /// l_u: how far collar joints of adjacent courses must overlap to run on.
    pub unit_length: f64,
    /// Through how many courses a collar joint may run: the longest run of courses without
    /// headers in the bond's repeating `courses`; `None` when they have no header course.
    pub collar_run: Option<usize>,
}

impl MasonryRules {
    pub fn new(rules: &AsmRep) -> Self {
        let gauge = &rules.layout.gauge;
        MasonryRules {
            bond: rules.pattern.bond,
            overlap: rules.pattern.overlap,
            bed_joints: gauge.bed_joint_range,
            tolerance: gauge.tolerance,
            top_open: gauge.top == Top::Open,
            bearing: rules.lintel.bearing,
            lintel_courses: rules.lintel.courses as usize,
            leave_narrow_piers: rules.layout.edge.narrow_pier == NarrowPier::Leave,
            queen_closer: (rules.block.width - rules.pattern.head_joint) / 2.0,
            module: rules.block.length + rules.pattern.head_joint,
            unit_length: rules.block.length,
            collar_run: collar_run(&rules.pattern.courses),
        }
    }

    /// The widest vertical gap left under a sill, over a head or at the top.
    fn widest_vertical_gap(&self) -> f64 {
        self.bed_joints.max + self.tolerance
    }
}

/// The longest run of courses without headers in the repeating `courses` (at least 1: a header
/// course after each); `None` when none is a header course: nothing bonds the leaves.
fn collar_run(courses: &[crate::asmrep::Course]) -> Option<usize> {
    let n = courses.len();
    // A Flemish course ties the leaves with its headers as a header course does.
    let is_header = |k: usize| courses[k % n].lay != CourseLay::Stretcher;
    let first = (0..n).find(|&k| is_header(k))?;
    // From a header course round the list back to it, the runs between header courses.
    let (mut longest, mut run) = (1, 0);
    for k in first + 1..=first + n {
        run = if is_header(k) { 0 } else { run + 1 };
        longest = longest.max(run);
    }
    Some(longest)
}

/// Head joints of adjacent courses closer than the overlap, on each face: the front face (each
/// course's first row from y = 0) and the back face (its last row); a course through the wall
/// (a header course) shows its joints on both. `joints` holds each course's head joints by row,
/// each by x. A wall of one row a course has one face to check.
pub(super) fn straight_joints(rules: &MasonryRules, joints: &[Vec<Vec<HeadJoint>>], r: &mut Report) {
    if !rules.bond.keeps_overlap() {
        return;
    }
    let face = |back: bool| -> Vec<&[HeadJoint]> {
        joints
            .iter()
            .map(|rows| if back { rows.last() } else { rows.first() }.map_or(&[][..], Vec::as_slice))
            .collect()
    };
    if joints.iter().all(|rows| rows.len() <= 1) {
        straight_joints_on(rules, &face(false), "", r);
    } else {
        straight_joints_on(rules, &face(false), " on the front face", r);
        straight_joints_on(rules, &face(true), " on the back face", r);
    }
}

/// Head joints of adjacent courses closer than the overlap on one face (`on`, for the message):
/// the worst pair of each two courses. Two joints between built units are as built; a joint
/// beside a built unit may be the built tolerance off.
fn straight_joints_on(rules: &MasonryRules, joints: &[&[HeadJoint]], on: &str, r: &mut Report) {
    for (k, pair) in joints.windows(2).enumerate() {
        let (below, above) = (pair[0], pair[1]);
        let mut worst = None::<(f64, f64, f64)>;
        let mut close = 0;
        let mut j = 0;
        for joint in above {
            let x = joint.x;
            // Both are sorted: the nearest joint below is at j or j + 1.
            while j + 1 < below.len() && below[j + 1].x <= x {
                j += 1;
            }
            let nearest = below[j..below.len().min(j + 2)]
                .iter()
                .map(|b| ((x - b.x).abs(), b))
                .min_by(|a, b| a.0.total_cmp(&b.0));
            let Some((d, b)) = nearest else { break };
            let (b, built) = (b.x, [b.built, joint.built]);
            if built == [2, 2] {
                continue;
            }
            let slack = if built.iter().any(|&n| n > 0) {
                r.built_tolerance
            } else {
                0.0
            };
            if d < rules.overlap - TOL - slack {
                close += 1;
                if worst.is_none_or(|w| d < w.0) {
                    worst = Some((d, b, x));
                }
            }
        }
        if let Some((d, b, x)) = worst {
            r.fail(
                Code::E0619,
                format_args!(
                    "courses {k} and {}{on}: head joints at x = {} and {} mm are {} apart, closer than the overlap {} (pattern.overlap); head joints of course {} closer than it: {close}",
                    k + 1,
                    figure_in_message(b),
                    figure_in_message(x),
                    in_message(d),
                    in_message(rules.overlap),
                    k + 1
                ),
            );
        }
    }
}

/// A declared `jamb` or `end` gap wider than J_range's maximum is a hole.
pub(super) fn no_hole(spec: &TaskSpec, course: usize, gap: &SpecGap, r: &mut Report) {
    let max = spec.asmrep.layout.edge.joint_range.max;
    let width = mm(gap.x_max - gap.x_min);
    if width > max + TOL {
        r.fail(
            Code::E0620,
            format_args!(
                "course {course}: x = {} .. {} mm is left open ({}), wider than joint_range's maximum {}: a hole (layout.edge.joint_range)",
                figure_in_message(mm(gap.x_min)),
                figure_in_message(mm(gap.x_max)),
                in_message(width),
                in_message(max)
            ),
        );
    }
}

/// Whether a `pier` gap is one the rules leave open: a whole pier (from a stopped end to a
/// stopped end: a jamb, a wall end or the reference face) narrower than `min_cut`.
pub(super) fn pier_left_open(
    spec: &TaskSpec,
    rules: &MasonryRules,
    course: &CourseUnits,
    gap: &SpecGap,
) -> bool {
    let (x0, x1) = (mm(gap.x_min), mm(gap.x_max));
    let stopped = |x: f64| is_stopped_end(spec, rules, course.index as u32, course.band.z, x);
    rules.leave_narrow_piers && x1 - x0 < spec.asmrep.layout.edge.min_cut + TOL && stopped(x0) && stopped(x1)
}

/// Whether `x` is a stopped end of course `course` (height band `z`): the wall's end, the
/// reference face, a jamb of an opening open at that height, or the edge of a gap the rules
/// leave (linear mode's stretch behind the line). The edge policy lays every stretch between
/// two of them flush, so piers and lintels end there.
pub(super) fn is_stopped_end(
    spec: &TaskSpec,
    rules: &MasonryRules,
    course: u32,
    z: [f64; 2],
    x: f64,
) -> bool {
    near_stopped_end(spec, rules, (course, z), x, TOL)
}

/// [`is_stopped_end`] within `tol` (a built unit's end may be the built tolerance off).
pub(super) fn near_stopped_end(
    spec: &TaskSpec,
    rules: &MasonryRules,
    (course, z): (u32, [f64; 2]),
    x: f64,
    tol: f64,
) -> bool {
    let length = mm(spec.wall.length);
    x <= tol || x >= length - tol || stopped_ends(spec, rules, course, z).any(|e| (e - x).abs() <= tol)
}

/// The stopped ends of course `course` (height band `z`), as [`is_stopped_end`] knows them.
fn stopped_ends<'s>(
    spec: &'s TaskSpec,
    rules: &'s MasonryRules,
    course: u32,
    z: [f64; 2],
) -> impl Iterator<Item = f64> + 's {
    let jambs = spec
        .wall
        .openings
        .iter()
        .filter(move |o| overlap([mm(o.z_min), mm(o.z_max)], z) > rules.tolerance)
        .flat_map(|o| [mm(o.x_min), mm(o.x_max)]);
    let gaps = spec
        .gaps
        .iter()
        .filter(move |g| g.course == course)
        .flat_map(|g| [mm(g.x_min), mm(g.x_max)]);
    let joins = spec
        .wall
        .joins
        .iter()
        .filter(move |j| j.holds(course))
        .flat_map(|j| [mm(j.x_min), mm(j.x_max)]);
    [0.0, mm(spec.wall.length)]
        .into_iter()
        .chain(spec.wall.reference_face_x.map(mm))
        .chain(jambs)
        .chain(gaps)
        .chain(joins)
}

/// A collar joint: the plane between two rows of a course, at `y`, where units of the front
/// one end at it, over `x`, from course `from` up.
struct CollarRun {
    y: f64,
    x: [f64; 2],
    from: usize,
}

/// The collar joints of a course: between each two rows with space between them, at its middle,
/// over the stretches where the front row's units end at it (joined over head joints).
fn collar_stretches(spec: &TaskSpec, course: &CourseUnits) -> Vec<(f64, [f64; 2])> {
    let joint = spec.asmrep.layout.edge.joint_range.max;
    let mut out: Vec<(f64, [f64; 2])> = Vec::new();
    for pair in course.rows.windows(2) {
        let (front, back) = (&pair[0], &pair[1]);
        if back.y[0] - front.y[1] <= TOL {
            continue;
        }
        let y = (front.y[1] + back.y[0]) / 2.0;
        let first = out.len();
        for &i in &front.members {
            let b = local_box(&spec.units[i]);
            if b.y[1] > back.y[0] + TOL {
                continue; // through the joint: it bonds the rows here
            }
            match out[first..].last_mut() {
                Some((_, x)) if b.x[0] <= x[1] + joint + TOL => x[1] = x[1].max(b.x[1]),
                _ => out.push((y, b.x)),
            }
        }
    }
    out
}

/// No collar joint runs through more courses than the bond allows (`collar_run`): where it
/// does, the leaves stand side by side unbonded (a header course left out). A run goes on in
/// the next course where a collar joint lies at the same y, overlapping it by more than a unit.
pub(super) fn collar_joints(spec: &TaskSpec, rules: &MasonryRules, courses: &[CourseUnits], r: &mut Report) {
    let Some(allowed) = rules.collar_run else {
        return;
    };
    let finish = |run: &CollarRun, to: usize, r: &mut Report| {
        let through = to + 1 - run.from;
        if through > allowed {
            r.fail(
                Code::E0631,
                format_args!(
                    "a collar joint at y = {} mm runs through courses {} .. {to} ({through} courses) at x = {} .. {} mm, more than the {allowed} the bond's courses allow (pattern.courses): no header course bonds the leaves there",
                    figure_in_message(run.y),
                    run.from,
                    figure_in_message(run.x[0]),
                    figure_in_message(run.x[1])
                ),
            );
        }
    };
    let mut open: Vec<CollarRun> = Vec::new();
    for course in courses {
        let mut went_on = vec![false; open.len()];
        let mut next = Vec::new();
        for (y, x) in collar_stretches(spec, course) {
            let before = next.len();
            for (k, run) in open.iter().enumerate() {
                let common = [run.x[0].max(x[0]), run.x[1].min(x[1])];
                if (run.y - y).abs() <= TOL && common[1] - common[0] > rules.unit_length + TOL {
                    went_on[k] = true;
                    next.push(CollarRun {
                        y,
                        x: common,
                        from: run.from,
                    });
                }
            }
            if next.len() == before {
                next.push(CollarRun {
                    y,
                    x,
                    from: course.index,
                });
            }
        }
        for (run, _) in open.iter().zip(&went_on).filter(|(_, &on)| !on) {
            finish(run, course.index - 1, r);
        }
        open = next;
    }
    for run in &open {
        finish(run, courses.len() - 1, r);
    }
}

/// A closer (a header cut along the wall) lies within l_u + j_h of a stopped end of its course
/// (a wall's end, a jamb, the edge of a gap the rules leave, a lintel's end), and is no shorter
/// than a queen closer. Shorter than `min_cut` too, it is a sliver, which the size check reports.
pub(super) fn closers(spec: &TaskSpec, rules: &MasonryRules, courses: &[CourseUnits], r: &mut Report) {
    let (width, min_cut) = (spec.asmrep.block.width, spec.asmrep.layout.edge.min_cut);
    for course in courses {
        let lintel_ends: Vec<f64> = course
            .members
            .iter()
            .map(|&i| &spec.units[i])
            .filter(|u| u.kind == SpecKind::Lintel)
            .flat_map(|u| [mm(u.local.x_min), mm(u.local.x_max)])
            .collect();
        for &i in &course.members {
            let u = &spec.units[i];
            let along = mm(u.size[1]);
            // A closer as built is where it was laid.
            if u.kind == SpecKind::Lintel
                || u.status.is_some()
                || facing(spec, u) != Some(Facing::Header)
                || along >= width - TOL
            {
                continue;
            }
            let b = local_box(u);
            let at = format!(
                "closer {} in course {} (x = {} .. {} mm)",
                u.id,
                course.index,
                figure_in_message(b.x[0]),
                figure_in_message(b.x[1])
            );
            let nearest = stopped_ends(spec, rules, u.course, course.band.z)
                .chain(lintel_ends.iter().copied())
                .map(|e| (e - b.x[1]).max(b.x[0] - e).max(0.0))
                .fold(f64::INFINITY, f64::min);
            if nearest > rules.module + TOL {
                r.fail(
                    Code::E0632,
                    format_args!(
                        "{at} lies {} from the nearest stopped end, more than a unit and a head joint ({}): a closer belongs next to a wall's end, a jamb or a lintel's end",
                        in_message(nearest),
                        in_message(rules.module)
                    ),
                );
            }
            // A pier too narrow for a queen closer (between stopped ends, a lintel's end among
            // them) is filled with what fits, as the rules ask.
            let joint_max = spec.asmrep.layout.edge.joint_range.max;
            let stopped = |x: f64| {
                is_stopped_end(spec, rules, u.course, b.z, x)
                    || lintel_ends.iter().any(|&e| (e - x).abs() <= joint_max + TOL)
            };
            let filled_pier = !rules.leave_narrow_piers && stopped(b.x[0]) && stopped(b.x[1]);
            if along < rules.queen_closer - TOL && along >= min_cut - TOL && !filled_pier {
                r.fail(
                    Code::E0632,
                    format_args!(
                        "{at} is {} along the wall, shorter than a queen closer (w_u − j_h) / 2 = {}",
                        in_message(along),
                        in_message(rules.queen_closer)
                    ),
                );
            }
        }
    }
}

/// In a bond with headers every course fills the wall's thickness: its rows (leaves, or headers
/// through the wall) run from face to face with no more than a collar joint between them. Each
/// row is partitioned along the wall on its own, so a leaf missing for a whole course would
/// otherwise pass.
pub(super) fn thickness_filled(spec: &TaskSpec, courses: &[CourseUnits], r: &mut Report) {
    let pattern = &spec.asmrep.pattern;
    if pattern.courses.is_empty() {
        return;
    }
    let collar = pattern.collar_joint.unwrap_or(pattern.head_joint);
    let thickness = mm(spec.wall.thickness);
    // Within a brick's rounding of the wall's thickness (the compiler centres the rows).
    let slack = collar + 2.0 + TOL;
    for course in courses.iter().filter(|c| !c.members.is_empty()) {
        let mut reached = 0.0;
        let mut widest = (0.0, 0.0, 0.0);
        for row in &course.rows {
            if row.y[0] - reached > widest.0 {
                widest = (row.y[0] - reached, reached, row.y[0]);
            }
            reached = f64::max(reached, row.y[1]);
        }
        if thickness - reached > widest.0 {
            widest = (thickness - reached, reached, thickness);
        }
        if widest.0 > slack {
            r.fail(
                Code::E0633,
                format_args!(
                    "course {} leaves y = {} .. {} mm of the wall's thickness empty ({}, more than the collar joint {}): a leaf is missing",
                    course.index,
                    figure_in_message(widest.1),
                    figure_in_message(widest.2),
                    in_message(widest.0),
                    in_message(collar)
                ),
            );
        }
    }
}

/// Bed joints inside the range; no wider gap under a sill, over a head or at the top (a course
/// with built units is where it was measured: its band's slack more).
pub(super) fn vertical_gaps(
    spec: &TaskSpec,
    rules: &MasonryRules,
    bands: &[Band],
    apex: f64,
    r: &mut Report,
) {
    let range = rules.bed_joints;
    for (k, pair) in bands.windows(2).enumerate() {
        let joint = pair[1].z[0] - pair[0].z[1];
        let tol = TOL + pair[0].slack.max(pair[1].slack);
        if joint < range.min - tol || joint > range.max + tol {
            r.fail(
                Code::E0621,
                format_args!(
                    "the bed joint between courses {k} and {} at z = {} mm is {}, outside the bed-joint range {} .. {} mm (layout.gauge.bed_joint_range)",
                    k + 1,
                    figure_in_message(pair[0].z[1]),
                    in_message(joint),
                    figure_in_message(range.min),
                    figure_in_message(range.max)
                ),
            );
        }
    }
    let (height, widest) = (mm(spec.wall.height), rules.widest_vertical_gap());
    let length = mm(spec.wall.length);
    let rule = format!(
        "the bed-joint range's maximum {} and the tolerance {} (layout.gauge)",
        in_message(range.max),
        in_message(rules.tolerance)
    );
    for o in &spec.wall.openings {
        if overlap([mm(o.x_min), mm(o.x_max)], [0.0, length]) <= TOL {
            continue;
        }
        let (sill, head) = (mm(o.z_min), mm(o.z_max));
        if sill > rules.tolerance && sill < height {
            let under = bands
                .iter()
                .rposition(|b| b.z[1] <= sill + rules.tolerance + b.slack);
            let top = under.map_or(0.0, |k| bands[k].z[1]);
            if sill - top > widest + under.map_or(0.0, |k| bands[k].slack) {
                let course = under.map_or("the base".to_string(), |k| format!("course {k}"));
                r.fail(
                    Code::E0622,
                    format_args!(
                        "opening {}: the sill at z = {} mm is {} above the top of {course} (z = {} mm), more than {rule}",
                        o.id,
                        figure_in_message(sill),
                        in_message(sill - top),
                        figure_in_message(top)
                    ),
                );
            }
        }
        if head < height - rules.tolerance {
            let over = bands
                .iter()
                .position(|b| b.z[0] >= head - rules.tolerance - b.slack);
            let bottom = over.map_or(height, |k| bands[k].z[0]);
            if bottom - head > widest + over.map_or(0.0, |k| bands[k].slack) {
                let course = over.map_or("the wall's top".to_string(), |k| format!("course {k}"));
                r.fail(
                    Code::E0623,
                    format_args!(
                        "opening {}: the head at z = {} mm is {} below {course} (z = {} mm), more than {rule}",
                        o.id,
                        figure_in_message(head),
                        in_message(bottom - head),
                        figure_in_message(bottom)
                    ),
                );
            }
        }
    }
    // A clipped wall's top is its apex.
    let height = height.min(apex);
    let top = bands.last().map_or(0.0, |b| b.z[1]);
    if !rules.top_open && height - top > widest + bands.last().map_or(0.0, |b| b.slack) {
        r.fail(
            Code::E0624,
            format_args!(
                "the top course ends at z = {} mm, {} under the wall's top ({} mm), more than {rule}; the top is not left open (layout.gauge.top)",
                figure_in_message(top),
                in_message(height - top),
                figure_in_message(height)
            ),
        );
    }
}

/// A lintel's own shape: as wide as the wall, spanning openings.
pub(super) fn lintel_shape(spec: &TaskSpec, u: &SpecUnit, b: &Bx, r: &mut Report) {
    let thickness = mm(spec.wall.thickness);
    if b.y[0].abs() > TOL || (b.y[1] - thickness).abs() > TOL {
        r.fail(
            Code::E0627,
            format_args!(
                "lintel {} lies at y = {} .. {} mm, not across the wall's thickness {}",
                u.id,
                figure_in_message(b.y[0]),
                figure_in_message(b.y[1]),
                in_message(thickness)
            ),
        );
    }
    if u.openings.is_empty() {
        r.fail(Code::E0627, format_args!("lintel {} spans no opening", u.id));
    }
}

/// Every opening below the top carried by a lintel at its head, reaching `bearing` past each
/// jamb (or to the wall's end), `lintel.courses` courses high.
pub(super) fn lintels(spec: &TaskSpec, rules: &MasonryRules, bands: &[Band], r: &mut Report) {
    let openings = &spec.wall.openings;
    let mut carried = vec![false; openings.len()];
    let length = mm(spec.wall.length);
    for u in spec.units.iter().filter(|u| u.kind == SpecKind::Lintel) {
        let b = local_box(u);
        let mut span = None::<(f64, f64)>;
        for id in &u.openings {
            let Some(k) = openings.iter().position(|o| o.id == *id) else {
                r.fail(
                    Code::E0627,
                    format_args!("lintel {} spans opening {id}, which the wall does not have", u.id),
                );
                continue;
            };
            carried[k] = true;
            let o = &openings[k];
            let head = mm(o.z_max);
            // On the head, or over it by no more than the gap a bed joint may leave there.
            // A lintel built, or in a course built, lies where it was measured.
            let slack = r
                .slack([u])
                .max(bands.get(u.course as usize).map_or(0.0, |b| b.slack));
            if head - b.z[0] > rules.tolerance + slack
                || b.z[0] - head > rules.widest_vertical_gap() + TOL + slack
            {
                r.fail(
                    Code::E0627,
                    format_args!(
                        "lintel {} lies at z = {} mm; the head of opening {id} is at {} mm (layout.gauge.tolerance {})",
                        u.id,
                        figure_in_message(b.z[0]),
                        figure_in_message(head),
                        in_message(rules.tolerance)
                    ),
                );
            }
            let (x0, x1) = (mm(o.x_min), mm(o.x_max));
            span = Some(span.map_or((x0, x1), |(a, c)| (a.min(x0), c.max(x1))));
        }
        if let Some(jambs) = span {
            lintel_bearing(spec, u, rules, &b, jambs, r);
        }
        lintel_height(u, rules, bands, &b, r);
    }
    let clips = super::clip::clips(spec);
    for (o, carried) in openings.iter().zip(carried) {
        let head = mm(o.z_max);
        let in_wall = overlap([mm(o.x_min), mm(o.x_max)], [0.0, length]) > TOL;
        // Where an opening lies inside taller ones (or right under them, within the tolerance)
        // it is open above its head: their lintels carry it. Its other stretches need one where
        // anything is laid over them (not at the top, nor where the rules leave the wall open:
        // linear mode's stretch behind the layout line).
        let mut taller: Vec<[f64; 2]> = spec
            .wall
            .openings
            .iter()
            .filter(|p| mm(p.z_min) <= head + rules.tolerance && mm(p.z_max) > head + rules.tolerance)
            .map(|p| [mm(p.x_min), mm(p.x_max)])
            .collect();
        taller.sort_by(|a, b| a[0].total_cmp(&b[0]));
        let (mut to_carry, mut from, to) = (Vec::new(), mm(o.x_min), mm(o.x_max));
        for t in taller.iter().take_while(|t| t[0] < to) {
            if t[0] > from + TOL {
                to_carry.push([from, t[0]]);
            }
            from = from.max(t[1]);
        }
        if from < to - TOL {
            to_carry.push([from, to]);
        }
        // Under a clipped top, where the unit's kept bed is.
        let laid_over = spec.units.iter().any(|u| {
            let (b, bed) = (local_box(u), super::clip::kept_bed_and_top(&clips, u).0);
            b.z[0] >= head - rules.tolerance && to_carry.iter().any(|&span| overlap(bed, span) > TOL)
        });
        if !carried && in_wall && laid_over {
            r.fail(
                Code::E0625,
                format_args!(
                    "opening {} (x = {} .. {} mm, head at z = {} mm) is carried by no lintel (lintel)",
                    o.id,
                    figure_in_message(mm(o.x_min)),
                    figure_in_message(mm(o.x_max)),
                    figure_in_message(head)
                ),
            );
        }
    }
}

/// Each side of a lintel reaches `bearing` past the outer jamb (`jambs`: the left and the
/// right), or to a stopped end there: the wall's end, the jamb of an opening still open at the
/// lintel's height, or the edge of a gap the rules leave (a lintel cut short, which the
/// compiler warns of).
fn lintel_bearing(
    spec: &TaskSpec,
    u: &SpecUnit,
    rules: &MasonryRules,
    b: &Bx,
    jambs: (f64, f64),
    r: &mut Report,
) {
    let slack = r.slack([u]);
    let stopped = |x: f64| near_stopped_end(spec, rules, (u.course, b.z), x, TOL + slack);
    let sides = [
        ("left", jambs.0 - b.x[0], jambs.0, stopped(b.x[0])),
        ("right", b.x[1] - jambs.1, jambs.1, stopped(b.x[1])),
    ];
    for (side, bearing, jamb, at_stopped_end) in sides {
        if bearing < rules.bearing - TOL - slack && !at_stopped_end {
            r.fail(
                Code::E0626,
                format_args!(
                    "lintel {} (course {}) bears {} past the {side} jamb at x = {} mm, less than {} (lintel.bearing)",
                    u.id,
                    u.course,
                    in_message(bearing),
                    figure_in_message(jamb),
                    in_message(rules.bearing)
                ),
            );
        }
    }
}

/// A lintel's top is the top of the course `lintel.courses` up from its own.
fn lintel_height(u: &SpecUnit, rules: &MasonryRules, bands: &[Band], b: &Bx, r: &mut Report) {
    let c = u.course as usize;
    if c >= bands.len() {
        return;
    }
    // A lintel built, or in a course built, may be the built tolerance off its course line.
    let slack = r.slack([u]).max(bands[c].slack);
    let reach = covered(bands, c, b.z[1] + slack);
    let top_on_a_course = (bands[reach.end - 1].z[1] - b.z[1]).abs() <= TOL + slack;
    if reach.len() != rules.lintel_courses || !top_on_a_course {
        r.fail(
            Code::E0627,
            format_args!(
                "lintel {} (z = {} .. {} mm) is not {} course(s) high from course {c} (lintel.courses)",
                u.id,
                figure_in_message(b.z[0]),
                figure_in_message(b.z[1]),
                rules.lintel_courses
            ),
        );
    }
}

/// Every unit above the base bears on what carries it over at least half its length, and on a
/// lintel where it lies over an opening. `carried_by` holds what carries each unit.
pub(super) fn bearing(
    spec: &TaskSpec,
    (courses, clips): (&[CourseUnits], &[super::clip::Plane]),
    carried_by: &[Vec<usize>],
    r: &mut Report,
) {
    for pair in courses.windows(2) {
        let (below, course) = (&pair[0], &pair[1]);
        let own = course.members.iter().filter(|&&i| {
            spec.units[i].course as usize == course.index && spec.units[i].kind != SpecKind::Lintel
        });
        for &i in own {
            let u = &spec.units[i];
            // A built unit on built ones bears as it was laid.
            let built = |j: usize| spec.units[j].status.is_some();
            if built(i) && carried_by[i].iter().all(|&j| built(j)) {
                continue;
            }
            let b = local_box(u);
            let on_lintel = carried_by[i]
                .iter()
                .any(|&j| spec.units[j].kind == SpecKind::Lintel);
            let slack = r.slack([u]);
            let over = spec.wall.openings.iter().find(|o| {
                carries(overlap([mm(o.x_min), mm(o.x_max)], b.x) - slack) == Some(true)
                    && cuts_course(spec, o, below)
            });
            if let (Some(o), false) = (over, on_lintel) {
                r.fail(
                    Code::E0629,
                    format_args!(
                        "unit {} in course {} (x = {} .. {} mm) lies over opening {} and rests on no lintel",
                        u.id,
                        course.index,
                        figure_in_message(b.x[0]),
                        figure_in_message(b.x[1]),
                        o.id
                    ),
                );
                continue;
            }
            // By the share of its width each carrier is under: a header over two leaves bears on
            // each over part of its width.
            // Under a clipped top: the part of its bed the clips keep, on the kept tops.
            let bed = super::clip::kept_bed_and_top(clips, u).0;
            let borne: f64 = carried_by[i]
                .iter()
                .map(|&j| {
                    let (bj, top) = (
                        local_box(&spec.units[j]),
                        super::clip::kept_bed_and_top(clips, &spec.units[j]).1,
                    );
                    overlap(top, bed).max(0.0) * (overlap(bj.y, b.y).max(0.0) / (b.y[1] - b.y[0]))
                })
                .sum::<f64>()
                // Another wall's units under it, at a bonded junction, carry it too.
                + spec
                    .wall
                    .joins
                    .iter()
                    .filter(|j| j.holds(below.index as u32))
                    .map(|j| overlap([mm(j.x_min), mm(j.x_max)], b.x).max(0.0))
                    .sum::<f64>();
            let length = bed[1] - bed[0];
            if borne < length / 2.0 - TOL {
                r.fail(
                    Code::E0628,
                    format_args!(
                        "unit {} in course {} (x = {} .. {} mm) bears on {} of its {}, less than half its length",
                        u.id,
                        course.index,
                        figure_in_message(b.x[0]),
                        figure_in_message(b.x[1]),
                        in_message(borne),
                        in_message(length)
                    ),
                );
            }
        }
    }
}
