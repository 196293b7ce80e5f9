//! The masonry checks: whether the wall can be built as a mason would, beyond the spec being
//! consistent. Every failure names the course, the place and the rule it breaks.
//!
//! * head joints of adjacent courses at least `pattern.overlap` apart (not for stack bond);
//! * no hole: nothing left open in a course wider than J_range's maximum but an opening, a
//!   lintel or what the rules leave open (`shift`, `pier` gaps);
//! * bed joints inside the bed-joint range, and no wider gap under a sill, over a head or at the
//!   top (unless the top is left open);
//! * a lintel over every opening below the top, at its head, bearing far enough each side,
//!   `lintel.courses` courses high;
//! * every unit above the base bearing on what is under it over at least half its length, and
//!   on a lintel where it lies over an opening.

use super::{
    carries, covered, cuts_course, figure_in_message, in_message, local_box, mm, overlap, Band, Bx,
    CourseUnits, Report, TOL,
};
use crate::asmrep::{AsmRep, Bond, LengthRange, NarrowPier, Top};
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
        }
    }

    /// The widest vertical gap left under a sill, over a head or at the top.
    fn widest_vertical_gap(&self) -> f64 {
        self.bed_joints.max + self.tolerance
    }
}

/// Head joints of adjacent courses closer than the overlap: the worst pair of each two courses.
/// `joints` holds each course's head-joint centres, by x.
pub(super) fn straight_joints(rules: &MasonryRules, joints: &[Vec<f64>], r: &mut Report) {
    if rules.bond == Bond::Stack {
        return;
    }
    for (k, pair) in joints.windows(2).enumerate() {
        let (below, above) = (&pair[0], &pair[1]);
        let mut worst = None::<(f64, f64, f64)>;
        let mut close = 0;
        let mut j = 0;
        for &x in above {
            // Both are sorted: the nearest joint below is at j or j + 1.
            while j + 1 < below.len() && below[j + 1] <= x {
                j += 1;
            }
            let nearest = below[j..below.len().min(j + 2)]
                .iter()
                .map(|&b| ((x - b).abs(), b))
                .min_by(|a, b| a.0.total_cmp(&b.0));
            let Some((d, b)) = nearest else { break };
            if d < rules.overlap - TOL {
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
                    "courses {k} and {}: head joints at x = {} and {} mm are {} apart, closer than the overlap {} (pattern.overlap); head joints of course {} closer than it: {close}",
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
    let at = |e: f64| (e - x).abs() <= TOL;
    let length = mm(spec.wall.length);
    let jamb = spec.wall.openings.iter().any(|o| {
        overlap([mm(o.z_min), mm(o.z_max)], z) > rules.tolerance && (at(mm(o.x_min)) || at(mm(o.x_max)))
    });
    let gap = spec
        .gaps
        .iter()
        .any(|g| g.course == course && (at(mm(g.x_min)) || at(mm(g.x_max))));
    x <= TOL || x >= length - TOL || spec.wall.reference_face_x.is_some_and(|f| at(mm(f))) || jamb || gap
}

/// Bed joints inside the range; no wider gap under a sill, over a head or at the top.
pub(super) fn vertical_gaps(spec: &TaskSpec, rules: &MasonryRules, bands: &[Band], r: &mut Report) {
    let range = rules.bed_joints;
    for (k, pair) in bands.windows(2).enumerate() {
        let joint = pair[1].z[0] - pair[0].z[1];
        if joint < range.min - TOL || joint > range.max + TOL {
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
            let under = bands.iter().rposition(|b| b.z[1] <= sill + rules.tolerance);
            let top = under.map_or(0.0, |k| bands[k].z[1]);
            if sill - top > widest {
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
            let over = bands.iter().position(|b| b.z[0] >= head - rules.tolerance);
            let bottom = over.map_or(height, |k| bands[k].z[0]);
            if bottom - head > widest {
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
    let top = bands.last().map_or(0.0, |b| b.z[1]);
    if !rules.top_open && height - top > widest {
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
            if head - b.z[0] > rules.tolerance || b.z[0] - head > rules.widest_vertical_gap() + TOL {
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
        let laid_over = spec.units.iter().any(|u| {
            let b = local_box(u);
            b.z[0] >= head - rules.tolerance && to_carry.iter().any(|&span| overlap(b.x, span) > TOL)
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
    let stopped = |x: f64| is_stopped_end(spec, rules, u.course, b.z, x);
    let sides = [
        ("left", jambs.0 - b.x[0], jambs.0, stopped(b.x[0])),
        ("right", b.x[1] - jambs.1, jambs.1, stopped(b.x[1])),
    ];
    for (side, bearing, jamb, at_stopped_end) in sides {
        if bearing < rules.bearing - TOL && !at_stopped_end {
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
    let reach = covered(bands, c, b.z[1]);
    let top_on_a_course = (bands[reach.end - 1].z[1] - b.z[1]).abs() <= TOL;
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
pub(super) fn bearing(spec: &TaskSpec, courses: &[CourseUnits], carried_by: &[Vec<usize>], r: &mut Report) {
    for pair in courses.windows(2) {
        let (below, course) = (&pair[0], &pair[1]);
        let own = course.members.iter().filter(|&&i| {
            spec.units[i].course as usize == course.index && spec.units[i].kind != SpecKind::Lintel
        });
        for &i in own {
            let u = &spec.units[i];
            let b = local_box(u);
            let on_lintel = carried_by[i]
                .iter()
                .any(|&j| spec.units[j].kind == SpecKind::Lintel);
            let over = spec.wall.openings.iter().find(|o| {
                carries(overlap([mm(o.x_min), mm(o.x_max)], b.x)) == Some(true) && cuts_course(spec, o, below)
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
            let borne: f64 = carried_by[i]
                .iter()
                .map(|&j| overlap(local_box(&spec.units[j]).x, b.x).max(0.0))
                .sum();
            let length = b.x[1] - b.x[0];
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
