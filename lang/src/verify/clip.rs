//! A clipped top (a gable, a sloped top), checked from the spec's own `wall.clips` and
//! `cut_planes`: nothing laid beyond a clip (E0636); a raked unit's planes are the wall's clips
//! and really cross its box (E0637); a `rake` gap is a unit's stretch the slope crosses or one
//! left over such a gap (E0611); the face beyond the clips counts as the wall's end, not a hole;
//! and units bear on the parts of beds and tops the clips keep.

use super::{local_box, mm, Band, Report, TOL};
use crate::codes::Code;
use crate::compile::Cut;
use crate::format_length::{figure_in_message, in_message};
use crate::spec::{SpecGap, SpecGapKind, SpecKind, SpecPlane, SpecUnit, TaskSpec};

/// A plane in the wall frame (mm): what lies where (p − point) · normal > 0 is beyond it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Plane {
    point: [f64; 3],
    normal: [f64; 3],
}

impl Plane {
    fn beyond(&self, p: [f64; 3]) -> f64 {
        (0..3).map(|k| (p[k] - self.point[k]) * self.normal[k]).sum()
    }

    /// The least and the most the corners of the box `x` × `y` × `z` lie beyond it.
    fn reach(&self, x: [f64; 2], y: [f64; 2], z: [f64; 2]) -> (f64, f64) {
        let mut range = (f64::MAX, f64::MIN);
        for i in 0..8 {
            let pick = |bit: usize, v: [f64; 2]| v[usize::from(i & bit != 0)];
            let b = self.beyond([pick(1, x), pick(2, y), pick(4, z)]);
            range = (range.0.min(b), range.1.max(b));
        }
        range
    }

    /// The same plane as `other`: normals within a direction's rounding, points on each other.
    fn same(&self, other: &Plane) -> bool {
        (0..3).all(|k| (self.normal[k] - other.normal[k]).abs() <= 1e-6)
            && self.beyond(other.point).abs() <= TOL
    }
}

/// A spec plane (world, m) in the wall frame (mm).
fn local(spec: &TaskSpec, p: &SpecPlane) -> Plane {
    let c = spec.wall.local_plane(p);
    Plane {
        point: c.point,
        normal: c.normal,
    }
}

/// The wall's clips in its frame.
pub(super) fn clips(spec: &TaskSpec) -> Vec<Plane> {
    spec.wall.clips.iter().map(|p| local(spec, p)).collect()
}

/// Where across the wall units are laid at all (a unit narrower than the wall is one leaf):
/// what an empty course would have held, for [`beyond_top`].
pub(super) fn laid_across(spec: &TaskSpec) -> [f64; 2] {
    spec.units.iter().fold([mm(spec.wall.thickness), 0.0], |y, u| {
        let b = local_box(u);
        [y[0].min(b.y[0]), y[1].max(b.y[1])]
    })
}

/// The highest point of the wall's face under its clips (its height without any), mm: the
/// corners of the face and where each clip's line meets the others' and the face's sides, the
/// highest of those no clip cuts away.
pub(super) fn apex(spec: &TaskSpec, clips: &[Plane]) -> f64 {
    let (length, height) = (mm(spec.wall.length), mm(spec.wall.height));
    if clips.is_empty() {
        return height;
    }
    // Each clip and side as a line a x + b z = c in the elevation, at the face it keeps most of.
    let thickness = mm(spec.wall.thickness);
    let mut lines: Vec<[f64; 3]> = vec![
        [1.0, 0.0, 0.0],
        [1.0, 0.0, length],
        [0.0, 1.0, 0.0],
        [0.0, 1.0, height],
    ];
    let face = |c: &Plane| if c.normal[1] > 0.0 { 0.0 } else { thickness };
    for c in clips {
        let [nx, ny, nz] = c.normal;
        lines.push([
            nx,
            nz,
            nx * c.point[0] + nz * c.point[2] - ny * (face(c) - c.point[1]),
        ]);
    }
    let inside = |x: f64, z: f64| {
        (-TOL..=length + TOL).contains(&x)
            && (-TOL..=height + TOL).contains(&z)
            && clips.iter().all(|c| c.beyond([x, face(c), z]) <= TOL)
    };
    let mut top: f64 = 0.0;
    for (i, a) in lines.iter().enumerate() {
        for b in &lines[i + 1..] {
            let det = a[0] * b[1] - a[1] * b[0];
            if det.abs() < 1e-12 {
                continue;
            }
            let (x, z) = (
                (a[2] * b[1] - a[1] * b[2]) / det,
                (a[0] * b[2] - a[2] * b[0]) / det,
            );
            if inside(x, z) {
                top = top.max(z);
            }
        }
    }
    top
}

/// The part of `x` every clip keeps along the edges at height `z` on both faces `y`.
pub(super) fn kept_x(clips: &[Plane], x: [f64; 2], y: [f64; 2], z: f64) -> [f64; 2] {
    let (mut lo, mut hi) = (x[0], x[1]);
    for c in clips {
        for y in y {
            // Along x the plane's value is affine: where it is 0 is where the edge leaves it.
            let at = |x: f64| c.beyond([x, y, z]);
            let (b0, b1) = (at(lo), at(hi));
            if b0 > 0.0 && b1 > 0.0 {
                return [lo, lo];
            }
            if b0 > 0.0 {
                lo += (hi - lo) * b0 / (b0 - b1);
            } else if b1 > 0.0 {
                hi -= (hi - lo) * b1 / (b1 - b0);
            }
        }
    }
    [lo, hi]
}

/// Whether the stretch `x` of a course row (its `y`, its band `z`) is wholly beyond the clips:
/// each point of it beyond one of them at every height and face of the row. `inner` says which
/// of its ends meet a unit or a gap, whose joint (up to `joint_max`) is not beyond them.
pub(super) fn beyond_top(
    (clips, laid): (&[Plane], [f64; 2]),
    x: [f64; 2],
    y: [f64; 2],
    z: [f64; 2],
    inner: [bool; 2],
    joint_max: f64,
) -> bool {
    let y = if laid[0] < laid[1] {
        [y[0].max(laid[0]), y[1].min(laid[1])]
    } else {
        y
    };
    let x = [
        x[0] + if inner[0] { joint_max } else { 0.0 },
        x[1] - if inner[1] { joint_max } else { 0.0 },
    ];
    if clips.is_empty() || x[1] < x[0] - TOL {
        return false;
    }
    // Each clip is beyond the whole column at x on one side of a point along the wall: the
    // stretch is covered by those from the left and those from the right.
    let (mut left_to, mut right_from) = (f64::MIN, f64::MAX);
    for c in clips {
        let (low_at_0, _) = c.reach([0.0, 0.0], y, z);
        let nx = c.normal[0];
        if nx.abs() < 1e-12 {
            if low_at_0 >= -TOL {
                return true;
            }
            continue;
        }
        // low(x) = low_at_0 + nx x ≥ −TOL.
        let edge = (-TOL - low_at_0) / nx;
        if nx > 0.0 {
            right_from = right_from.min(edge);
        } else {
            left_to = left_to.max(edge);
        }
    }
    x[1] <= left_to + TOL || x[0] >= right_from - TOL || right_from <= left_to + TOL
}

/// Every unit under the clips, a raked unit cut to clips of the wall that cross it.
pub(super) fn units_under(spec: &TaskSpec, clips: &[Plane], r: &mut Report) {
    for u in &spec.units {
        let b = local_box(u);
        let planes: Vec<Plane> = u.cut_planes.iter().map(|p| local(spec, p)).collect();
        // A lintel cut to a slope stays a lintel.
        let raked = u.cut == Some(Cut::Rake) || u.kind == SpecKind::Lintel;
        let problem = match (raked, planes.is_empty()) {
            (true, true) if u.kind != SpecKind::Lintel => Some("is cut `rake` but lists no cut_planes"),
            (false, false) => Some("lists cut_planes but is not cut `rake`"),
            _ => None,
        };
        if let Some(problem) = problem {
            r.fail(Code::E0637, format_args!("unit {} {problem}", u.id));
        }
        for p in &planes {
            let (low, high) = p.reach(b.x, b.y, b.z);
            if !clips.iter().any(|c| c.same(p)) {
                r.fail(
                    Code::E0637,
                    format_args!("unit {}: a cut plane is not one of the wall's clips", u.id),
                );
            } else if low > -TOL || high < TOL {
                r.fail(
                    Code::E0637,
                    format_args!(
                        "unit {}: a cut plane does not cross its box, so cuts nothing of it",
                        u.id
                    ),
                );
            }
        }
        let over = clips
            .iter()
            .filter(|c| !planes.iter().any(|p| p.same(c)))
            .map(|c| c.reach(b.x, b.y, b.z).1)
            .fold(f64::MIN, f64::max);
        if over > TOL {
            r.fail(
                Code::E0636,
                format_args!(
                    "unit {} (x = {} .. {} mm, z = {} .. {} mm) reaches {} beyond the wall's clipped top, and is not cut to it",
                    u.id,
                    figure_in_message(b.x[0]),
                    figure_in_message(b.x[1]),
                    figure_in_message(b.z[0]),
                    figure_in_message(b.z[1]),
                    in_message(over)
                ),
            );
        }
    }
}

/// Each `rake` gap is the stretch of a unit the slope crosses, or lies over such a gap or a
/// raked unit (what would carry it is left out, or keeps too little of its top).
pub(super) fn rake_gaps(
    spec: &TaskSpec,
    clips: &[Plane],
    bands: &[Band],
    gaps: &[Vec<&SpecGap>],
    r: &mut Report,
) {
    let thickness = mm(spec.wall.thickness);
    let mut allowed: Vec<Vec<[f64; 2]>> = Vec::with_capacity(gaps.len());
    for (k, course) in gaps.iter().enumerate() {
        let mut here = Vec::new();
        for g in course.iter().filter(|g| g.kind == SpecGapKind::Rake) {
            let x = [mm(g.x_min), mm(g.x_max)];
            let crossed = clips
                .iter()
                .any(|c| c.reach(x, [0.0, thickness], bands[k].z).1 > TOL);
            let over_one = k > 0
                && (allowed[k - 1].iter().any(|b| super::overlap(*b, x) > TOL)
                    || spec.units.iter().any(|u| {
                        u.course as usize + 1 == k
                            && !u.cut_planes.is_empty()
                            && super::overlap(local_box(u).x, x) > TOL
                    }));
            if crossed || over_one {
                here.push(x);
            } else {
                r.fail(
                    Code::E0611,
                    format_args!(
                        "course {k}: the rake gap at x = {} .. {} mm is not under the wall's clipped top, nor over a rake gap or a raked unit",
                        figure_in_message(x[0]),
                        figure_in_message(x[1])
                    ),
                );
            }
        }
        allowed.push(here);
    }
}

/// The parts of a unit's bed and top the clips keep, along the wall.
pub(super) fn kept_bed_and_top(clips: &[Plane], u: &SpecUnit) -> ([f64; 2], [f64; 2]) {
    let b = local_box(u);
    (kept_x(clips, b.x, b.y, b.z[0]), kept_x(clips, b.x, b.y, b.z[1]))
}
