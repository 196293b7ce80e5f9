//! The independent verifier: re-checks a task spec on its own data (its wall, openings, rules,
//! units, gaps and sequence), sharing no layout code with the compiler. It rebuilds what it
//! needs from first principles — joints from neighbouring units, supports from overlaps, poses
//! from the wall frame with its own quaternion arithmetic — and compares.
//!
//! Lengths are compared in mm with a tolerance of [`TOLERANCE_MM`]: three quanta of the spec's
//! 1 µm rounding, far below any masonry tolerance.

use crate::codes::Code;
use crate::compile::grid::GaugeRules;
use crate::diagnostic::Diagnostic;
use crate::format_length::{figure_in_message, in_message};
use crate::spec::{SpecGapKind, SpecKind, SpecUnit, TaskSpec, FORMAT};
use std::collections::HashMap;

pub const TOLERANCE_MM: f64 = 0.003;
const TOL: f64 = TOLERANCE_MM;
/// Direction components are printed with 9 decimals; poses are compared to 5 µm.
const DIRECTION_TOL: f64 = 1e-6;
const POSITION_TOL_MM: f64 = 0.005;

/// What the spec adds up to, in m² of wall face.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Summary {
    pub units: usize,
    pub whole: usize,
    pub cut: usize,
    pub courses: usize,
    pub unit_area: f64,
    pub joint_area: f64,
    /// Openings where they cut the courses.
    pub opening_area: f64,
    pub gap_area: f64,
    /// The bed joints and the space over the top course: the wall face outside the courses.
    pub bed_area: f64,
    pub wall_area: f64,
}

#[derive(Debug, Clone, Default, PartialEq)]
pub struct Report {
    pub failures: Vec<Diagnostic>,
    pub summary: Summary,
}

impl Report {
    fn fail(&mut self, code: Code, message: String) {
        self.failures.push(Diagnostic::error(code, None, message));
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

pub fn verify(spec: &TaskSpec) -> Report {
    let mut report = Report::default();
    header(spec, &mut report);
    if !wall_frame(spec, &mut report) {
        return report;
    }
    let ids = unit_ids(spec, &mut report);
    units(spec, &mut report);
    let courses = courses(spec, &mut report);
    for course in &courses {
        overlaps(spec, course.course, &course.members, &mut report);
        partition(spec, course, &mut report);
    }
    area_balance(spec, &courses, &mut report);
    let supports = supports(spec, &courses, &mut report);
    sequence(spec, &ids, &supports, &mut report);
    report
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
                format!("`{field}` is {value:?}, expected {expected:?}"),
            );
        }
    }
    if spec.source.wall_id != spec.wall.id {
        r.fail(
            Code::E0601,
            format!(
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
            "the wall's axes are not a right-handed orthonormal frame".into(),
        );
    }
    if !(w.length > 0.0 && w.height > 0.0 && w.thickness > 0.0) {
        r.fail(
            Code::E0602,
            "the wall's length, height and thickness must be positive".into(),
        );
        return false;
    }
    ok
}

fn unit_ids<'a>(spec: &'a TaskSpec, r: &mut Report) -> HashMap<&'a str, usize> {
    let mut ids = HashMap::with_capacity(spec.units.len());
    for (i, u) in spec.units.iter().enumerate() {
        if ids.insert(u.id.as_str(), i).is_some() {
            r.fail(Code::E0603, format!("two units are called {}", u.id));
        }
    }
    ids
}

/// Per unit: inside the wall, outside the openings, size and pose consistent, lengths legal.
fn units(spec: &TaskSpec, r: &mut Report) {
    r.summary.units = spec.units.len();
    r.summary.wall_area = spec.wall.length * spec.wall.height;
    let gauge = GaugeRules::new(&spec.asmrep);
    for u in &spec.units {
        let b = local_box(u);
        if !inside_wall(spec, u, &b, r) {
            continue;
        }
        outside_openings(spec, u, &b, r);
        pose(spec, u, &b, r);
        against_the_unit_size(spec, &gauge, u, r);
        match u.kind {
            SpecKind::Whole => r.summary.whole += 1,
            SpecKind::Cut => r.summary.cut += 1,
        }
        r.summary.unit_area += u.size[0] * u.size[2];
    }
}

/// Whether the unit's box is not empty (the other checks need one); it may still stick out.
fn inside_wall(spec: &TaskSpec, u: &SpecUnit, b: &Bx, r: &mut Report) -> bool {
    let w = &spec.wall;
    let (length, height, thickness) = (mm(w.length), mm(w.height), mm(w.thickness));
    let id = &u.id;
    if b.x[0] < -TOL
        || b.x[1] > length + TOL
        || b.z[0] < -TOL
        || b.z[1] > height + TOL
        || b.y[0] < -TOL
        || b.y[1] > thickness + TOL
    {
        r.fail(Code::E0604, format!("unit {id} sticks out of the wall"));
    }
    if !(b.x[0] < b.x[1] && b.y[0] < b.y[1] && b.z[0] < b.z[1]) {
        r.fail(Code::E0604, format!("unit {id} has an empty box"));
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
        if overlap(b.x, ob.x) > TOL && overlap(b.z, ob.z) > cut_overlap(spec) + TOL {
            r.fail(Code::E0605, format!("unit {} lies in opening {}", u.id, o.id));
        }
    }
}

/// The unit's orientation, size and position agree with its box in the wall frame.
fn pose(spec: &TaskSpec, u: &SpecUnit, b: &Bx, r: &mut Report) {
    let w = &spec.wall;
    let id = &u.id;
    // The unit's own x axis tells a stretcher (along the wall) from a header (across it).
    let q = u.orientation;
    let own_x = rotate(q, [1.0, 0.0, 0.0]);
    let along = close(own_x, w.x_axis, DIRECTION_TOL) || close(own_x, w.x_axis.map(|c| -c), DIRECTION_TOL);
    let across = close(own_x, w.y_axis, DIRECTION_TOL) || close(own_x, w.y_axis.map(|c| -c), DIRECTION_TOL);
    if (!along && !across) || !close(rotate(q, [0.0, 0.0, 1.0]), w.z_axis, DIRECTION_TOL) {
        r.fail(
            Code::E0606,
            format!("unit {id} is not oriented along or across the wall, upright"),
        );
    }
    let dims = [b.x[1] - b.x[0], b.y[1] - b.y[0], b.z[1] - b.z[0]];
    let expected_size = if across { [dims[1], dims[0], dims[2]] } else { dims };
    if !close(u.size.map(mm), expected_size, TOL) {
        r.fail(Code::E0606, format!("unit {id}: its size does not match its box"));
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
            format!("unit {id}: its position is not the centre of its box in the wall frame"),
        );
    }
}

/// The unit is the rules' unit, or a cut of it no shorter than `min_cut` (or, in a levelling
/// course, cut to a height of at least `levelling_min`); whole only at length and height.
fn against_the_unit_size(spec: &TaskSpec, gauge: &GaugeRules, u: &SpecUnit, r: &mut Report) {
    let rules = &spec.asmrep;
    let id = &u.id;
    let size = u.size.map(mm);
    let block = &rules.block;
    if size[0] > block.length + TOL {
        r.fail(
            Code::E0607,
            format!(
                "unit {id} is {} long, longer than the unit ({})",
                in_message(size[0]),
                in_message(block.length)
            ),
        );
    }
    let full_height = (size[2] - block.height).abs() <= TOL;
    let levelling = u.kind == SpecKind::Cut && size[2] >= gauge.levelling_min - TOL && size[2] < block.height;
    if (size[1] - block.width).abs() > TOL || !(full_height || levelling) {
        r.fail(
            Code::E0607,
            format!(
                "unit {id} is not as wide as the unit, or neither as high as it nor a levelling course's cut of at least {}",
                in_message(gauge.levelling_min)
            ),
        );
    }
    let whole = (size[0] - block.length).abs() <= TOL && full_height;
    match u.kind {
        SpecKind::Whole if !whole => r.fail(
            Code::E0607,
            format!("unit {id} is called whole but is {} long", in_message(size[0])),
        ),
        SpecKind::Cut if size[0] < rules.layout.edge.min_cut - TOL => r.fail(
            Code::E0608,
            format!(
                "unit {id} is a sliver: {}, shorter than min_cut {}",
                in_message(size[0]),
                in_message(rules.layout.edge.min_cut)
            ),
        ),
        _ => {}
    }
}

/// A course of the spec: its units, sorted by x, and its height band, mm.
struct Course {
    course: u32,
    members: Vec<usize>,
    z: [f64; 2],
}

/// The spec's courses, from course 0 to the highest with a unit or a gap, and those over it
/// that certainly fit at the nominal pitch. A course's band is its units', which must all lie
/// at one height; course 0 lies on the base, and each next one a bed joint inside
/// `bed_joint_range` higher (the gauge rod's contract). A course with only gaps lies where they
/// say; one with neither, where the courses around it leave room: it must be accounted for by
/// openings, which [`partition`] checks like any other.
fn courses(spec: &TaskSpec, r: &mut Report) -> Vec<Course> {
    let gauge = GaugeRules::new(&spec.asmrep);
    let highest = spec
        .units
        .iter()
        .map(|u| u.course)
        .chain(spec.gaps.iter().map(|g| g.course))
        .max();
    let mut out: Vec<Course> = (0..highest.map_or(0, |c| c + 1))
        .map(|course| Course {
            course,
            members: Vec::new(),
            z: [0.0; 2],
        })
        .collect();
    for (i, u) in spec.units.iter().enumerate() {
        out[u.course as usize].members.push(i);
    }
    let mut known = vec![false; out.len()];
    for course in out.iter_mut() {
        let members = &mut course.members;
        members.sort_by(|&a, &b| spec.units[a].local.x_min.total_cmp(&spec.units[b].local.x_min));
        // Its units and its gaps say where it lies, and must agree.
        let units = members.iter().map(|&i| {
            let u = &spec.units[i];
            (format!("unit {}", u.id), local_box(u).z)
        });
        let gaps = spec.gaps.iter().filter(|g| g.course == course.course).map(|g| {
            let at = format!("the gap at x = {} mm", figure_in_message(mm(g.x_min)));
            (at, [mm(g.z_min), mm(g.z_max)])
        });
        for (what, z) in units.chain(gaps) {
            if !known[course.course as usize] {
                (course.z, known[course.course as usize]) = (z, true);
            } else if (z[0] - course.z[0]).abs() > TOL || (z[1] - course.z[1]).abs() > TOL {
                r.fail(
                    Code::E0609,
                    format!(
                        "{what} lies at z = {} .. {} mm; course {} at {} .. {} mm",
                        figure_in_message(z[0]),
                        figure_in_message(z[1]),
                        course.course,
                        figure_in_message(course.z[0]),
                        figure_in_message(course.z[1])
                    ),
                );
            }
        }
    }
    // The courses with neither between those placed, then over the last.
    let mut below: Option<usize> = None;
    for c in (0..out.len()).filter(|&c| known[c]) {
        let first = below.map_or(0, |b| b + 1);
        let from = below.map(|b| out[b].z[1]);
        let Some(bands) = spread(&gauge, from, out[c].z[0], c - first) else {
            let room = in_message(out[c].z[0] - from.unwrap_or(0.0));
            let (min, max) = (gauge.bed_joint_range.min, gauge.bed_joint_range.max);
            let range = format!("{} .. {} mm", figure_in_message(min), figure_in_message(max));
            r.fail(
                Code::E0609,
                match (c - first, from) {
                    (0, None) => format!("course {c} starts {room} above the base, not on it"),
                    (0, Some(_)) => format!("the bed joint under course {c} is {room}, outside bed_joint_range {range}"),
                    (m, _) => format!("courses {first} to {} are empty, and the {room} under course {c} cannot hold them with bed joints of {range}", first + m - 1),
                },
            );
            below = Some(c);
            continue;
        };
        for (k, z) in bands.into_iter().enumerate() {
            out[first + k].z = z;
        }
        below = Some(c);
    }
    // Over the last course placed, those that certainly fit at the nominal pitch (a top course
    // that overshoots the wall by less than the tolerance may be laid or left out: the spec's
    // rounding cannot tell which side of the top it is on).
    let (pitch, height) = (gauge.unit_height + gauge.bed_joint, mm(spec.wall.height));
    let mut z = below.map_or(0.0, |b| out[b].z[1] + gauge.bed_joint);
    while z + gauge.unit_height <= height - TOL {
        out.push(Course {
            course: out.len() as u32,
            members: Vec::new(),
            z: [z, z + gauge.unit_height],
        });
        z += pitch;
    }
    r.summary.courses = out.len();
    out
}

/// The bands of `m` courses with neither units nor gaps over `from` (the top of the course
/// below, which a bed joint follows; `None`: the base) and under `to` (the next course's bottom,
/// a bed joint over them), spread evenly: whole units at equal joints as near the nominal as the
/// room allows, else lower courses at the least joint. `None` when they cannot fit there.
fn spread(gauge: &GaugeRules, from: Option<f64>, to: f64, m: usize) -> Option<Vec<[f64; 2]>> {
    let (range, h) = (gauge.bed_joint_range, gauge.unit_height);
    let joints = m + usize::from(from.is_some());
    let room = to - from.unwrap_or(0.0);
    let least = m as f64 * gauge.levelling_min.min(h) + joints as f64 * range.min;
    let most = m as f64 * h + joints as f64 * range.max;
    if room < least - TOL || room > most + TOL {
        return None;
    }
    let joint = if joints == 0 {
        0.0
    } else {
        ((room - m as f64 * h) / joints as f64).clamp(range.min, range.max)
    };
    let height = if m == 0 {
        0.0
    } else {
        (room - joints as f64 * joint) / m as f64
    };
    let mut z = from.map_or(0.0, |f| f + joint);
    Some(
        (0..m)
            .map(|_| {
                let band = [z, z + height];
                z += height + joint;
                band
            })
            .collect(),
    )
}

fn overlaps(spec: &TaskSpec, course: u32, members: &[usize], r: &mut Report) {
    let mut active: Vec<usize> = Vec::new();
    for &i in members {
        let b = local_box(&spec.units[i]);
        active.retain(|&a| local_box(&spec.units[a]).x[1] > b.x[0] + TOL);
        for &a in &active {
            let ab = local_box(&spec.units[a]);
            if overlap(ab.x, b.x) > TOL && overlap(ab.y, b.y) > TOL && overlap(ab.z, b.z) > TOL {
                r.fail(
                    Code::E0610,
                    format!(
                        "units {} and {} overlap by {} in course {course}",
                        spec.units[a].id,
                        spec.units[i].id,
                        in_message(overlap(ab.x, b.x))
                    ),
                );
            }
        }
        active.push(i);
    }
}

/// What lies along a course.
#[derive(Clone, Copy, PartialEq)]
enum Piece {
    Unit(usize),
    Opening,
    Gap(usize),
}

/// A piece from `x0` to `x1`, mm along the wall.
type Stretch = (f64, f64, Piece);

/// Along each course, [0, L] must be exactly units, head joints (between two units, inside
/// J_range), openings (where they meet the course) and the declared gaps.
fn partition(spec: &TaskSpec, band: &Course, r: &mut Report) {
    let course = band.course;
    let mut pieces = units_and_openings(spec, band);
    let height = band.z[1] - band.z[0];
    for (g, gap) in spec.gaps.iter().enumerate().filter(|(_, g)| g.course == course) {
        gap_kind_allows(spec, course, gap, r);
        pieces.push((mm(gap.x_min), mm(gap.x_max), Piece::Gap(g)));
        r.summary.gap_area += (gap.x_max - gap.x_min) * height / 1000.0;
    }
    pieces.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    let merged = merge_openings(pieces);
    walk_course(spec, course, height, &merged, r);
}

/// The course's units, and the openings where they cut it (clipped to the wall).
fn units_and_openings(spec: &TaskSpec, band: &Course) -> Vec<Stretch> {
    let length = mm(spec.wall.length);
    let mut pieces: Vec<Stretch> = band
        .members
        .iter()
        .map(|&i| {
            let b = local_box(&spec.units[i]);
            (b.x[0], b.x[1], Piece::Unit(i))
        })
        .collect();
    for o in &spec.wall.openings {
        if cuts_course(spec, o, band) {
            pieces.push((mm(o.x_min).max(0.0), mm(o.x_max).min(length), Piece::Opening));
        }
    }
    pieces
}

/// A gap may not be one that could have held a unit.
fn gap_kind_allows(spec: &TaskSpec, course: u32, gap: &crate::spec::SpecGap, r: &mut Report) {
    let edge = &spec.asmrep.layout.edge;
    let length = mm(spec.wall.length);
    let width = mm(gap.x_max - gap.x_min);
    let ok = match gap.kind {
        // At most a dropped piece (< s_min) with its joint, which the edge policy may have
        // widened up to J_range.max: anything wider could have held a cut unit.
        SpecGapKind::Jamb | SpecGapKind::End => width < edge.joint_range.max + edge.min_cut + TOL,
        // Linear mode leaves the wall between the face and the shifted line empty.
        SpecGapKind::Shift => {
            let clip = |x: f64| mm(x).clamp(0.0, length);
            let line = clip(spec.wall.layout_line_x);
            let face = spec.wall.reference_face_x.map_or(line, clip);
            mm(gap.x_min) >= line.min(face) - TOL && mm(gap.x_max) <= line.max(face) + TOL
        }
    };
    if !ok || width <= 0.0 {
        r.fail(Code::E0611, format!("course {course}: the gap at x = {} .. {} mm could hold a unit, or is not what its kind allows", figure_in_message(mm(gap.x_min)), figure_in_message(mm(gap.x_max))));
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

/// Walks the course from 0 to L: between two units a head joint in range, elsewhere nothing
/// left empty or covered twice, and all of it adding up to the wall's length.
fn walk_course(spec: &TaskSpec, course: u32, height: f64, merged: &[Stretch], r: &mut Report) {
    let rules = &spec.asmrep;
    let range = rules.layout.edge.joint_range;
    let length = mm(spec.wall.length);
    let mut cursor = (0.0, None::<Piece>);
    let mut covered = 0.0;
    for &(x0, x1, piece) in merged {
        let space = x0 - cursor.0;
        match (cursor.1, piece) {
            (Some(Piece::Unit(a)), Piece::Unit(b)) => {
                if space < range.min - TOL || space > range.max + TOL {
                    r.fail(
                        Code::E0612,
                        format!(
                            "the head joint between {} and {} is {}, outside joint_range {} .. {} mm",
                            spec.units[a].id,
                            spec.units[b].id,
                            in_message(space),
                            figure_in_message(range.min),
                            figure_in_message(range.max)
                        ),
                    );
                }
                r.summary.joint_area += space * height / 1e6;
                covered += space;
            }
            _ if space > TOL => r.fail(
                Code::E0613,
                format!(
                    "course {course}: x = {} .. {} mm is empty and not declared as a gap",
                    figure_in_message(cursor.0),
                    figure_in_message(x0)
                ),
            ),
            _ if space < -TOL => r.fail(
                Code::E0610,
                format!("course {course}: something overlaps at x = {}", in_message(x0)),
            ),
            _ => {}
        }
        covered += x1 - x0.max(cursor.0);
        if piece == Piece::Opening {
            r.summary.opening_area += (x1 - x0) * height / 1e6;
        }
        cursor = (cursor.0.max(x1), Some(piece));
    }
    if length - cursor.0 > TOL {
        r.fail(
            Code::E0613,
            format!(
                "course {course}: x = {} .. {} mm is empty and not declared as a gap",
                figure_in_message(cursor.0),
                figure_in_message(length)
            ),
        );
    }
    if (covered - length).abs() > TOL * (merged.len() as f64 + 1.0) {
        r.fail(
            Code::E0614,
            format!(
                "course {course}: units, joints, openings and gaps add up to {}, not the wall's {}",
                in_message(covered),
                in_message(length)
            ),
        );
    }
}

/// Units + head joints + openings + gaps in the courses, plus the bed joints and the top, must
/// make up the wall face.
fn area_balance(spec: &TaskSpec, courses: &[Course], r: &mut Report) {
    let s = &mut r.summary;
    let heights: f64 = courses.iter().map(|c| c.z[1] - c.z[0]).sum();
    let course_face = heights / 1000.0 * spec.wall.length;
    s.bed_area = s.wall_area - course_face;
    let total = s.unit_area + s.joint_area + s.opening_area + s.gap_area + s.bed_area;
    if (total - s.wall_area).abs() > 1e-6 * (1.0 + s.units as f64) {
        let message = format!(
            "units ({:.6} m²), joints ({:.6} m²), openings ({:.6} m²), gaps ({:.6} m²) and bed joints ({:.6} m²) add up to {total:.6} m², not the wall face {:.6} m²",
            s.unit_area, s.joint_area, s.opening_area, s.gap_area, s.bed_area, s.wall_area
        );
        r.fail(Code::E0614, message);
    }
}

/// The least height overlap, mm, by which an opening cuts a course: the gauge rod's tolerance
/// (the spec's contract, as the compiler applies it).
fn cut_overlap(spec: &TaskSpec) -> f64 {
    GaugeRules::new(&spec.asmrep).tolerance
}

/// Whether opening `o` cuts the course `band`. Near the threshold, where rounding cannot tell,
/// the course's units decide: it is cut if none of them lies across the opening.
fn cuts_course(spec: &TaskSpec, o: &crate::spec::SpecOpening, band: &Course) -> bool {
    let z_overlap = overlap([mm(o.z_min), mm(o.z_max)], band.z);
    let threshold = cut_overlap(spec);
    if z_overlap > threshold + TOL {
        true
    } else if z_overlap < threshold - TOL {
        false
    } else {
        !band
            .members
            .iter()
            .any(|&i| overlap(local_box(&spec.units[i]).x, [mm(o.x_min), mm(o.x_max)]) > TOL)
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

/// Recomputes what carries each unit and checks the declared `supports` and `lintel`; returns
/// what carries each unit.
fn supports(spec: &TaskSpec, courses: &[Course], r: &mut Report) -> Vec<Vec<usize>> {
    let mut carried_by = vec![Vec::new(); spec.units.len()];
    let ids: HashMap<&str, usize> = spec
        .units
        .iter()
        .enumerate()
        .map(|(i, u)| (u.id.as_str(), i))
        .collect();
    for (k, course) in courses.iter().enumerate() {
        let below = k.checked_sub(1).map(|b| &courses[b]);
        let below_members: &[usize] = below.map_or(&[], |b| &b.members);
        for &i in &course.members {
            let u = &spec.units[i];
            let declared = declared_supports(u, &ids, r);
            carried_by[i] = units_under(spec, i, below_members, &declared, r);
            declared_in_course_below(spec, u, &declared, r);
            lintel_under(spec, below, u, r);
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
            format!(
                "unit {} rests on a unit that does not exist: {:?}",
                u.id, u.supports
            ),
        );
    }
    declared
}

/// Which units of the course below carry unit `i`, checked against what it declares; where
/// rounding cannot tell, the declaration decides.
fn units_under(spec: &TaskSpec, i: usize, below: &[usize], declared: &[usize], r: &mut Report) -> Vec<usize> {
    let u = &spec.units[i];
    let b = local_box(u);
    let mut carried = Vec::new();
    for &j in below {
        let bj = local_box(&spec.units[j]);
        let overlap = if overlap(bj.y, b.y) > TOL {
            overlap(bj.x, b.x)
        } else {
            0.0
        };
        let says = declared.contains(&j);
        match carries(overlap) {
            Some(true) if !says => r.fail(
                Code::E0615,
                format!(
                    "unit {} rests on {} but does not list it in supports",
                    u.id, spec.units[j].id
                ),
            ),
            Some(false) if says => r.fail(
                Code::E0615,
                format!(
                    "unit {} lists {} in supports, which is not under it",
                    u.id, spec.units[j].id
                ),
            ),
            Some(true) => carried.push(j),
            None if says => carried.push(j),
            _ => {}
        }
    }
    carried
}

fn declared_in_course_below(spec: &TaskSpec, u: &SpecUnit, declared: &[usize], r: &mut Report) {
    for &j in declared {
        if spec.units[j].course + 1 != u.course {
            r.fail(
                Code::E0615,
                format!(
                    "unit {} lists {} in supports, which is not in the course below",
                    u.id, spec.units[j].id
                ),
            );
        }
    }
}

/// The opening under `u` (over the course `below`), if one carries it on a lintel, checked against its `lintel`; where rounding cannot tell, the declaration decides.
fn lintel_under(spec: &TaskSpec, below: Option<&Course>, u: &SpecUnit, r: &mut Report) {
    let b = local_box(u);
    let mut lintel = None::<Option<&str>>;
    if let Some(below) = below {
        for o in &spec.wall.openings {
            if !cuts_course(spec, o, below) {
                continue;
            }
            match carries(overlap([mm(o.x_min), mm(o.x_max)], b.x)) {
                Some(true) if lintel.is_none() => lintel = Some(Some(o.id.as_str())),
                None if lintel.is_none() && u.lintel.as_deref() == Some(o.id.as_str()) => {
                    lintel = Some(Some(o.id.as_str()))
                }
                _ => {}
            }
        }
    }
    let lintel = lintel.flatten();
    if u.lintel.as_deref() != lintel {
        r.fail(
            Code::E0615,
            format!(
                "unit {} gives lintel {:?}; the opening under it is {lintel:?}",
                u.id, u.lintel
            ),
        );
    }
}

fn sequence(spec: &TaskSpec, ids: &HashMap<&str, usize>, carried_by: &[Vec<usize>], r: &mut Report) {
    let mut laid_at = vec![usize::MAX; spec.units.len()];
    for (step, id) in spec.sequence.iter().enumerate() {
        match ids.get(id.as_str()) {
            None => r.fail(
                Code::E0616,
                format!("the sequence lays {id}, which is not a unit"),
            ),
            Some(&i) if laid_at[i] != usize::MAX => {
                r.fail(Code::E0616, format!("the sequence lays {id} twice"))
            }
            Some(&i) => laid_at[i] = step,
        }
    }
    for (i, u) in spec.units.iter().enumerate() {
        if laid_at[i] == usize::MAX {
            r.fail(Code::E0616, format!("the sequence never lays {}", u.id));
            continue;
        }
        for &s in &carried_by[i] {
            if laid_at[s] > laid_at[i] {
                r.fail(
                    Code::E0617,
                    format!(
                        "the sequence lays {} before {}, which carries it",
                        u.id, spec.units[s].id
                    ),
                );
            }
        }
    }
}
