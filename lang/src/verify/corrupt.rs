//! Ways to corrupt a task spec that the masonry checks must reject, for the verifier's tests:
//! each takes a spec and `pick` (which of the places it could corrupt, modulo their count) and
//! says whether it found a place. The spec stays consistent where it can (poses follow boxes,
//! removed units leave `supports` and `sequence`), so that the masonry check is what fails.
//!
//! [`CORRUPTIONS`] lists them with the code each must be rejected with; a property test runs
//! them on any spec that verifies.

use super::masonry::MasonryRules;
use crate::codes::Code;
use crate::spec::{SpecGap, SpecGapKind, SpecKind, SpecUnit, TaskSpec};

/// One way to corrupt a spec.
pub struct Corruption {
    pub name: &'static str,
    /// What [`super::verify`] must report for the corrupted spec.
    pub expected: Code,
    /// Corrupts the spec at the `pick`-th place it can; `false` if it has none.
    pub apply: fn(&mut TaskSpec, usize) -> bool,
}

pub const CORRUPTIONS: &[Corruption] = &[
    Corruption {
        name: "a straight joint",
        expected: Code::E0619,
        apply: straight_joint,
    },
    Corruption {
        name: "a hole at a jamb",
        expected: Code::E0620,
        apply: hole_at_jamb,
    },
    Corruption {
        name: "a bed joint outside the range",
        expected: Code::E0621,
        apply: wide_bed_joint,
    },
    Corruption {
        name: "an open gap under a sill",
        expected: Code::E0622,
        apply: gap_under_sill,
    },
    Corruption {
        name: "a gap at the top",
        expected: Code::E0624,
        apply: gap_at_top,
    },
    Corruption {
        name: "a missing lintel",
        expected: Code::E0625,
        apply: missing_lintel,
    },
    Corruption {
        name: "a lintel with short bearing",
        expected: Code::E0626,
        apply: short_bearing,
    },
    Corruption {
        name: "a unit bearing on less than half its length",
        expected: Code::E0628,
        apply: undermined_unit,
    },
];

/// The `pick`-th of `candidates` (wrapping), if there is one.
fn nth<T: Copy>(candidates: &[T], pick: usize) -> Option<T> {
    (!candidates.is_empty()).then(|| candidates[pick % candidates.len()])
}

/// Sets unit `i`'s extent along the wall to `x` (mm), moving its size and position with it.
pub fn set_x(spec: &mut TaskSpec, i: usize, x: [f64; 2]) {
    let axis = spec.wall.x_axis;
    let u = &mut spec.units[i];
    let (old_centre, new_centre) = ((u.local.x_min + u.local.x_max) / 2.0, (x[0] + x[1]) / 2000.0);
    u.local.x_min = x[0] / 1000.0;
    u.local.x_max = x[1] / 1000.0;
    u.size[0] = (x[1] - x[0]) / 1000.0;
    for (p, a) in u.position.iter_mut().zip(axis) {
        *p += a * (new_centre - old_centre);
    }
    if u.kind == SpecKind::Whole && (u.size[0] * 1000.0 - spec.asmrep.block.length).abs() > 1e-3 {
        u.kind = SpecKind::Cut;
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

/// Pairs of units next to each other in a course: (left, right), a head joint between them.
fn joints(spec: &TaskSpec, c: u32) -> Vec<(usize, usize)> {
    let max = spec.asmrep.layout.edge.joint_range.max + 1e-3;
    let units = course_units(spec, c);
    units
        .windows(2)
        .filter(|w| x_of(&spec.units[w[1]])[0] - x_of(&spec.units[w[0]])[1] <= max)
        .map(|w| (w[0], w[1]))
        .collect()
}

/// Moves a head joint of a course above the base to 5 mm from the nearest joint of the course
/// below, lengthening one of its units and shortening the other.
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
    let below = joints(spec, c - 1)
        .into_iter()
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
