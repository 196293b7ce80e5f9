//! The independent verifier: re-checks a task spec on its own data (its wall, openings, rules,
//! units, gaps and sequence), sharing no layout code with the compiler. It rebuilds what it
//! needs from first principles — joints from neighbouring units, supports from overlaps, poses
//! from the wall frame with its own quaternion arithmetic — and compares.
//!
//! Lengths are compared in mm with a tolerance of [`TOLERANCE_MM`]: three quanta of the spec's
//! 1 µm rounding, far below any masonry tolerance.

use crate::diagnostic::{Diagnostic, Span};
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
    fn fail(&mut self, code: &'static str, message: String) {
        self.failures
            .push(Diagnostic::error(code, Span::default(), message));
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
    for (c, members) in &courses {
        overlaps(spec, *c, members, &mut report);
        partition(spec, *c, members, &mut report);
    }
    area_balance(spec, &mut report);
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
            r.fail("E0601", format!("`{field}` is {value:?}, expected {expected:?}"));
        }
    }
    if spec.source.wall_id != spec.wall.id {
        r.fail(
            "E0601",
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
            "E0602",
            "the wall's axes are not a right-handed orthonormal frame".into(),
        );
    }
    if !(w.length > 0.0 && w.height > 0.0 && w.thickness > 0.0) {
        r.fail(
            "E0602",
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
            r.fail("E0603", format!("two units are called {}", u.id));
        }
    }
    ids
}

/// Per unit: inside the wall, outside the openings, size and pose consistent, lengths legal.
fn units(spec: &TaskSpec, r: &mut Report) {
    let rules = &spec.asmrep;
    let w = &spec.wall;
    let (length, height, thickness) = (mm(w.length), mm(w.height), mm(w.thickness));
    let s = &mut r.summary;
    s.units = spec.units.len();
    s.wall_area = w.length * w.height;
    let mut failures = Vec::new();
    for u in &spec.units {
        let b = local_box(u);
        let id = &u.id;
        if b.x[0] < -TOL
            || b.x[1] > length + TOL
            || b.z[0] < -TOL
            || b.z[1] > height + TOL
            || b.y[0] < -TOL
            || b.y[1] > thickness + TOL
        {
            failures.push(("E0604", format!("unit {id} sticks out of the wall")));
        }
        if !(b.x[0] < b.x[1] && b.y[0] < b.y[1] && b.z[0] < b.z[1]) {
            failures.push(("E0604", format!("unit {id} has an empty box")));
            continue;
        }
        for o in &w.openings {
            let ob = Bx {
                x: [mm(o.x_min), mm(o.x_max)],
                y: [0.0, thickness],
                z: [mm(o.z_min), mm(o.z_max)],
            };
            if overlap(b.x, ob.x) > TOL && overlap(b.z, ob.z) > TOL {
                failures.push(("E0605", format!("unit {id} lies in opening {}", o.id)));
            }
        }
        // The unit's own x axis tells a stretcher (along the wall) from a header (across it).
        let q = u.orientation;
        let own_x = rotate(q, [1.0, 0.0, 0.0]);
        let along =
            close(own_x, w.x_axis, DIRECTION_TOL) || close(own_x, w.x_axis.map(|c| -c), DIRECTION_TOL);
        let across =
            close(own_x, w.y_axis, DIRECTION_TOL) || close(own_x, w.y_axis.map(|c| -c), DIRECTION_TOL);
        if (!along && !across) || !close(rotate(q, [0.0, 0.0, 1.0]), w.z_axis, DIRECTION_TOL) {
            failures.push((
                "E0606",
                format!("unit {id} is not oriented along or across the wall, upright"),
            ));
        }
        let dims = [b.x[1] - b.x[0], b.y[1] - b.y[0], b.z[1] - b.z[0]];
        let expected_size = if across { [dims[1], dims[0], dims[2]] } else { dims };
        if !close(u.size.map(mm), expected_size, TOL) {
            failures.push(("E0606", format!("unit {id}: its size does not match its box")));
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
            failures.push((
                "E0606",
                format!("unit {id}: its position is not the centre of its box in the wall frame"),
            ));
        }
        let size = u.size.map(mm);
        let block = &rules.block;
        if size[0] > block.length + TOL {
            failures.push((
                "E0607",
                format!(
                    "unit {id} is {:.3} mm long, longer than the unit ({} mm)",
                    size[0], block.length
                ),
            ));
        }
        if (size[1] - block.width).abs() > TOL || (size[2] - block.height).abs() > TOL {
            failures.push(("E0607", format!("unit {id} is not as wide and high as the unit")));
        }
        let whole = (size[0] - block.length).abs() <= TOL;
        match u.kind {
            SpecKind::Whole if !whole => failures.push((
                "E0607",
                format!("unit {id} is called whole but is {:.3} mm long", size[0]),
            )),
            SpecKind::Cut if whole => failures.push((
                "E0607",
                format!("unit {id} is called cut but has the full length"),
            )),
            SpecKind::Cut if size[0] < rules.layout.edge.min_cut - TOL => failures.push((
                "E0608",
                format!(
                    "unit {id} is a sliver: {:.3} mm, shorter than min_cut {} mm",
                    size[0], rules.layout.edge.min_cut
                ),
            )),
            _ => {}
        }
        match u.kind {
            SpecKind::Whole => r.summary.whole += 1,
            SpecKind::Cut => r.summary.cut += 1,
        }
        r.summary.unit_area += u.size[0] * u.size[2];
    }
    for (code, message) in failures {
        r.fail(code, message);
    }
}

/// Units by course, each sorted by x; and the course bands: course 0 on the base, each next
/// one a bed joint higher, no course missing under the top.
fn courses(spec: &TaskSpec, r: &mut Report) -> Vec<(u32, Vec<usize>)> {
    let mut by_course: std::collections::BTreeMap<u32, Vec<usize>> = Default::default();
    for (i, u) in spec.units.iter().enumerate() {
        by_course.entry(u.course).or_default().push(i);
    }
    for g in &spec.gaps {
        by_course.entry(g.course).or_default();
    }
    let rules = &spec.asmrep;
    let module = rules.block.height + rules.pattern.bed_joint;
    let mut out = Vec::with_capacity(by_course.len());
    let mut top = 0.0f64;
    for (c, mut members) in by_course {
        members.sort_by(|&a, &b| spec.units[a].local.x_min.total_cmp(&spec.units[b].local.x_min));
        let z0 = c as f64 * module;
        for &i in &members {
            let b = local_box(&spec.units[i]);
            if (b.z[0] - z0).abs() > TOL {
                r.fail(
                    "E0609",
                    format!(
                        "unit {} starts at z = {:.3} mm; course {c} lies at {z0:.3} mm (bed joints of {} mm)",
                        spec.units[i].id, b.z[0], rules.pattern.bed_joint
                    ),
                );
            }
        }
        top = top.max(z0 + rules.block.height);
        out.push((c, members));
    }
    let courses_fitting = ((mm(spec.wall.height) - rules.block.height + TOL) / module).floor() as i64 + 1;
    if (out.len() as i64) < courses_fitting {
        r.fail(
            "E0609",
            format!(
                "the spec has {} courses; {courses_fitting} fit in the wall",
                out.len()
            ),
        );
    }
    for (k, (c, _)) in out.iter().enumerate() {
        if *c as usize != k {
            r.fail("E0609", format!("course {k} is missing"));
            break;
        }
    }
    r.summary.courses = out.len();
    out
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
                    "E0610",
                    format!(
                        "units {} and {} overlap by {:.3} mm in course {course}",
                        spec.units[a].id,
                        spec.units[i].id,
                        overlap(ab.x, b.x)
                    ),
                );
            }
        }
        active.push(i);
    }
}

/// Along each course, [0, L] must be exactly units, head joints (between two units, inside
/// J_range), openings (where they meet the course) and the declared gaps.
fn partition(spec: &TaskSpec, course: u32, members: &[usize], r: &mut Report) {
    let rules = &spec.asmrep;
    let range = rules.layout.edge.joint_range;
    let length = mm(spec.wall.length);
    let z0 = course as f64 * (rules.block.height + rules.pattern.bed_joint);
    let z1 = z0 + rules.block.height;
    #[derive(Clone, Copy, PartialEq)]
    enum Piece {
        Unit(usize),
        Opening,
        Gap(usize),
    }
    let mut pieces: Vec<(f64, f64, Piece)> = members
        .iter()
        .map(|&i| {
            let b = local_box(&spec.units[i]);
            (b.x[0], b.x[1], Piece::Unit(i))
        })
        .collect();
    for o in &spec.wall.openings {
        if overlap([mm(o.z_min), mm(o.z_max)], [z0, z1]) > TOL {
            pieces.push((mm(o.x_min).max(0.0), mm(o.x_max).min(length), Piece::Opening));
        }
    }
    for (g, gap) in spec.gaps.iter().enumerate().filter(|(_, g)| g.course == course) {
        pieces.push((mm(gap.x_min), mm(gap.x_max), Piece::Gap(g)));
        let width = mm(gap.x_max - gap.x_min);
        let ok = match gap.kind {
            SpecGapKind::Jamb | SpecGapKind::End => {
                width < rules.pattern.head_joint + rules.layout.edge.min_cut + TOL
            }
            // Linear mode leaves the wall between the face and the shifted line empty: such a gap
            // runs from the line towards the nearer wall end.
            SpecGapKind::Shift => {
                let line = mm(spec.wall.layout_line_x);
                let towards_start = line <= length / 2.0;
                if towards_start {
                    (mm(gap.x_max) - line).abs() <= TOL
                } else {
                    (mm(gap.x_min) - line).abs() <= TOL
                }
            }
        };
        if !ok || width <= 0.0 {
            r.fail("E0611", format!("course {course}: the gap at x = {:.3} .. {:.3} mm could hold a unit, or is not what its kind allows", mm(gap.x_min), mm(gap.x_max)));
        }
        r.summary.gap_area += (gap.x_max - gap.x_min) * rules.block.height / 1000.0;
    }
    pieces.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.total_cmp(&b.1)));
    // Openings may overlap each other; merge them before walking.
    let mut merged: Vec<(f64, f64, Piece)> = Vec::with_capacity(pieces.len());
    for p in pieces {
        match merged.last_mut() {
            Some(last) if last.2 == Piece::Opening && p.2 == Piece::Opening && p.0 <= last.1 + TOL => {
                last.1 = last.1.max(p.1)
            }
            _ => merged.push(p),
        }
    }
    let mut cursor = (0.0, None::<Piece>);
    let mut covered = 0.0;
    for &(x0, x1, piece) in &merged {
        let space = x0 - cursor.0;
        match (cursor.1, piece) {
            (Some(Piece::Unit(a)), Piece::Unit(b)) => {
                if space < range.min - TOL || space > range.max + TOL {
                    r.fail(
                        "E0612",
                        format!("the head joint between {} and {} is {space:.3} mm, outside joint_range {} .. {} mm", spec.units[a].id, spec.units[b].id, range.min, range.max),
                    );
                }
                r.summary.joint_area += space * rules.block.height / 1e6;
                covered += space;
            }
            _ if space > TOL => r.fail(
                "E0613",
                format!(
                    "course {course}: x = {:.3} .. {x0:.3} mm is empty and not declared as a gap",
                    cursor.0
                ),
            ),
            _ if space < -TOL => r.fail(
                "E0610",
                format!("course {course}: something overlaps at x = {x0:.3} mm"),
            ),
            _ => {}
        }
        covered += x1 - x0.max(cursor.0);
        if piece == Piece::Opening {
            r.summary.opening_area += (x1 - x0) * rules.block.height / 1e6;
        }
        cursor = (cursor.0.max(x1), Some(piece));
    }
    if length - cursor.0 > TOL {
        r.fail(
            "E0613",
            format!(
                "course {course}: x = {:.3} .. {length:.3} mm is empty and not declared as a gap",
                cursor.0
            ),
        );
    }
    if (covered - length).abs() > TOL * (merged.len() as f64 + 1.0) {
        r.fail("E0614", format!("course {course}: units, joints, openings and gaps add up to {covered:.3} mm, not the wall's {length:.3} mm"));
    }
}

/// Units + head joints + openings + gaps in the courses, plus the bed joints and the top, must
/// make up the wall face.
fn area_balance(spec: &TaskSpec, r: &mut Report) {
    let s = &mut r.summary;
    let course_face = s.courses as f64 * spec.asmrep.block.height / 1000.0 * spec.wall.length;
    s.bed_area = s.wall_area - course_face;
    let total = s.unit_area + s.joint_area + s.opening_area + s.gap_area + s.bed_area;
    if (total - s.wall_area).abs() > 1e-6 * (1.0 + s.units as f64) {
        let message = format!(
            "units ({:.6} m²), joints ({:.6} m²), openings ({:.6} m²), gaps ({:.6} m²) and bed joints ({:.6} m²) add up to {total:.6} m², not the wall face {:.6} m²",
            s.unit_area, s.joint_area, s.opening_area, s.gap_area, s.bed_area, s.wall_area
        );
        r.fail("E0614", message);
    }
}

/// Recomputes what carries each unit and checks the declared `supports` and `lintel`.
fn supports(spec: &TaskSpec, courses: &[(u32, Vec<usize>)], r: &mut Report) -> Vec<Vec<usize>> {
    let mut carried_by = vec![Vec::new(); spec.units.len()];
    let rules = &spec.asmrep;
    let module = rules.block.height + rules.pattern.bed_joint;
    for (k, (c, members)) in courses.iter().enumerate() {
        let below: &[usize] = if k > 0 && courses[k - 1].0 + 1 == *c {
            &courses[k - 1].1
        } else {
            &[]
        };
        let (z0_below, z1_below) = (
            (*c as f64 - 1.0) * module,
            (*c as f64 - 1.0) * module + rules.block.height,
        );
        for &i in members {
            let u = &spec.units[i];
            let b = local_box(u);
            let actual: Vec<usize> = below
                .iter()
                .copied()
                .filter(|&j| {
                    let bj = local_box(&spec.units[j]);
                    overlap(bj.x, b.x) > TOL && overlap(bj.y, b.y) > TOL
                })
                .collect();
            let mut declared: Vec<&str> = u.supports.iter().map(String::as_str).collect();
            let mut expected: Vec<&str> = actual.iter().map(|&j| spec.units[j].id.as_str()).collect();
            declared.sort_unstable();
            expected.sort_unstable();
            if declared != expected {
                r.fail(
                    "E0615",
                    format!(
                        "unit {} says it rests on {declared:?}; under it are {expected:?}",
                        u.id
                    ),
                );
            }
            let lintel = (*c > 0).then(|| {
                spec.wall.openings.iter().find(|o| {
                    overlap([mm(o.z_min), mm(o.z_max)], [z0_below, z1_below]) > TOL
                        && overlap([mm(o.x_min), mm(o.x_max)], b.x) > TOL
                })
            });
            let lintel = lintel.flatten().map(|o| o.id.as_str());
            if u.lintel.as_deref() != lintel {
                r.fail(
                    "E0615",
                    format!(
                        "unit {} gives lintel {:?}; the opening under it is {lintel:?}",
                        u.id, u.lintel
                    ),
                );
            }
            carried_by[i] = actual;
        }
    }
    carried_by
}

fn sequence(spec: &TaskSpec, ids: &HashMap<&str, usize>, carried_by: &[Vec<usize>], r: &mut Report) {
    let mut laid_at = vec![usize::MAX; spec.units.len()];
    for (step, id) in spec.sequence.iter().enumerate() {
        match ids.get(id.as_str()) {
            None => r.fail("E0616", format!("the sequence lays {id}, which is not a unit")),
            Some(&i) if laid_at[i] != usize::MAX => r.fail("E0616", format!("the sequence lays {id} twice")),
            Some(&i) => laid_at[i] = step,
        }
    }
    for (i, u) in spec.units.iter().enumerate() {
        if laid_at[i] == usize::MAX {
            r.fail("E0616", format!("the sequence never lays {}", u.id));
            continue;
        }
        for &s in &carried_by[i] {
            if laid_at[s] > laid_at[i] {
                r.fail(
                    "E0617",
                    format!(
                        "the sequence lays {} before {}, which carries it",
                        u.id, spec.units[s].id
                    ),
                );
            }
        }
    }
}
