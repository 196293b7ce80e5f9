//! The independent verifier: re-checks a task spec on its own data (its wall, openings, rules,
//! units, gaps and sequence), sharing no layout code with the compiler. It rebuilds what it
//! needs from first principles — joints from neighbouring units, supports from overlaps, poses
//! from the wall frame with its own quaternion arithmetic — and compares.
//!
//! Two kinds of checks: bookkeeping (the spec is consistent: boxes, poses, partitions,
//! supports, sequence) here, and masonry (the wall can be built as a mason would: overlap of
//! head joints, no holes, vertical gaps, lintels, bearing) in [`masonry`].
//!
//! Lengths are compared in mm with a tolerance of [`TOLERANCE_MM`]: three quanta of the spec's
//! 1 µm rounding, far below any masonry tolerance. At most [`SHOWN_PER_CODE`] failures of one
//! code are listed, then counted, so that a badly corrupted spec still reads.

pub mod building;
mod clip;
pub mod corrupt;
mod masonry;
mod rules;

use crate::codes::Code;
use crate::diagnostic::Diagnostic;
use crate::format_length::{figure_in_message, in_message};
use crate::spec::{SpecCourseKind, SpecGap, SpecGapKind, SpecKind, SpecUnit, TaskSpec, FORMAT};
use masonry::MasonryRules;
use std::collections::{BTreeMap, HashMap};

pub use masonry::MASONRY_CODES;

pub const TOLERANCE_MM: f64 = 0.003;
const TOL: f64 = TOLERANCE_MM;
/// Direction components are printed with 9 decimals; poses are compared to 5 µm.
const DIRECTION_TOL: f64 = 1e-6;
const POSITION_TOL_MM: f64 = 0.005;
/// How far a built unit's axis may be from the wall's to count as along or across it (6°).
const BUILT_FACING_TOL: f64 = 0.1;

/// What the spec adds up to, in m² of wall face. In a course of several rows (the leaves of a
/// one-brick wall) each row partitions the face: its units, joints and openings count by their
/// share of the course's rows, so that the areas still add up to the face.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Summary {
    pub units: usize,
    pub whole: usize,
    pub cut: usize,
    pub lintels: usize,
    pub courses: usize,
    pub unit_area: f64,
    pub joint_area: f64,
    /// Openings where they cut the courses.
    pub opening_area: f64,
    /// What other walls' units take of the courses at bonded junctions.
    pub joined_area: f64,
    pub gap_area: f64,
    /// The face of the courses beyond a clipped top (a gable's, a sloped top's): not wall.
    pub clipped_area: f64,
    /// The bed joints and the space over the top course: the wall face outside the course
    /// bands.
    pub bed_area: f64,
    pub wall_area: f64,
}

/// The failures listed per code; the rest are counted in one more failure of that code.
pub const SHOWN_PER_CODE: usize = 20;

#[derive(Debug, Clone, Default, PartialEq)]
pub struct Report {
    pub failures: Vec<Diagnostic>,
    pub summary: Summary,
    /// Failures of each code so far, listed or not.
    per_code: BTreeMap<Code, usize>,
    /// How far, mm, a built unit may be off (see [`verify_built`]).
    built_tolerance: f64,
    /// How far, mm, the courses may reach over the wall's top: in a spec with built units, the
    /// gauge rod's tolerance, within which re-planning leaves what the bed joints cannot take
    /// back.
    over_top: f64,
}

impl Report {
    /// A failure, formatted only when it is listed: a spec with millions of the same fault
    /// (its units repeated 300 times) is counted, not written out.
    fn fail(&mut self, code: Code, message: impl std::fmt::Display) {
        let count = self.per_code.entry(code).or_default();
        *count += 1;
        if *count <= SHOWN_PER_CODE {
            self.failures
                .push(Diagnostic::error(code, None, message.to_string()));
        }
    }

    /// What a check allows `units` beyond its own tolerance: the built tolerance if one is built.
    fn slack<'u>(&self, units: impl IntoIterator<Item = &'u SpecUnit>) -> f64 {
        if units.into_iter().any(|u| u.status.is_some()) {
            self.built_tolerance
        } else {
            0.0
        }
    }

    /// Counts what was not listed.
    fn finish(mut self) -> Report {
        for (&code, &count) in &self.per_code {
            if count > SHOWN_PER_CODE {
                let more = count - SHOWN_PER_CODE;
                let message = format!("… and {more} more failures like these ({count} in all)");
                self.failures.push(Diagnostic::error(code, None, message));
            }
        }
        self
    }
}

/// A box in wall-local mm.
#[derive(Debug, Clone, Copy)]
struct Bx {
    x: [f64; 2],
    y: [f64; 2],
    z: [f64; 2],
}

fn overlap(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[1].min(b[1]) - a[0].max(b[0])
}

fn mm(metres: f64) -> f64 {
    metres * 1000.0
}

fn local_box(u: &SpecUnit) -> Bx {
    let l = &u.local;
    Bx {
        x: [mm(l.x_min), mm(l.x_max)],
        y: [mm(l.y_min), mm(l.y_max)],
        z: [mm(l.z_min), mm(l.z_max)],
    }
}

/// v rotated by the unit quaternion q = (x, y, z, w).
fn rotate(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
    let (u, w) = ([q[0], q[1], q[2]], q[3]);
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let t = cross(u, v).map(|c| 2.0 * c);
    let ut = cross(u, t);
    [
        v[0] + w * t[0] + ut[0],
        v[1] + w * t[1] + ut[1],
        v[2] + w * t[2] + ut[2],
    ]
}

fn close(a: [f64; 3], b: [f64; 3], tol: f64) -> bool {
    a.iter().zip(b).all(|(x, y)| (x - y).abs() <= tol)
}

/// How a unit lies in the wall.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Facing {
    /// Its length along the wall (a lintel lies so too).
    Stretcher,
    /// Its length across the wall: along the wall it shows its width.
    Header,
}

/// The unit's facing from its pose: its own x axis along the wall or across it; `None` when
/// it is neither.
fn facing(spec: &TaskSpec, u: &SpecUnit) -> Option<Facing> {
    let own_x = rotate(u.orientation, [1.0, 0.0, 0.0]);
    // A built unit is as it was measured: which way it lies is all that is asked here (how far
    // it turned is [`pose`]'s).
    let tol = if u.status.is_some() {
        BUILT_FACING_TOL
    } else {
        DIRECTION_TOL
    };
    let parallel = |a: [f64; 3]| close(own_x, a, tol) || close(own_x, a.map(|c| -c), tol);
    if parallel(spec.wall.x_axis) {
        Some(Facing::Stretcher)
    } else if parallel(spec.wall.y_axis) {
        Some(Facing::Header)
    } else {
        None
    }
}

pub fn verify(spec: &TaskSpec) -> Report {
    verify_built(spec, DEFAULT_BUILT_TOLERANCE_MM)
}

/// How far, mm, a unit measured as built (`"status": "built"`) may be off by default.
pub const DEFAULT_BUILT_TOLERANCE_MM: f64 = 5.0;

/// [`verify`], with units measured as built allowed `built_tolerance` mm off: they may overlap
/// their neighbours, leave joints outside their ranges, sit off their course's band and turn
/// from the wall's directions (their ends moving) by that much; what is built is built, so no
/// rule fails for them beyond it. Planned units are checked as always, against built ones too.
pub fn verify_built(spec: &TaskSpec, built_tolerance: f64) -> Report {
    verify_with(spec, &MasonryRules::new(&spec.asmrep), built_tolerance)
}

fn verify_with(spec: &TaskSpec, rules: &MasonryRules, built_tolerance: f64) -> Report {
    let any_built = spec.units.iter().any(|u| u.status.is_some());
    let mut report = Report {
        built_tolerance: built_tolerance.max(0.0),
        over_top: if any_built {
            spec.asmrep.layout.gauge.tolerance.max(0.0)
        } else {
            0.0
        },
        ..Report::default()
    };
    header(spec, &mut report);
    if !wall_frame(spec, &mut report) {
        return report.finish();
    }
    rules::rules_check(&spec.asmrep, &mut report);
    let ids = unit_ids(spec, &mut report);
    let bands = bands(spec, &mut report);
    units(spec, rules, &bands, &mut report);
    let (clips, laid) = (clip::clips(spec), clip::laid_across(spec));
    clip::units_under(spec, &clips, &mut report);
    let courses = courses(spec, &bands, &mut report);
    let gaps = gaps_by_course(spec, &bands, &mut report);
    clip::rake_gaps(spec, &clips, &bands, &gaps, &mut report);
    let mut joints = Vec::with_capacity(courses.len());
    for course in &courses {
        overlaps(spec, course, &mut report);
        joints.push(partition(
            spec,
            rules,
            (course, (&clips, laid)),
            &gaps[course.index],
            &mut report,
        ));
    }
    masonry::straight_joints(rules, &joints, &mut report);
    masonry::collar_joints(spec, rules, &courses, &mut report);
    masonry::thickness_filled(spec, &courses, &mut report);
    masonry::closers(spec, rules, &courses, &mut report);
    masonry::vertical_gaps(spec, rules, &bands, clip::apex(spec, &clips), &mut report);
    masonry::lintels(spec, rules, &bands, &mut report);
    area_balance(spec, &bands, &mut report);
    // Over units that overlap, what carries what has no meaning (and, for units stacked on
    // each other many times, no linear bound): supports, bearing and sequence are left until
    // the overlaps are mended.
    if report.per_code.contains_key(&Code::E0610) {
        return report.finish();
    }
    let supports = supports(spec, &courses, &mut report);
    masonry::bearing(spec, (&courses, &clips), &supports, &mut report);
    sequence(spec, &ids, &supports, &mut report);
    report.finish()
}

fn header(spec: &TaskSpec, r: &mut Report) {
    for (field, value, expected) in [
        ("format", &spec.format, FORMAT),
        ("length_unit", &spec.length_unit, "m"),
        ("quaternion", &spec.quaternion, "xyzw"),
    ] {
        if value != expected {
            r.fail(
                Code::E0601,
                format_args!("`{field}` is {value:?}, expected {expected:?}"),
            );
        }
    }
    if spec.source.wall_id != spec.wall.id {
        r.fail(
            Code::E0601,
            format_args!(
                "source.wall_id {:?} is not the wall's id {:?}",
                spec.source.wall_id, spec.wall.id
            ),
        );
    }
}

/// The wall's axes must be a right-handed orthonormal frame and its size positive.
fn wall_frame(spec: &TaskSpec, r: &mut Report) -> bool {
    let w = &spec.wall;
    let dot = |a: [f64; 3], b: [f64; 3]| a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let ok = [w.x_axis, w.y_axis, w.z_axis]
        .iter()
        .all(|a| (dot(*a, *a) - 1.0).abs() <= 2.0 * DIRECTION_TOL)
        && dot(w.x_axis, w.y_axis).abs() <= DIRECTION_TOL
        && dot(w.y_axis, w.z_axis).abs() <= DIRECTION_TOL
        && dot(w.x_axis, w.z_axis).abs() <= DIRECTION_TOL
        && close(cross(w.z_axis, w.x_axis), w.y_axis, 2.0 * DIRECTION_TOL);
    if !ok {
        r.fail(
            Code::E0602,
            "the wall's axes are not a right-handed orthonormal frame",
        );
    }
    if !(w.length > 0.0 && w.height > 0.0 && w.thickness > 0.0) {
        r.fail(
            Code::E0602,
            "the wall's length, height and thickness must be positive",
        );
        return false;
    }
    ok
}

fn unit_ids<'a>(spec: &'a TaskSpec, r: &mut Report) -> HashMap<&'a str, usize> {
    let mut ids = HashMap::with_capacity(spec.units.len());
    for (i, u) in spec.units.iter().enumerate() {
        if ids.insert(u.id.as_str(), i).is_some() {
            r.fail(Code::E0603, format_args!("two units are called {}", u.id));
        }
    }
    ids
}

/// Per unit: inside the wall, outside the openings, size and pose consistent, lengths legal.
fn units(spec: &TaskSpec, masonry_rules: &MasonryRules, bands: &[Band], r: &mut Report) {
    r.summary.units = spec.units.len();
    r.summary.wall_area = spec.wall.length * spec.wall.height;
    for u in &spec.units {
        let b = local_box(u);
        // A course with built units is where it was measured, its planned units with it.
        let slack = bands.get(u.course as usize).map_or(0.0, |band| band.slack);
        if !inside_wall(spec, u, &b, slack.max(r.slack([u])), r) {
            continue;
        }
        outside_openings(spec, u, &b, r);
        pose(spec, u, &b, r);
        match u.kind {
            SpecKind::Lintel => masonry::lintel_shape(spec, u, &b, r),
            _ => against_the_unit_size(spec, masonry_rules, u, bands.get(u.course as usize), r),
        }
        match u.kind {
            SpecKind::Whole => r.summary.whole += 1,
            SpecKind::Cut => r.summary.cut += 1,
            SpecKind::Lintel => r.summary.lintels += 1,
        }
    }
}

/// Whether the unit's box is not empty (the other checks need one); it may still stick out, by
/// no more than `slack` for a unit as built or in a built course.
fn inside_wall(spec: &TaskSpec, u: &SpecUnit, b: &Bx, slack: f64, r: &mut Report) -> bool {
    let w = &spec.wall;
    let (length, height, thickness) = (mm(w.length), mm(w.height), mm(w.thickness));
    let id = &u.id;
    let tol = TOL + slack;
    if b.x[0] < -tol
        || b.x[1] > length + tol
        || b.z[0] < -tol
        || b.z[1] > height + tol + r.over_top
        || b.y[0] < -tol
        || b.y[1] > thickness + tol
    {
        r.fail(Code::E0604, format_args!("unit {id} sticks out of the wall"));
    }
    if !(b.x[0] < b.x[1] && b.y[0] < b.y[1] && b.z[0] < b.z[1]) {
        r.fail(Code::E0604, format_args!("unit {id} has an empty box"));
        return false;
    }
    true
}

fn outside_openings(spec: &TaskSpec, u: &SpecUnit, b: &Bx, r: &mut Report) {
    let thickness = mm(spec.wall.thickness);
    for o in &spec.wall.openings {
        let ob = Bx {
            x: [mm(o.x_min), mm(o.x_max)],
            y: [0.0, thickness],
            z: [mm(o.z_min), mm(o.z_max)],
        };
        let tol = TOL + r.slack([u]);
        if overlap(b.x, ob.x) > tol && overlap(b.z, ob.z) > cut_overlap(spec) + tol {
            r.fail(
                Code::E0605,
                format_args!("unit {} lies in opening {}", u.id, o.id),
            );
        }
    }
}

/// The unit's orientation, size and position agree with its box in the wall frame.
fn pose(spec: &TaskSpec, u: &SpecUnit, b: &Bx, r: &mut Report) {
    let w = &spec.wall;
    let id = &u.id;
    let facing = facing(spec, u);
    // A built unit may turn so far that its ends move the built tolerance.
    let turn = r.slack([u]) * 2.0 / u.size.iter().fold(0.0f64, |a, &b| a.max(mm(b))).max(1.0);
    let own = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]].map(|a| rotate(u.orientation, a));
    let turned = u.status.is_some()
        && !own.iter().all(|a| {
            [w.x_axis, w.y_axis, w.z_axis].iter().any(|b| {
                close(*a, *b, DIRECTION_TOL + turn) || close(*a, b.map(|c| -c), DIRECTION_TOL + turn)
            })
        });
    if turned {
        r.fail(
            Code::E0606,
            format_args!(
                "unit {id}, built, is turned further from the wall's directions than the built tolerance"
            ),
        );
    }
    if facing.is_none()
        || !close(
            rotate(u.orientation, [0.0, 0.0, 1.0]),
            w.z_axis,
            DIRECTION_TOL + turn,
        )
    {
        r.fail(
            Code::E0606,
            format_args!("unit {id} is not oriented along or across the wall, upright"),
        );
    }
    let dims = [b.x[1] - b.x[0], b.y[1] - b.y[0], b.z[1] - b.z[0]];
    let expected_size = if facing == Some(Facing::Header) {
        [dims[1], dims[0], dims[2]]
    } else {
        dims
    };
    if !close(u.size.map(mm), expected_size, TOL) {
        r.fail(
            Code::E0606,
            format_args!("unit {id}: its size does not match its box"),
        );
    }
    let centre = [
        (b.x[0] + b.x[1]) / 2.0,
        (b.y[0] + b.y[1]) / 2.0,
        (b.z[0] + b.z[1]) / 2.0,
    ];
    let world: [f64; 3] = std::array::from_fn(|k| {
        mm(w.origin[k]) + w.x_axis[k] * centre[0] + w.y_axis[k] * centre[1] + w.z_axis[k] * centre[2]
    });
    if !close(u.position.map(mm), world, POSITION_TOL_MM) {
        r.fail(
            Code::E0606,
            format_args!("unit {id}: its position is not the centre of its box in the wall frame"),
        );
    }
}

/// Whether the unit runs from one stopped end to the next (a wall end, a jamb of an opening
/// beside it, or the layout line in linear mode) and the rules fill such piers: a pier too
/// narrow for a cut of `min_cut`, which the edge policy fills whole. A built unit's ends may be
/// `slack` off the stopped ends.
fn filled_pier(spec: &TaskSpec, rules: &MasonryRules, u: &SpecUnit, slack: f64) -> bool {
    if spec.asmrep.layout.edge.narrow_pier != crate::asmrep::NarrowPier::Fill {
        return false;
    }
    let b = local_box(u);
    let stopped = |x: f64| masonry::near_stopped_end(spec, rules, (u.course, b.z), x, TOL + slack);
    stopped(b.x[0]) && stopped(b.x[1])
}

/// Whether the unit reaches neither face of the wall: it lies in the core.
fn in_core(spec: &TaskSpec, u: &SpecUnit) -> bool {
    let y = local_box(u).y;
    y[0] > TOL && y[1] < mm(spec.wall.thickness) - TOL
}

/// The unit is the rules' unit, or a cut of it no shorter than `min_cut`; whole only at length;
/// as high as the unit, or lower in a levelling course (whose band [`courses`] checks). A header
/// is cut along the wall only (a closer: its full length across the wall), and `min_cut` gives
/// way to the queen closer where that is shorter, for a closer and a bat in the core alike.
fn against_the_unit_size(
    spec: &TaskSpec,
    masonry_rules: &MasonryRules,
    u: &SpecUnit,
    band: Option<&Band>,
    r: &mut Report,
) {
    let rules = &spec.asmrep;
    let id = &u.id;
    let size = u.size.map(mm);
    let block = &rules.block;
    let header = facing(spec, u) == Some(Facing::Header);
    // A header is cut along the wall to a closer; a bat in the core (double Flemish's quarter
    // bats between the faces' headers), unseen, may be as short.
    let closer_short = header || in_core(spec, u);
    let least = if closer_short {
        rules.layout.edge.min_cut.min(masonry_rules.queen_closer)
    } else {
        rules.layout.edge.min_cut
    };
    // What is cut along the wall: a stretcher's length, a header's width.
    let (along, nominal) = if header {
        (size[1], block.width)
    } else {
        (size[0], block.length)
    };
    if size[0] > block.length + TOL {
        r.fail(
            Code::E0607,
            format_args!(
                "unit {id} is {} long, longer than the unit ({})",
                in_message(size[0]),
                in_message(block.length)
            ),
        );
    }
    let levelling = band.is_some_and(|b| b.kind == SpecCourseKind::Levelling);
    let height_ok = if levelling {
        size[2] <= block.height + TOL && size[2] >= rules.layout.gauge.levelling_min - TOL
    } else {
        (size[2] - block.height).abs() <= TOL
    };
    if header && size[1] > block.width + TOL {
        r.fail(
            Code::E0607,
            format_args!(
                "unit {id} is a header {} along the wall, wider than the unit ({})",
                in_message(size[1]),
                in_message(block.width)
            ),
        );
    }
    let (across_ok, across) = if header {
        (
            (size[0] - block.length).abs() <= TOL,
            "a header not as long as the unit across the wall",
        )
    } else {
        ((size[1] - block.width).abs() <= TOL, "not as wide as the unit")
    };
    if !across_ok || !height_ok {
        r.fail(
            Code::E0607,
            format_args!(
                "unit {id} is {across}, or neither as high as it nor a levelling course's cut of at least {}",
                in_message(rules.layout.gauge.levelling_min)
            ),
        );
    }
    if !u.openings.is_empty() {
        r.fail(
            Code::E0627,
            format_args!("unit {id} lists openings but is not a lintel"),
        );
    }
    let whole = (along - nominal).abs() <= TOL;
    match u.kind {
        SpecKind::Whole if !whole => r.fail(
            Code::E0607,
            format_args!("unit {id} is called whole but is {} long", in_message(along)),
        ),
        SpecKind::Cut if along < least - TOL && !filled_pier(spec, masonry_rules, u, r.slack([u])) => {
            let rule = if closer_short {
                format!(
                    "the lesser of min_cut {} and a queen closer {}",
                    in_message(rules.layout.edge.min_cut),
                    in_message(masonry_rules.queen_closer)
                )
            } else {
                format!("min_cut {}", in_message(least))
            };
            r.fail(
                Code::E0608,
                format_args!(
                    "unit {id} is a sliver: {}, shorter than {rule}",
                    in_message(along)
                ),
            )
        }
        _ => {}
    }
}

/// One course band of the gauge rod, in mm.
#[derive(Debug, Clone, Copy)]
struct Band {
    z: [f64; 2],
    kind: SpecCourseKind,
    /// What its bed joints may be off: the built tolerance for a course with built units.
    slack: f64,
}

impl Band {
    fn height(&self) -> f64 {
        self.z[1] - self.z[0]
    }
}

/// The `courses` records as bands, checked: numbered from 0 in order, from the base up without
/// overlapping, inside the wall, as high as the unit (lower when levelling).
fn bands(spec: &TaskSpec, r: &mut Report) -> Vec<Band> {
    let (height, unit) = (mm(spec.wall.height), spec.asmrep.block.height);
    let mut bands: Vec<Band> = Vec::with_capacity(spec.courses.len());
    for (k, c) in spec.courses.iter().enumerate() {
        // A course with built units is where it was measured.
        let slack = r.slack(spec.units.iter().filter(|u| u.course as usize == k));
        let band = Band {
            z: [mm(c.z_min), mm(c.z_max)],
            kind: c.kind,
            slack,
        };
        let at = format!(
            "course {k} (z = {} .. {} mm)",
            figure_in_message(band.z[0]),
            figure_in_message(band.z[1])
        );
        let floor = bands.last().map_or(0.0, |b| b.z[1]);
        let problem = if c.index as usize != k {
            Some(format!("is numbered {}", c.index))
        } else if k == 0 && band.z[0].abs() > TOL + slack {
            Some("does not start on the base".into())
        } else if band.z[0] < floor - TOL - slack {
            Some("overlaps the course below".into())
        } else if band.z[1] > height + TOL + r.over_top {
            Some("sticks out of the wall's top".into())
        } else if band.kind == SpecCourseKind::Regular && (band.height() - unit).abs() > TOL + slack {
            Some(format!(
                "is a regular course but not as high as the unit ({})",
                in_message(unit)
            ))
        } else if band.kind == SpecCourseKind::Levelling
            && !(band.height() > 0.0 && band.height() <= unit + TOL)
        {
            Some(format!(
                "is a levelling course but not lower than the unit ({})",
                in_message(unit)
            ))
        } else {
            None
        };
        if let Some(problem) = problem {
            r.fail(Code::E0618, format_args!("{at} {problem}"));
        }
        bands.push(band);
    }
    r.summary.courses = bands.len();
    bands
}

/// What lies in one course band: its units and the lintels reaching into it, by x, and the
/// same in rows across the thickness.
struct CourseUnits {
    index: usize,
    band: Band,
    members: Vec<usize>,
    /// By y; at least one (a course with no units is one row of openings and gaps).
    rows: Vec<Row>,
}

/// One row of a course across the wall's thickness (a leaf): the units whose y-extent is the
/// row's, by x, and those through it (a header, a lintel), which are in every row they span.
struct Row {
    y: [f64; 2],
    members: Vec<usize>,
}

impl CourseUnits {
    /// The share of the face each row stands for.
    fn row_weight(&self) -> f64 {
        1.0 / self.rows.len() as f64
    }

    /// Where the course's failures are: `course 3`, and the row's y when it has several.
    fn at(&self, row: &Row) -> String {
        if self.rows.len() == 1 {
            format!("course {}", self.index)
        } else {
            format!(
                "course {} (the row at y = {} .. {} mm)",
                self.index,
                figure_in_message(row.y[0]),
                figure_in_message(row.y[1])
            )
        }
    }
}

/// The rows of a course: the least y-extents of its units (those holding no other), each with
/// the units that reach into it.
fn rows(spec: &TaskSpec, members: &[usize]) -> Vec<Row> {
    let same = |a: [f64; 2], b: [f64; 2]| (a[0] - b[0]).abs() <= TOL && (a[1] - b[1]).abs() <= TOL;
    let mut extents: Vec<[f64; 2]> = members.iter().map(|&i| local_box(&spec.units[i]).y).collect();
    extents.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    extents.dedup_by(|a, b| same(*a, *b));
    let holds = |outer: [f64; 2], inner: [f64; 2]| {
        !same(outer, inner) && inner[0] >= outer[0] - TOL && inner[1] <= outer[1] + TOL
    };
    let least: Vec<[f64; 2]> = extents
        .iter()
        .copied()
        .filter(|&e| !extents.iter().any(|&inner| holds(e, inner)))
        .collect();
    if least.is_empty() {
        return vec![Row {
            y: [0.0, mm(spec.wall.thickness)],
            members: Vec::new(),
        }];
    }
    least
        .into_iter()
        .map(|y| Row {
            y,
            members: members
                .iter()
                .copied()
                .filter(|&i| overlap(local_box(&spec.units[i]).y, y) > TOL)
                .collect(),
        })
        .collect()
}

/// The courses a lintel in course `course` covers: from its own up to the one its top is at.
fn covered(bands: &[Band], course: usize, z_max: f64) -> std::ops::Range<usize> {
    let end = course
        + bands[course..]
            .iter()
            .take_while(|b| b.z[1] <= z_max + TOL)
            .count();
    course..end.max(course + 1).min(bands.len())
}

/// Units by course band, each sorted by x; every unit in a course the spec has, at its band's
/// height. A course with no units must be accounted for by openings and gaps, which
/// [`partition`] checks like any other.
fn courses(spec: &TaskSpec, bands: &[Band], r: &mut Report) -> Vec<CourseUnits> {
    let mut out: Vec<CourseUnits> = bands
        .iter()
        .enumerate()
        .map(|(index, &band)| CourseUnits {
            index,
            band,
            members: Vec::new(),
            rows: Vec::new(),
        })
        .collect();
    let mut placed = Vec::with_capacity(spec.units.len());
    for (i, u) in spec.units.iter().enumerate() {
        let c = u.course as usize;
        let Some(band) = bands.get(c) else {
            r.fail(
                Code::E0609,
                format_args!(
                    "unit {} is in course {}; the spec has {} courses",
                    u.id,
                    u.course,
                    bands.len()
                ),
            );
            continue;
        };
        let b = local_box(u);
        let tol = TOL + r.slack([u]);
        // A lintel's top is checked against its courses with the lintel's other rules.
        let off = (b.z[0] - band.z[0]).abs() > tol
            || (u.kind != SpecKind::Lintel && (b.z[1] - band.z[1]).abs() > tol);
        if off {
            r.fail(
                Code::E0609,
                format_args!(
                    "unit {} lies at z = {} .. {} mm; course {c} lies at {} .. {} mm",
                    u.id,
                    figure_in_message(b.z[0]),
                    figure_in_message(b.z[1]),
                    figure_in_message(band.z[0]),
                    figure_in_message(band.z[1])
                ),
            );
        }
        let reach = if u.kind == SpecKind::Lintel {
            covered(bands, c, b.z[1])
        } else {
            c..c + 1
        };
        for k in reach {
            out[k].members.push(i);
            placed.push((i, k));
        }
    }
    for course in out.iter_mut() {
        course
            .members
            .sort_by(|&a, &b| spec.units[a].local.x_min.total_cmp(&spec.units[b].local.x_min));
        course.rows = rows(spec, &course.members);
    }
    // A unit's face, by the share of its course's rows it lies in.
    for (i, k) in placed {
        let b = local_box(&spec.units[i]);
        let course = &out[k];
        let spanned = course.rows.iter().filter(|row| overlap(b.y, row.y) > TOL).count();
        r.summary.unit_area +=
            (b.x[1] - b.x[0]).max(0.0) * bands[k].height() / 1e6 * (spanned as f64 * course.row_weight());
    }
    out
}

/// The declared gaps of each course; a gap in a course the spec does not have fails.
fn gaps_by_course<'s>(spec: &'s TaskSpec, bands: &[Band], r: &mut Report) -> Vec<Vec<&'s SpecGap>> {
    let mut out = vec![Vec::new(); bands.len()];
    for g in &spec.gaps {
        match out.get_mut(g.course as usize) {
            Some(gaps) => gaps.push(g),
            None => r.fail(
                Code::E0609,
                format_args!(
                    "a gap is declared in course {}; the spec has {} courses",
                    g.course,
                    bands.len()
                ),
            ),
        }
    }
    out
}

fn overlaps(spec: &TaskSpec, course: &CourseUnits, r: &mut Report) {
    let mut active: Vec<usize> = Vec::new();
    for &i in &course.members {
        let b = local_box(&spec.units[i]);
        active.retain(|&a| local_box(&spec.units[a]).x[1] > b.x[0] + TOL);
        // The latest first, and one overlap a unit: units stacked on each other a hundred
        // times are reported once each, in a sweep, not pair by pair.
        for &a in active.iter().rev() {
            let ab = local_box(&spec.units[a]);
            let tol = TOL + r.slack([&spec.units[a], &spec.units[i]]);
            if overlap(ab.x, b.x) > tol && overlap(ab.y, b.y) > tol && overlap(ab.z, b.z) > tol {
                r.fail(
                    Code::E0610,
                    format_args!(
                        "units {} and {} overlap by {} in course {}",
                        spec.units[a].id,
                        spec.units[i].id,
                        in_message(overlap(ab.x, b.x)),
                        course.index
                    ),
                );
                break;
            }
        }
        active.push(i);
    }
}

/// A head joint: its centre along the wall, and how many of the two units beside it are built.
#[derive(Debug, Clone, Copy)]
struct HeadJoint {
    x: f64,
    built: u8,
}

/// What lies along a course.
#[derive(Clone, Copy, PartialEq)]
enum Piece {
    Unit(usize),
    Opening,
    Gap(usize),
    /// A stretch another wall's units take (`wall.joins`): a stopped end, with the head joint
    /// to the other wall's unit inside it.
    Joined,
}

/// A piece from `x0` to `x1`, mm along the wall.
type Stretch = (f64, f64, Piece);

/// Along each row of each course, [0, L] must be exactly units, head joints (between two units,
/// inside J_range), openings (where they meet the course) and the declared gaps (which hold for
/// the whole course). Returns the head joints of each row, by x.
fn partition(
    spec: &TaskSpec,
    rules: &MasonryRules,
    (course, clips): (&CourseUnits, (&[clip::Plane], [f64; 2])),
    gaps: &[&SpecGap],
    r: &mut Report,
) -> Vec<Vec<HeadJoint>> {
    let mut gap_pieces = Vec::with_capacity(gaps.len());
    for (g, gap) in gaps.iter().enumerate() {
        gap_kind_allows(spec, rules, course, gap, r);
        gap_pieces.push((mm(gap.x_min), mm(gap.x_max), Piece::Gap(g)));
        r.summary.gap_area += (gap.x_max - gap.x_min) * course.band.height() / 1000.0;
    }
    course
        .rows
        .iter()
        .map(|row| {
            let mut pieces = units_and_openings(spec, course, row);
            pieces.extend_from_slice(&gap_pieces);
            pieces.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
            let merged = merge_openings(pieces);
            let mut joints = walk_course(spec, (course, clips), row, &merged, r);
            // The joints against other walls' units are joints of the course for the overlap.
            let before = joints.len();
            joints.extend(join_joints(spec, course.index as u32).map(|x| HeadJoint { x, built: 0 }));
            if joints.len() > before {
                joints.sort_by(|a, b| a.x.total_cmp(&b.x));
            }
            joints
        })
        .collect()
}

/// The row's units, and the openings where they cut the course (clipped to the wall).
fn units_and_openings(spec: &TaskSpec, course: &CourseUnits, row: &Row) -> Vec<Stretch> {
    let length = mm(spec.wall.length);
    let mut pieces: Vec<Stretch> = row
        .members
        .iter()
        .map(|&i| {
            let b = local_box(&spec.units[i]);
            (b.x[0], b.x[1], Piece::Unit(i))
        })
        .collect();
    for o in &spec.wall.openings {
        if cuts_course(spec, o, course) {
            pieces.push((mm(o.x_min).max(0.0), mm(o.x_max).min(length), Piece::Opening));
        }
    }
    for join in joins_in(spec, course.index as u32) {
        pieces.push((mm(join.x_min).max(0.0), mm(join.x_max).min(length), Piece::Joined));
    }
    pieces
}

/// The stretches other walls take in course `course`.
fn joins_in(spec: &TaskSpec, course: u32) -> impl Iterator<Item = &crate::spec::SpecJoin> {
    spec.wall.joins.iter().filter(move |j| j.holds(course))
}

/// The centres (mm) of the head joints between this wall's units and other walls' in course
/// `course`: a joint's width inside each end of a join, but at the wall's ends.
fn join_joints(spec: &TaskSpec, course: u32) -> impl Iterator<Item = f64> + '_ {
    let (length, half) = (mm(spec.wall.length), spec.asmrep.pattern.head_joint / 2.0);
    joins_in(spec, course).flat_map(move |j| {
        let (x0, x1) = (mm(j.x_min), mm(j.x_max));
        let left = (x0 > TOL).then_some(x0 + half);
        let right = (x1 < length - TOL).then_some(x1 - half);
        left.into_iter().chain(right)
    })
}

/// A gap may not be one that could have held a unit, and must be what its kind says.
fn gap_kind_allows(
    spec: &TaskSpec,
    rules: &MasonryRules,
    course: &CourseUnits,
    gap: &SpecGap,
    r: &mut Report,
) {
    let edge = &spec.asmrep.layout.edge;
    let length = mm(spec.wall.length);
    let width = mm(gap.x_max - gap.x_min);
    let ok = match gap.kind {
        // At most a dropped piece (< s_min) with its joint, which the edge policy may have
        // widened up to J_range.max: anything wider could have held a cut unit.
        SpecGapKind::Jamb | SpecGapKind::End => {
            masonry::no_hole(spec, course.index, gap, r);
            width < edge.joint_range.max + edge.min_cut + TOL
        }
        // Linear mode leaves the wall between the face's end of the wall and the shifted line
        // empty.
        SpecGapKind::Shift => {
            let clip = |x: f64| mm(x).clamp(0.0, length);
            let line = clip(spec.wall.layout_line_x);
            let end = match spec.wall.reference_face_x.map(clip) {
                Some(face) if face > length / 2.0 => length,
                Some(_) => 0.0,
                None => line,
            };
            mm(gap.x_min) >= line.min(end) - TOL && mm(gap.x_max) <= line.max(end) + TOL
        }
        SpecGapKind::Pier => masonry::pier_left_open(spec, rules, course, gap),
        // Checked against the clips, course by course, in `clip::rake_gaps`.
        SpecGapKind::Rake => true,
    };
    if !ok || width <= 0.0 {
        r.fail(
            Code::E0611,
            format_args!(
                "course {}: the gap at x = {} .. {} mm could hold a unit, or is not what its kind allows",
                course.index,
                figure_in_message(mm(gap.x_min)),
                figure_in_message(mm(gap.x_max))
            ),
        );
    }
}

/// Openings may overlap each other; merged, the walk sees one.
fn merge_openings(sorted: Vec<Stretch>) -> Vec<Stretch> {
    let mut merged: Vec<Stretch> = Vec::with_capacity(sorted.len());
    for p in sorted {
        match merged.last_mut() {
            Some(last) if last.2 == Piece::Opening && p.2 == Piece::Opening && p.0 <= last.1 + TOL => {
                last.1 = last.1.max(p.1)
            }
            _ => merged.push(p),
        }
    }
    merged
}

/// Whether the space between two pieces of a course is mortar between a unit and a stopped
/// end (an opening's jamb or the wall's end, taken as openings, or the edge of a declared gap
/// such as the layout line in linear mode): positive and no wider than J_range's max. A built
/// unit may be `slack` off either way: into the end, or further from it.
fn is_end_joint(left: Piece, right: Piece, space: f64, joint_max: f64, slack: f64) -> bool {
    let unit_and_end = matches!(
        (left, right),
        (Piece::Unit(_), Piece::Opening | Piece::Gap(_) | Piece::Joined)
            | (Piece::Opening | Piece::Gap(_) | Piece::Joined, Piece::Unit(_))
    );
    let least = if slack > 0.0 { -slack - TOL } else { TOL };
    unit_and_end && space > least && space <= joint_max + slack + TOL
}

/// Walks a row of the course from 0 to L: between two units a head joint in range, elsewhere
/// nothing left empty or covered twice, and all of it adding up to the wall's length. Returns
/// the head joints.
fn walk_course(
    spec: &TaskSpec,
    (course, clips): (&CourseUnits, (&[clip::Plane], [f64; 2])),
    row: &Row,
    merged: &[Stretch],
    r: &mut Report,
) -> Vec<HeadJoint> {
    let rules = &spec.asmrep;
    let range = rules.layout.edge.joint_range;
    let length = mm(spec.wall.length);
    let (at, face_height) = (course.at(row), course.band.height() * course.row_weight());
    let mut joints = Vec::with_capacity(row.members.len());
    // The wall's start is a stopped end, like a jamb.
    let mut cursor = (0.0, Some(Piece::Opening));
    let mut covered = 0.0;
    // What a unit piece may be off: the built tolerance for a built unit.
    let built = r.built_tolerance;
    let slack = |pieces: [Option<Piece>; 2]| {
        let is_built = |p| matches!(p, Some(Piece::Unit(i)) if spec.units[i].status.is_some());
        if pieces.into_iter().any(is_built) {
            built
        } else {
            0.0
        }
    };
    // A stretch left empty beyond a clipped top is the wall's end there, not a hole.
    let inner = |p: Option<Piece>| matches!(p, Some(Piece::Unit(_) | Piece::Gap(_)));
    let beyond_top = |x: [f64; 2], ends: [Option<Piece>; 2], r: &mut Report| {
        let beyond = clip::beyond_top(clips, x, row.y, course.band.z, ends.map(inner), range.max);
        if beyond {
            r.summary.clipped_area += (x[1] - x[0]) * face_height / 1e6;
        }
        beyond
    };
    for &(x0, x1, piece) in merged {
        let space = x0 - cursor.0;
        match (cursor.1, piece) {
            (Some(Piece::Unit(a)), Piece::Unit(b)) => {
                let tol = TOL + r.slack([&spec.units[a], &spec.units[b]]);
                if space < range.min - tol || space > range.max + tol {
                    r.fail(
                        Code::E0612,
                        format_args!(
                            "the head joint between {} and {} is {}, outside joint_range {} .. {} mm",
                            spec.units[a].id,
                            spec.units[b].id,
                            in_message(space),
                            figure_in_message(range.min),
                            figure_in_message(range.max)
                        ),
                    );
                }
                // Built units may overlap: the overlap is counted once along the row, and
                // taken off the face's joints, which their areas count twice.
                r.summary.joint_area += space * face_height / 1e6;
                covered += space.max(0.0);
                let built = [a, b].iter().filter(|&&i| spec.units[i].status.is_some()).count();
                joints.push(HeadJoint {
                    x: (cursor.0 + x0) / 2.0,
                    built: built as u8,
                });
            }
            // A unit a little shorter than its pier: the rest is mortar at the stopped end,
            // no wider than a head joint may be (a built one may reach into the end, so too).
            (Some(a), b) if is_end_joint(a, b, space, range.max, slack([Some(a), Some(b)])) => {
                r.summary.joint_area += space * face_height / 1e6;
                covered += space.max(0.0);
            }
            _ if space > TOL && beyond_top([cursor.0, x0], [cursor.1, Some(piece)], r) => {
                covered += space;
            }
            _ if space > TOL => r.fail(
                Code::E0613,
                format_args!(
                    "{at}: x = {} .. {} mm is empty and not declared as a gap",
                    figure_in_message(cursor.0),
                    figure_in_message(x0)
                ),
            ),
            _ if space < -TOL => r.fail(
                Code::E0610,
                format_args!("{at}: something overlaps at x = {}", in_message(x0)),
            ),
            _ => {}
        }
        covered += x1 - x0.max(cursor.0);
        if piece == Piece::Opening {
            r.summary.opening_area += (x1 - x0) * face_height / 1e6;
        }
        if piece == Piece::Joined {
            r.summary.joined_area += (x1 - x0) * face_height / 1e6;
        }
        cursor = (cursor.0.max(x1), Some(piece));
    }
    let end_joint = cursor.1.is_some_and(|last| {
        is_end_joint(
            last,
            Piece::Opening,
            length - cursor.0,
            range.max,
            slack([Some(last), None]),
        )
    });
    if end_joint {
        r.summary.joint_area += (length - cursor.0) * face_height / 1e6;
        covered += length - cursor.0;
    } else if length - cursor.0 > TOL && beyond_top([cursor.0, length], [cursor.1, None], r) {
        covered += length - cursor.0;
    } else if length - cursor.0 > TOL {
        r.fail(
            Code::E0613,
            format_args!(
                "{at}: x = {} .. {} mm is empty and not declared as a gap",
                figure_in_message(cursor.0),
                figure_in_message(length)
            ),
        );
    }
    if (covered - length).abs() > TOL * (merged.len() as f64 + 1.0) {
        r.fail(
            Code::E0614,
            format_args!(
                "{at}: units, joints, openings and gaps add up to {}, not the wall's {}",
                in_message(covered),
                in_message(length)
            ),
        );
    }
    joints
}

/// Units + head joints + openings + gaps in the courses, plus the bed joints and the top, must
/// make up the wall face.
fn area_balance(spec: &TaskSpec, bands: &[Band], r: &mut Report) {
    let s = &mut r.summary;
    let course_face = bands.iter().map(Band::height).sum::<f64>() / 1000.0 * spec.wall.length;
    s.bed_area = s.wall_area - course_face;
    let total = s.unit_area
        + s.joint_area
        + s.opening_area
        + s.joined_area
        + s.gap_area
        + s.clipped_area
        + s.bed_area;
    if (total - s.wall_area).abs() > 1e-6 * (1.0 + s.units as f64) {
        let message = format!(
            "units ({:.6} m²), joints ({:.6} m²), openings ({:.6} m²), other walls' units ({:.6} m²), gaps ({:.6} m²) and bed joints ({:.6} m²) add up to {total:.6} m², not the wall face {:.6} m²",
            s.unit_area, s.joint_area, s.opening_area, s.joined_area, s.gap_area, s.bed_area, s.wall_area
        );
        r.fail(Code::E0614, message);
    }
}

/// The least height overlap, mm, by which an opening cuts a course: the gauge rod's tolerance
/// (the spec's contract, as the compiler applies it).
fn cut_overlap(spec: &TaskSpec) -> f64 {
    spec.asmrep.layout.gauge.tolerance
}

/// Whether opening `o` cuts `course` (by more than the gauge tolerance). Near the threshold, where rounding cannot tell, the
/// course's units decide: it is cut if none of them lies across the opening.
fn cuts_course(spec: &TaskSpec, o: &crate::spec::SpecOpening, course: &CourseUnits) -> bool {
    // A course with built units is where it was measured: up to its slack higher into an
    // opening is unclear too, and its units may reach its slack into the opening.
    let (z_overlap, threshold, slack) = (
        overlap([mm(o.z_min), mm(o.z_max)], course.band.z),
        cut_overlap(spec),
        course.band.slack,
    );
    if z_overlap > threshold + TOL + slack {
        true
    } else if z_overlap < threshold - TOL {
        false
    } else {
        !course
            .members
            .iter()
            .any(|&i| overlap(local_box(&spec.units[i]).x, [mm(o.x_min), mm(o.x_max)]) > TOL + slack)
    }
}

/// The least overlap, mm, by which a unit or a lintel carries the unit above (the spec's
/// contract, as the compiler applies it). Overlaps within [`TOLERANCE_MM`] of it are ambiguous
/// after rounding: either answer is accepted there.
const SUPPORT_OVERLAP: f64 = 0.01;

/// Whether an overlap certainly carries (`Some(true)`), certainly does not (`Some(false)`), or
/// is too close to the threshold to tell from rounded values (`None`).
fn carries(overlap: f64) -> Option<bool> {
    if overlap > SUPPORT_OVERLAP + TOL {
        Some(true)
    } else if overlap < SUPPORT_OVERLAP - TOL {
        Some(false)
    } else {
        None
    }
}

/// Recomputes what carries each unit and checks the declared `supports`; returns what carries
/// each unit.
fn supports(spec: &TaskSpec, courses: &[CourseUnits], r: &mut Report) -> Vec<Vec<usize>> {
    let mut carried_by = vec![Vec::new(); spec.units.len()];
    let ids: HashMap<&str, usize> = spec
        .units
        .iter()
        .enumerate()
        .map(|(i, u)| (u.id.as_str(), i))
        .collect();
    let mut in_course_below = vec![false; spec.units.len()];
    for (k, course) in courses.iter().enumerate() {
        let below: &[usize] = if k > 0 { &courses[k - 1].members } else { &[] };
        for &j in below {
            in_course_below[j] = true;
        }
        // Units in a course are sorted by x: the ones under a unit start where the last unit's
        // did, so the course below is swept once.
        let mut first = 0;
        for &i in course
            .members
            .iter()
            .filter(|&&i| spec.units[i].course as usize == k)
        {
            let u = &spec.units[i];
            let declared = declared_supports(u, &ids, r);
            let x0 = local_box(u).x[0];
            while first < below.len() && local_box(&spec.units[below[first]]).x[1] <= x0 {
                first += 1;
            }
            carried_by[i] = units_under(spec, i, &below[first..], &declared, r);
            declared_in_course_below(spec, u, &declared, &in_course_below, r);
        }
        for &j in below {
            in_course_below[j] = false;
        }
    }
    carried_by
}

/// The units `u` lists in `supports`, those that exist.
fn declared_supports(u: &SpecUnit, ids: &HashMap<&str, usize>, r: &mut Report) -> Vec<usize> {
    let declared: Vec<usize> = u
        .supports
        .iter()
        .filter_map(|id| ids.get(id.as_str()).copied())
        .collect();
    if declared.len() != u.supports.len() {
        r.fail(
            Code::E0615,
            format_args!(
                "unit {} rests on a unit that does not exist: {:?}",
                u.id, u.supports
            ),
        );
    }
    declared
}

/// The overlap by which unit `j` may carry unit `i`: along the wall, where they share y.
fn carrying_overlap(spec: &TaskSpec, i: usize, j: usize) -> f64 {
    let (b, bj) = (local_box(&spec.units[i]), local_box(&spec.units[j]));
    if overlap(bj.y, b.y) > TOL {
        overlap(bj.x, b.x)
    } else {
        0.0
    }
}

/// Which units of the course below carry unit `i`, checked against what it declares; where
/// rounding cannot tell, the declaration decides. `below` starts at the first unit of the
/// course below that may reach under `i`.
fn units_under(spec: &TaskSpec, i: usize, below: &[usize], declared: &[usize], r: &mut Report) -> Vec<usize> {
    let u = &spec.units[i];
    let x1 = local_box(u).x[1];
    let mut carried = Vec::new();
    for &j in below.iter().take_while(|&&j| local_box(&spec.units[j]).x[0] < x1) {
        if carries(carrying_overlap(spec, i, j)) == Some(true) && !declared.contains(&j) {
            r.fail(
                Code::E0615,
                format_args!(
                    "unit {} rests on {} but does not list it in supports",
                    u.id, spec.units[j].id
                ),
            );
        }
    }
    for &j in declared {
        match carries(carrying_overlap(spec, i, j)) {
            Some(false) => r.fail(
                Code::E0615,
                format_args!(
                    "unit {} lists {} in supports, which is not under it",
                    u.id, spec.units[j].id
                ),
            ),
            _ => carried.push(j),
        }
    }
    carried
}

fn declared_in_course_below(
    spec: &TaskSpec,
    u: &SpecUnit,
    declared: &[usize],
    in_course_below: &[bool],
    r: &mut Report,
) {
    for &j in declared {
        if !in_course_below[j] {
            r.fail(
                Code::E0615,
                format_args!(
                    "unit {} lists {} in supports, which is not in the course below",
                    u.id, spec.units[j].id
                ),
            );
        }
    }
}

fn sequence(spec: &TaskSpec, ids: &HashMap<&str, usize>, carried_by: &[Vec<usize>], r: &mut Report) {
    let mut laid_at = vec![usize::MAX; spec.units.len()];
    for (step, id) in spec.sequence.iter().enumerate() {
        match ids.get(id.as_str()) {
            None => r.fail(
                Code::E0616,
                format_args!("the sequence lays {id}, which is not a unit"),
            ),
            Some(&i) if laid_at[i] != usize::MAX => {
                r.fail(Code::E0616, format_args!("the sequence lays {id} twice"))
            }
            Some(&i) => laid_at[i] = step,
        }
    }
    for (i, u) in spec.units.iter().enumerate() {
        if laid_at[i] == usize::MAX {
            r.fail(Code::E0616, format_args!("the sequence never lays {}", u.id));
            continue;
        }
        for &s in &carried_by[i] {
            if laid_at[s] > laid_at[i] {
                r.fail(
                    Code::E0617,
                    format_args!(
                        "the sequence lays {} before {}, which carries it",
                        u.id, spec.units[s].id
                    ),
                );
            }
        }
    }
    precedence(spec, ids, carried_by, &laid_at, r);
    laying(spec, ids, r);
}

/// The precedence graph holds every unit's supports, names only units, and the sequence is one
/// of its topological orders (so it is acyclic).
fn precedence(
    spec: &TaskSpec,
    ids: &HashMap<&str, usize>,
    carried_by: &[Vec<usize>],
    laid_at: &[usize],
    r: &mut Report,
) {
    let Some(precedence) = &spec.precedence else {
        return;
    };
    for id in precedence.keys().filter(|id| !ids.contains_key(id.as_str())) {
        r.fail(
            Code::E0634,
            format_args!("the precedence graph has {id}, which is not a unit"),
        );
    }
    for (i, u) in spec.units.iter().enumerate() {
        let Some(before) = precedence.get(&u.id) else {
            r.fail(
                Code::E0634,
                format_args!("the precedence graph leaves out {}", u.id),
            );
            continue;
        };
        let mut first = Vec::with_capacity(before.len());
        for b in before {
            match ids.get(b.as_str()) {
                Some(&j) => first.push(j),
                None => r.fail(
                    Code::E0634,
                    format_args!(
                        "{} comes after {b} in the precedence graph, which is not a unit",
                        u.id
                    ),
                ),
            }
        }
        for &s in carried_by[i].iter().filter(|s| !first.contains(s)) {
            r.fail(
                Code::E0634,
                format_args!(
                    "the precedence graph lets {} be laid before {}, which carries it",
                    u.id, spec.units[s].id
                ),
            );
        }
        for &j in first
            .iter()
            .filter(|&&j| laid_at[j] > laid_at[i] && laid_at[i] != usize::MAX)
        {
            r.fail(
                Code::E0634,
                format_args!(
                    "the sequence lays {} before {}, which must come first",
                    u.id, spec.units[j].id
                ),
            );
        }
    }
}

/// The travel, stations and lead the spec reports, measured again from its sequence.
fn laying(spec: &TaskSpec, ids: &HashMap<&str, usize>, r: &mut Report) {
    let Some(laying) = &spec.laying else {
        return;
    };
    if laying.strategy != spec.asmrep.sequence.strategy {
        r.fail(
            Code::E0635,
            format_args!(
                "the spec reports the {} order, its rules ask for {}",
                laying.strategy.name(),
                spec.asmrep.sequence.strategy.name()
            ),
        );
    }
    let reach = spec.asmrep.sequence.reach / 1000.0;
    let courses = spec
        .units
        .iter()
        .map(|u| u.course as usize + 1)
        .max()
        .unwrap_or(0);
    let mut unlaid = vec![0usize; courses];
    for u in &spec.units {
        unlaid[u.course as usize] += 1;
    }
    let (mut travel, mut stations, mut ahead) = (0.0, 0u32, 0usize);
    let (mut window, mut last) = (None::<(f64, f64)>, None::<f64>);
    let (mut lowest, mut highest) = (0, 0);
    for u in spec
        .sequence
        .iter()
        .filter_map(|id| ids.get(id.as_str()))
        .map(|&i| &spec.units[i])
    {
        let x = u.local.x_min.midpoint(u.local.x_max);
        travel += last.map_or(0.0, |l: f64| (x - l).abs());
        last = Some(x);
        window = match window {
            Some((lo, hi)) if hi.max(x) - lo.min(x) <= reach + 1e-6 => Some((lo.min(x), hi.max(x))),
            _ => {
                stations += 1;
                Some((x, x))
            }
        };
        let c = u.course as usize;
        unlaid[c] = unlaid[c].saturating_sub(1);
        highest = highest.max(c);
        while lowest < courses && unlaid[lowest] == 0 {
            lowest += 1;
        }
        if lowest < courses {
            ahead = ahead.max(highest.saturating_sub(lowest));
        }
    }
    // The spec prints lengths to 1 µm: the sum of rounded centres may differ by that a unit.
    let slack = 1e-6 * (spec.sequence.len() as f64 + 1.0);
    if (travel - laying.travel).abs() > slack
        || stations != laying.stations
        || laying.moves != stations.saturating_sub(1)
        || ahead as u32 != laying.lead_ahead
    {
        r.fail(
            Code::E0635,
            format_args!(
                "the spec reports a travel of {} m, {} stations, {} moves and leads {} courses ahead; its sequence travels {travel:.3} m from {stations} stations with leads {ahead} courses ahead",
                laying.travel,
                laying.stations,
                laying.moves,
                laying.lead_ahead
            ),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::corrupt::CORRUPTIONS;
    use super::*;
    use proptest::prelude::*;

    fn case(name: &str) -> TaskSpec {
        let path = format!("{}/../tests/verify/{name}/spec.json", env!("CARGO_MANIFEST_DIR"));
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
    }

    fn codes(report: &Report) -> Vec<Code> {
        report.failures.iter().map(|f| f.code).collect()
    }

    /// Clean specs that verify: a stretcher-bond wall with a window and a lintel, an English
    /// bond one-brick wall (two leaves, header courses through them, queen closers), and one of
    /// 1½ bricks (a leaf and a header row each course, the faces alternating), and one in
    /// double Flemish (a Flemish strip on each face, quarter bats in the core).
    const CLEAN: &[&str] = &[
        "clean_wall_with_lintel",
        "clean_english_bond",
        "clean_english_one_and_a_half_brick",
        "clean_flemish_one_and_a_half_brick",
    ];

    #[test]
    fn every_corruption_finds_a_place_in_a_clean_wall() {
        let clean: Vec<TaskSpec> = CLEAN.iter().map(|name| case(name)).collect();
        for (name, spec) in CLEAN.iter().zip(&clean) {
            assert_eq!(codes(&verify(spec)), [], "{name}");
        }
        for c in CORRUPTIONS {
            let mut placed = false;
            for spec in &clean {
                let mut corrupted = spec.clone();
                if (c.apply)(&mut corrupted, 0) {
                    assert_ne!(&corrupted, spec, "{} changes nothing", c.name);
                    placed = true;
                }
            }
            assert!(placed, "{} finds no place", c.name);
        }
    }

    proptest! {
        /// Corrupted in any of the ways, at any place, a spec that verifies is rejected with the
        /// corruption's code.
        #[test]
        fn a_corrupted_clean_wall_is_rejected_with_the_corruptions_code(which in 0..CORRUPTIONS.len(), wall in 0..CLEAN.len(), pick in any::<usize>()) {
            let corruption = &CORRUPTIONS[which];
            let mut spec = case(CLEAN[wall]);
            prop_assume!((corruption.apply)(&mut spec, pick));
            let found = codes(&verify(&spec));
            prop_assert!(found.contains(&corruption.expected), "{} in {}: {:?}", corruption.name, CLEAN[wall], found);
        }
    }

    /// The corruptions that keep the spec consistent fail only on the masonry they break.
    #[test]
    fn a_bond_corrupted_with_its_bookkeeping_clean_fails_only_on_masonry() {
        for name in [
            "a missing closer",
            "a header course removed",
            "a straight joint on the back face",
        ] {
            let c = CORRUPTIONS.iter().find(|c| c.name == name).unwrap();
            let mut spec = case("clean_english_bond");
            for pick in 0..8 {
                assert!((c.apply)(&mut spec, pick), "{name}");
                let found = codes(&verify(&spec));
                assert!(found.contains(&c.expected), "{name} at {pick}: {found:?}");
                let other: Vec<Code> = found.into_iter().filter(|f| !MASONRY_CODES.contains(f)).collect();
                assert_eq!(other, [], "{name} at {pick}");
                spec = case("clean_english_bond");
            }
        }
    }

    #[test]
    fn a_gap_at_the_top_passes_when_the_top_is_left_open() {
        let spec = case("gap_at_top_closed");
        assert_eq!(codes(&verify(&spec)), [Code::E0624]);
        let open = MasonryRules {
            top_open: true,
            ..MasonryRules::new(&spec.asmrep)
        };
        assert_eq!(codes(&verify_with(&spec, &open, DEFAULT_BUILT_TOLERANCE_MM)), []);
    }

    #[test]
    fn a_narrow_pier_is_left_open_only_when_the_rules_say_so() {
        // The wall between the opening and the wall's end, narrowed to a 50 mm pier in course 1.
        let mut spec = case("clean_wall_with_lintel");
        spec.wall.length = 1.545;
        spec.units
            .retain(|u| u.local.x_max <= 1.545 || u.course != 1 && u.course != 0);
        let pier = SpecGap {
            course: 1,
            kind: SpecGapKind::Pier,
            x_min: 1.495,
            x_max: 1.545,
        };
        let fill = MasonryRules::new(&spec.asmrep);
        let courses = courses(
            &spec,
            &bands(&spec, &mut Report::default()),
            &mut Report::default(),
        );
        assert!(!masonry::pier_left_open(&spec, &fill, &courses[1], &pier));
        spec.asmrep.layout.edge.narrow_pier = crate::asmrep::NarrowPier::Leave;
        let rules = MasonryRules::new(&spec.asmrep);
        assert!(masonry::pier_left_open(&spec, &rules, &courses[1], &pier));
        let inside = SpecGap {
            x_min: 1.5,
            ..pier.clone()
        };
        assert!(
            !masonry::pier_left_open(&spec, &rules, &courses[1], &inside),
            "a pier gap ends at stopped ends"
        );
    }

    #[test]
    fn units_stacked_on_each_other_are_reported_once_each_and_nothing_is_built_on_them() {
        let mut spec = case("clean_wall_with_lintel");
        let units = spec.units.len();
        // Every unit 30 times over (the file repeats them 300 times: all pairs of
        // them are 4.5·10⁴ per unit).
        spec.units = std::iter::repeat_n(spec.units, 30).flatten().collect();
        let report = verify(&spec);
        let overlaps = report.per_code[&Code::E0610];
        // One overlap for each copy after the first: a sweep, not every pair.
        assert_eq!(overlaps, 29 * units);
        // What carries what is not judged over units that overlap.
        for code in [Code::E0615, Code::E0616, Code::E0628] {
            assert!(!report.per_code.contains_key(&code), "{code:?}");
        }
    }

    #[test]
    fn failures_of_one_code_are_listed_up_to_a_cap_then_counted() {
        let mut spec = case("clean_wall_with_lintel");
        spec.sequence.clear();
        let report = verify(&spec);
        let unlaid = spec.units.len();
        assert!(unlaid > SHOWN_PER_CODE);
        assert_eq!(codes(&report), vec![Code::E0616; SHOWN_PER_CODE + 1]);
        let last = &report.failures[SHOWN_PER_CODE].message;
        assert_eq!(
            *last,
            format!(
                "… and {} more failures like these ({unlaid} in all)",
                unlaid - SHOWN_PER_CODE
            )
        );
    }
}
