//! Ways to corrupt a task spec that the masonry checks must reject, for the verifier's tests:
//! each takes a spec and `pick` (which of the places it could corrupt, modulo their count) and
//! says whether it found a place. The spec stays consistent where it can (poses follow boxes,
//! removed units leave `supports` and `sequence`), so that the masonry check is what fails.
//!
//! [`CORRUPTIONS`] lists them with the code each must be rejected with; a property test runs
//! them on any spec that verifies.

use super::masonry::MasonryRules;
use super::{carries, carrying_overlap, facing, Facing};
use crate::codes::Code;
use crate::spec::{SpecGap, SpecGapKind, SpecKind, SpecUnit, TaskSpec};

/// One way to corrupt a spec.
pub struct Corruption {
    pub name: &'static str,
    /// What [`super::verify`] must report for the corrupted spec.
    pub expected: Code,
    /// Corrupts the spec at the `pick`-th place it can; `false` if it has none.
    pub apply: fn(&mut TaskSpec, usize) -> bool,
    /// Whether it needs a bond with headers (leaves, header courses, closers): a one-leaf wall
    /// has no place for it.
    pub needs_headers: bool,
}

pub const CORRUPTIONS: &[Corruption] = &[
    Corruption {
        name: "a straight joint",
        expected: Code::E0619,
        apply: straight_joint,
        needs_headers: false,
    },
    Corruption {
        name: "a hole at a jamb",
        expected: Code::E0620,
        apply: hole_at_jamb,
        needs_headers: false,
    },
    Corruption {
        name: "a bed joint outside the range",
        expected: Code::E0621,
        apply: wide_bed_joint,
        needs_headers: false,
    },
    Corruption {
        name: "an open gap under a sill",
        expected: Code::E0622,
        apply: gap_under_sill,
        needs_headers: false,
    },
    Corruption {
        name: "a gap at the top",
        expected: Code::E0624,
        apply: gap_at_top,
        needs_headers: false,
    },
    Corruption {
        name: "a missing lintel",
        expected: Code::E0625,
        apply: missing_lintel,
        needs_headers: false,
    },
    Corruption {
        name: "a lintel with short bearing",
        expected: Code::E0626,
        apply: short_bearing,
        needs_headers: false,
    },
    Corruption {
        name: "a unit bearing on less than half its length",
        expected: Code::E0628,
        apply: undermined_unit,
        needs_headers: false,
    },
    Corruption {
        name: "a missing closer",
        expected: Code::E0619,
        apply: missing_closer,
        needs_headers: true,
    },
    Corruption {
        name: "a header course removed",
        expected: Code::E0631,
        apply: header_course_removed,
        needs_headers: true,
    },
    Corruption {
        name: "a leaf missing",
        expected: Code::E0633,
        apply: leaf_missing,
        needs_headers: true,
    },
    Corruption {
        name: "a straight joint on the back face",
        expected: Code::E0619,
        apply: back_face_straight_joint,
        needs_headers: true,
    },
];

/// The `pick`-th of `candidates` (wrapping), if there is one.
fn nth<T: Copy>(candidates: &[T], pick: usize) -> Option<T> {
    (!candidates.is_empty()).then(|| candidates[pick % candidates.len()])
}

/// Sets unit `i`'s extent along the wall to `x` (mm), moving its size (a stretcher's length, a
/// header's width) and position with it; a unit is whole or cut as its new size is.
pub fn set_x(spec: &mut TaskSpec, i: usize, x: [f64; 2]) {
    let axis = spec.wall.x_axis;
    let along = usize::from(facing(spec, &spec.units[i]) == Some(Facing::Header));
    let block = &spec.asmrep.block;
    let nominal = [block.length, block.width, block.height];
    let u = &mut spec.units[i];
    let (old_centre, new_centre) = ((u.local.x_min + u.local.x_max) / 2.0, (x[0] + x[1]) / 2000.0);
    u.local.x_min = x[0] / 1000.0;
    u.local.x_max = x[1] / 1000.0;
    u.size[along] = (x[1] - x[0]) / 1000.0;
    for (p, a) in u.position.iter_mut().zip(axis) {
        *p += a * (new_centre - old_centre);
    }
    if u.kind != SpecKind::Lintel {
        let whole = u
            .size
            .iter()
            .zip(nominal)
            .all(|(s, n)| (s * 1000.0 - n).abs() <= 1e-3);
        u.kind = if whole { SpecKind::Whole } else { SpecKind::Cut };
    }
}

/// Moves unit `i` up by `dz` mm, with its position.
fn lift(spec: &mut TaskSpec, i: usize, dz: f64) {
    let axis = spec.wall.z_axis;
    let u = &mut spec.units[i];
    u.local.z_min += dz / 1000.0;
    u.local.z_max += dz / 1000.0;
    for (p, a) in u.position.iter_mut().zip(axis) {
        *p += a * dz / 1000.0;
    }
}

/// Removes unit `i`, and its id from every unit's `supports` and from the sequence.
pub fn remove_unit(spec: &mut TaskSpec, i: usize) -> SpecUnit {
    let removed = spec.units.remove(i);
    for u in &mut spec.units {
        u.supports.retain(|s| *s != removed.id);
    }
    spec.sequence.retain(|s| *s != removed.id);
    removed
}

fn x_of(u: &SpecUnit) -> [f64; 2] {
    [u.local.x_min * 1000.0, u.local.x_max * 1000.0]
}

/// The units of course `c`, by x.
fn course_units(spec: &TaskSpec, c: u32) -> Vec<usize> {
    let mut units: Vec<usize> = (0..spec.units.len())
        .filter(|&i| spec.units[i].course == c)
        .collect();
    units.sort_by(|&a, &b| spec.units[a].local.x_min.total_cmp(&spec.units[b].local.x_min));
    units
}

/// The units of course `c` across the wall at y = `y_min` .. `y_max` (mm) as unit `of` is, by x.
fn row_units(spec: &TaskSpec, c: u32, of: usize) -> Vec<usize> {
    let y = |i: usize| (spec.units[i].local.y_min, spec.units[i].local.y_max);
    let ((y0, y1), same) = (y(of), |a: f64, b: f64| (a - b).abs() <= 1e-6);
    course_units(spec, c)
        .into_iter()
        .filter(|&i| same(y(i).0, y0) && same(y(i).1, y1))
        .collect()
}

/// Pairs of units next to each other in a row of a course: (left, right), a head joint between
/// them.
fn joints(spec: &TaskSpec, c: u32) -> Vec<(usize, usize)> {
    let max = spec.asmrep.layout.edge.joint_range.max + 1e-3;
    let mut out = Vec::new();
    let mut seen = vec![false; spec.units.len()];
    for first in course_units(spec, c) {
        if seen[first] {
            continue;
        }
        let row = row_units(spec, c, first);
        for &i in &row {
            seen[i] = true;
        }
        out.extend(
            row.windows(2)
                .filter(|w| x_of(&spec.units[w[1]])[0] - x_of(&spec.units[w[0]])[1] <= max)
                .map(|w| (w[0], w[1])),
        );
    }
    out
}

/// Recomputes the `supports` of the units of courses `c` and `c + 1` after units of course `c`
/// changed: the units of the course below that carry them, and the lintels they rest on.
fn resupport(spec: &mut TaskSpec, c: u32) {
    for i in 0..spec.units.len() {
        let k = spec.units[i].course;
        if k == 0 || (k != c && k != c + 1) {
            continue;
        }
        let supports: Vec<String> = (0..spec.units.len())
            .filter(|&j| {
                let below = &spec.units[j];
                if below.kind == SpecKind::Lintel {
                    spec.units[i].supports.contains(&below.id)
                } else {
                    below.course + 1 == k && carries(carrying_overlap(spec, i, j)) == Some(true)
                }
            })
            .map(|j| spec.units[j].id.clone())
            .collect();
        spec.units[i].supports = supports;
    }
}

/// An id course `c` does not have yet, as the compiler names units.
fn fresh_id(spec: &TaskSpec, c: u32) -> String {
    (0..)
        .map(|n| format!("c{c}u{n}"))
        .find(|id| spec.units.iter().all(|u| u.id != *id))
        .expect("a course has fewer units than ids")
}

/// Adds `unit` (its id fresh) and lays it in the sequence at `step`.
fn add_unit(spec: &mut TaskSpec, unit: SpecUnit, step: usize) -> usize {
    spec.sequence
        .insert(step.min(spec.sequence.len()), unit.id.clone());
    spec.units.push(unit);
    spec.units.len() - 1
}

fn step_of(spec: &TaskSpec, id: &str) -> usize {
    spec.sequence
        .iter()
        .position(|s| s == id)
        .unwrap_or(spec.sequence.len())
}

/// A header cut along the wall.
fn is_closer(spec: &TaskSpec, u: &SpecUnit) -> bool {
    u.kind == SpecKind::Cut
        && facing(spec, u) == Some(Facing::Header)
        && u.size[1] * 1000.0 < spec.asmrep.block.width - 1e-3
}

/// Moves a head joint of a course above the base to 5 mm from the nearest joint of the course
/// below on the same face, lengthening one of its units and shortening the other.
pub fn straight_joint(spec: &mut TaskSpec, pick: usize) -> bool {
    let courses = spec.courses.len() as u32;
    let candidates: Vec<(u32, usize, usize)> = (1..courses)
        .flat_map(|c| joints(spec, c).into_iter().map(move |(a, b)| (c, a, b)))
        .collect();
    let Some((c, a, b)) = nth(&candidates, pick) else {
        return false;
    };
    let centre =
        |spec: &TaskSpec, (a, b): (usize, usize)| (x_of(&spec.units[a])[1] + x_of(&spec.units[b])[0]) / 2.0;
    let here = centre(spec, (a, b));
    // On the same face, in a row under this one: a 1½-brick wall's rows differ from course to
    // course, and a joint in the core is not a straight joint on a face.
    let thickness = spec.wall.thickness;
    let y = |i: usize| [spec.units[i].local.y_min, spec.units[i].local.y_max];
    let faces = |i: usize| [y(i)[0] <= 1e-9, y(i)[1] >= thickness - 1e-9];
    let under = |i: usize| {
        let (ya, yi) = (y(a), y(i));
        let shared = faces(a).iter().zip(faces(i)).any(|(&p, q)| p && q);
        ya[0] < yi[1] - 1e-9 && yi[0] < ya[1] - 1e-9 && shared
    };
    let below = joints(spec, c - 1)
        .into_iter()
        .filter(|&(left, _)| under(left))
        .map(|j| centre(spec, j))
        .min_by(|p, q| (p - here).abs().total_cmp(&(q - here).abs()));
    let Some(below) = below else { return false };
    let dx = below + 5.0 - here;
    let (xa, xb) = (x_of(&spec.units[a]), x_of(&spec.units[b]));
    if xa[1] + dx <= xa[0] || xb[0] + dx >= xb[1] {
        return false;
    }
    set_x(spec, a, [xa[0], xa[1] + dx]);
    set_x(spec, b, [xb[0] + dx, xb[1]]);
    true
}

/// Removes the unit just left of a jamb and declares its place (with the joint before it) a
/// `jamb` gap: a hole wider than J_range's maximum.
pub fn hole_at_jamb(spec: &mut TaskSpec, pick: usize) -> bool {
    let max = spec.asmrep.layout.edge.joint_range.max + 1e-3;
    let mut candidates = Vec::new();
    for c in 0..spec.courses.len() as u32 {
        for (left, unit) in joints(spec, c) {
            let x = x_of(&spec.units[unit]);
            let jamb = spec.wall.openings.iter().find(|o| {
                let gap = o.x_min * 1000.0 - x[1];
                (-1e-3..=max).contains(&gap)
                    && o.z_min <= spec.units[unit].local.z_min
                    && o.z_max >= spec.units[unit].local.z_max
            });
            if let Some(o) = jamb {
                candidates.push((c, left, unit, o.x_min));
            }
        }
    }
    let Some((c, left, unit, jamb)) = nth(&candidates, pick) else {
        return false;
    };
    let x_min = spec.units[left].local.x_max;
    let (from, to) = (x_min, jamb);
    spec.gaps
        .retain(|g| g.course != c || g.x_max <= from || g.x_min >= to);
    spec.gaps.push(SpecGap {
        course: c,
        kind: SpecGapKind::Jamb,
        x_min: from,
        x_max: to,
    });
    remove_unit(spec, unit);
    true
}

/// Raises one course (and its units) so that the bed joint under it is wider than the range.
pub fn wide_bed_joint(spec: &mut TaskSpec, pick: usize) -> bool {
    let rules = MasonryRules::new(&spec.asmrep);
    let courses = spec.courses.len();
    if courses < 2 {
        return false;
    }
    let c = 1 + pick % (courses - 1);
    let joint = (spec.courses[c].z_min - spec.courses[c - 1].z_max) * 1000.0;
    let dz = rules.bed_joints.max - joint + 1.0;
    spec.courses[c].z_min += dz / 1000.0;
    spec.courses[c].z_max += dz / 1000.0;
    for i in 0..spec.units.len() {
        if spec.units[i].course as usize == c {
            lift(spec, i, dz);
        }
    }
    true
}

/// Raises the sill of an opening so that the gap under it is wider than the bed-joint range's
/// maximum and the tolerance.
pub fn gap_under_sill(spec: &mut TaskSpec, pick: usize) -> bool {
    let rules = MasonryRules::new(&spec.asmrep);
    let sills: Vec<usize> = (0..spec.wall.openings.len())
        .filter(|&k| spec.wall.openings[k].z_min * 1000.0 > rules.tolerance)
        .collect();
    let Some(k) = nth(&sills, pick) else {
        return false;
    };
    let o = &spec.wall.openings[k];
    let sill = o.z_min * 1000.0;
    let top = spec
        .courses
        .iter()
        .map(|c| c.z_max * 1000.0)
        .filter(|&z| z <= sill + rules.tolerance)
        .fold(0.0, f64::max);
    let raised = top + rules.bed_joints.max + rules.tolerance + 1.0;
    if raised >= o.z_max * 1000.0 {
        return false;
    }
    spec.wall.openings[k].z_min = raised / 1000.0;
    true
}

/// Raises the wall's top so that the space over the top course is wider than the range.
pub fn gap_at_top(spec: &mut TaskSpec, _pick: usize) -> bool {
    let rules = MasonryRules::new(&spec.asmrep);
    let top = spec.courses.last().map_or(0.0, |c| c.z_max);
    spec.wall.height = top + (rules.bed_joints.max + rules.tolerance + 1.0) / 1000.0;
    true
}

/// Removes a lintel.
pub fn missing_lintel(spec: &mut TaskSpec, pick: usize) -> bool {
    let lintels: Vec<usize> = (0..spec.units.len())
        .filter(|&i| spec.units[i].kind == SpecKind::Lintel)
        .collect();
    let Some(i) = nth(&lintels, pick) else {
        return false;
    };
    remove_unit(spec, i);
    true
}

/// Shortens a lintel at one end to half the bearing past its jamb.
pub fn short_bearing(spec: &mut TaskSpec, pick: usize) -> bool {
    let rules = MasonryRules::new(&spec.asmrep);
    let lintels: Vec<usize> = (0..spec.units.len())
        .filter(|&i| spec.units[i].kind == SpecKind::Lintel)
        .collect();
    let Some(i) = nth(&lintels, pick) else {
        return false;
    };
    let jamb = spec
        .wall
        .openings
        .iter()
        .filter(|o| spec.units[i].openings.contains(&o.id))
        .map(|o| o.x_min * 1000.0)
        .fold(f64::INFINITY, f64::min);
    if !jamb.is_finite() {
        return false;
    }
    let x = x_of(&spec.units[i]);
    set_x(spec, i, [jamb - rules.bearing / 2.0, x[1]]);
    true
}

/// Removes what carries the larger part of a unit above the base, when what is left under it
/// carries less than half of it.
pub fn undermined_unit(spec: &mut TaskSpec, pick: usize) -> bool {
    let ids: std::collections::HashMap<&str, usize> = spec
        .units
        .iter()
        .enumerate()
        .map(|(i, u)| (u.id.as_str(), i))
        .collect();
    let mut candidates = Vec::new();
    for u in spec.units.iter() {
        if u.course == 0 || u.kind == SpecKind::Lintel {
            continue;
        }
        let x = x_of(u);
        let carried: Vec<(f64, usize)> = u
            .supports
            .iter()
            .filter_map(|s| ids.get(s.as_str()).copied())
            .map(|j| {
                let xj = x_of(&spec.units[j]);
                (xj[1].min(x[1]) - xj[0].max(x[0]), j)
            })
            .collect();
        // Over a lintel, the lintel's checks answer first.
        if carried
            .iter()
            .any(|&(_, j)| spec.units[j].kind == SpecKind::Lintel)
        {
            continue;
        }
        let total: f64 = carried.iter().map(|c| c.0).sum();
        if let Some(&(most, j)) = carried.iter().max_by(|a, b| a.0.total_cmp(&b.0)) {
            if total - most < (x[1] - x[0]) / 2.0 - 1.0 {
                candidates.push(j);
            }
        }
    }
    let Some(j) = nth(&candidates, pick) else {
        return false;
    };
    remove_unit(spec, j);
    true
}

/// Removes the back leaf of a course of two leaves, whole: each row that is left is laid end to
/// end, so only the wall's thickness shows what is missing.
pub fn leaf_missing(spec: &mut TaskSpec, pick: usize) -> bool {
    let thickness = spec.wall.thickness;
    let back = |u: &SpecUnit| {
        u.kind != SpecKind::Lintel && (u.local.y_max - thickness).abs() <= 1e-6 && u.local.y_min > 1e-6
    };
    let courses: Vec<u32> = (0..spec.courses.len() as u32)
        .filter(|&c| {
            let units = course_units(spec, c);
            !units.is_empty()
                && units
                    .iter()
                    .all(|&i| back(&spec.units[i]) || spec.units[i].local.y_min <= 1e-6)
                && units.iter().any(|&i| back(&spec.units[i]))
                && units.iter().all(|&i| spec.units[i].kind != SpecKind::Lintel)
        })
        .collect();
    let Some(c) = nth(&courses, pick) else {
        return false;
    };
    // Last to first, so that the indices still to remove stay valid.
    for i in course_units(spec, c).into_iter().rev() {
        if back(&spec.units[i]) {
            remove_unit(spec, i);
        }
    }
    true
}

/// Removes a closer of a header course and closes the course up: the headers between it and the
/// next closer slide into its place, and that closer grows by as much, to a whole header. The
/// course is whole again but its joints fall on those of the stretcher courses: what the closer
/// was for.
pub fn missing_closer(spec: &mut TaskSpec, pick: usize) -> bool {
    let max = spec.asmrep.layout.edge.joint_range.max + 1e-3;
    let mut candidates = Vec::new();
    for c in 0..spec.courses.len() as u32 {
        // Row by row: a 1½-brick wall's header row lies beside a leaf.
        let mut seen = vec![false; spec.units.len()];
        for of in course_units(spec, c) {
            if seen[of] {
                continue;
            }
            let units = row_units(spec, c, of);
            for &i in &units {
                seen[i] = true;
            }
            let closers: Vec<usize> = (0..units.len())
                .filter(|&k| is_closer(spec, &spec.units[units[k]]))
                .collect();
            for w in closers.windows(2) {
                // Headers end to end between them, no stopped end in between.
                let run = &units[w[0]..=w[1]];
                let closed = run
                    .windows(2)
                    .all(|p| x_of(&spec.units[p[1]])[0] - x_of(&spec.units[p[0]])[1] <= max);
                if closed && w[1] > w[0] + 1 {
                    candidates.push((c, of, w[0], w[1], true));
                    candidates.push((c, of, w[0], w[1], false));
                }
            }
        }
    }
    let Some((c, of, from, to, first_goes)) = nth(&candidates, pick) else {
        return false;
    };
    let run = &row_units(spec, c, of)[from..=to];
    let (gone, kept) = if first_goes {
        (run[0], run[run.len() - 1])
    } else {
        (run[run.len() - 1], run[0])
    };
    let between = &run[1..run.len() - 1];
    // The closer and its joint, toward the kept closer.
    let (xg, xk) = (x_of(&spec.units[gone]), x_of(&spec.units[kept]));
    let d = if first_goes {
        x_of(&spec.units[between[0]])[0] - xg[0]
    } else {
        xg[1] - x_of(&spec.units[between[between.len() - 1]])[1]
    };
    let shift = if first_goes { -d } else { d };
    for &i in between {
        let x = x_of(&spec.units[i]);
        set_x(spec, i, [x[0] + shift, x[1] + shift]);
    }
    let grown = if first_goes {
        [xk[0] - d, xk[1]]
    } else {
        [xk[0], xk[1] + d]
    };
    set_x(spec, kept, grown);
    remove_unit(spec, gone);
    resupport(spec, c);
    true
}

/// Replaces a header course's headers by two leaves of stretchers laid as in the stretcher
/// course below (the same x pieces, lifted): the collar joint runs on through it.
pub fn header_course_removed(spec: &mut TaskSpec, pick: usize) -> bool {
    let cut_by_opening = |spec: &TaskSpec, c: usize| {
        let z = [spec.courses[c].z_min, spec.courses[c].z_max];
        spec.wall
            .openings
            .iter()
            .any(|o| o.z_max > z[0] && o.z_min < z[1])
    };
    let gaps = |spec: &TaskSpec, c: usize| -> Vec<(f64, f64)> {
        let mut g: Vec<(f64, f64)> = spec
            .gaps
            .iter()
            .filter(|g| g.course as usize == c)
            .map(|g| (g.x_min, g.x_max))
            .collect();
        g.sort_by(|a, b| a.0.total_cmp(&b.0));
        g
    };
    let height = |spec: &TaskSpec, c: usize| spec.courses[c].z_max - spec.courses[c].z_min;
    let candidates: Vec<usize> = (1..spec.courses.len())
        .filter(|&c| {
            let (here, below) = (course_units(spec, c as u32), course_units(spec, c as u32 - 1));
            let all = |units: &[usize], f: Facing| {
                !units.is_empty()
                    && units.iter().all(|&i| {
                        spec.units[i].kind != SpecKind::Lintel && facing(spec, &spec.units[i]) == Some(f)
                    })
            };
            let leaves = below.iter().any(|&i| spec.units[i].local.y_min > 1e-6);
            all(&here, Facing::Header)
                && all(&below, Facing::Stretcher)
                && leaves
                && !cut_by_opening(spec, c)
                && !cut_by_opening(spec, c - 1)
                && gaps(spec, c) == gaps(spec, c - 1)
                && (height(spec, c) - height(spec, c - 1)).abs() < 1e-6
        })
        .collect();
    let Some(c) = nth(&candidates, pick) else {
        return false;
    };
    let headers = course_units(spec, c as u32);
    let mut step = step_of(spec, &spec.units[headers[0]].id);
    let mut removed: Vec<usize> = headers;
    removed.sort_unstable_by(|a, b| b.cmp(a));
    for i in removed {
        let id = spec.units[i].id.clone();
        step = step.min(step_of(spec, &id));
        remove_unit(spec, i);
    }
    let dz = (spec.courses[c].z_min - spec.courses[c - 1].z_min) * 1000.0;
    for (n, j) in course_units(spec, c as u32 - 1).into_iter().enumerate() {
        let mut unit = spec.units[j].clone();
        unit.course = c as u32;
        unit.id = fresh_id(spec, c as u32);
        let i = add_unit(spec, unit, step + n);
        lift(spec, i, dz);
    }
    resupport(spec, c as u32);
    true
}

/// Splits a whole stretcher of a back leaf (away from the front face, at the back face) in two
/// cuts, their joint 5 mm (or 20 mm) from a back-face head joint of the course below: a straight
/// joint the front face does not show.
pub fn back_face_straight_joint(spec: &mut TaskSpec, pick: usize) -> bool {
    let thickness = spec.wall.thickness * 1000.0;
    let (joint, min_cut) = (spec.asmrep.pattern.head_joint, spec.asmrep.layout.edge.min_cut);
    let max = spec.asmrep.layout.edge.joint_range.max + 1e-3;
    let at_back = |u: &SpecUnit| (u.local.y_max * 1000.0 - thickness).abs() <= 1e-3;
    let mut candidates = Vec::new();
    for c in 1..spec.courses.len() as u32 {
        let back_below: Vec<usize> = course_units(spec, c - 1)
            .into_iter()
            .filter(|&i| at_back(&spec.units[i]))
            .collect();
        let below_joints: Vec<f64> = back_below
            .windows(2)
            .map(|w| (x_of(&spec.units[w[0]])[1], x_of(&spec.units[w[1]])[0]))
            .filter(|(a, b)| b - a <= max)
            .map(|(a, b)| (a + b) / 2.0)
            .collect();
        for a in course_units(spec, c) {
            let u = &spec.units[a];
            let back_leaf = at_back(u) && u.local.y_min > 1e-6 && u.kind == SpecKind::Whole;
            if !back_leaf || facing(spec, u) != Some(Facing::Stretcher) {
                continue;
            }
            let x = x_of(u);
            // 20 mm where 5 would leave a cut shorter than min_cut (a 1½-brick wall's back
            // stretchers lie a quarter brick off the headers below): still within the overlap.
            for &below in &below_joints {
                for t in [below + 5.0, below + 20.0] {
                    if t - joint / 2.0 - x[0] >= min_cut && x[1] - t - joint / 2.0 >= min_cut {
                        candidates.push((a, t));
                    }
                }
            }
        }
    }
    let Some((a, t)) = nth(&candidates, pick) else {
        return false;
    };
    let x = x_of(&spec.units[a]);
    let c = spec.units[a].course;
    let mut second = spec.units[a].clone();
    second.id = fresh_id(spec, c);
    let step = step_of(spec, &spec.units[a].id) + 1;
    let b = add_unit(spec, second, step);
    set_x(spec, a, [x[0], t - joint / 2.0]);
    set_x(spec, b, [t + joint / 2.0, x[1]]);
    resupport(spec, c);
    true
}
