//! Units as boxes in the world, to compare units of different walls: what carries what across a
//! junction, and whether two walls' units collide. Millimetres.

use crate::spec::{SpecPlane, SpecUnit};

/// An oriented box: its centre, its three unit axes and its half sizes along them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WorldBox {
    pub centre: [f64; 3],
    pub axes: [[f64; 3]; 3],
    pub half: [f64; 3],
}

impl WorldBox {
    /// A spec's unit (metres, a quaternion), in mm.
    pub fn of_spec_unit(u: &SpecUnit) -> WorldBox {
        let [x, y, z, w] = u.orientation;
        let axes = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]].map(|e| rotate([x, y, z, w], e));
        WorldBox {
            centre: u.position.map(|c| c * 1000.0),
            axes,
            half: u.size.map(|s| s * 500.0),
        }
    }

    /// The box of `x × y × z` in a frame with `origin` and unit axes `axes`.
    pub fn of_local(
        origin: [f64; 3],
        axes: [[f64; 3]; 3],
        x: [f64; 2],
        y: [f64; 2],
        z: [f64; 2],
    ) -> WorldBox {
        let mid = [(x[0] + x[1]) / 2.0, (y[0] + y[1]) / 2.0, (z[0] + z[1]) / 2.0];
        let mut centre = origin;
        for (k, axis) in axes.iter().enumerate() {
            for (c, a) in centre.iter_mut().zip(axis) {
                *c += a * mid[k];
            }
        }
        WorldBox {
            centre,
            axes,
            half: [(x[1] - x[0]) / 2.0, (y[1] - y[0]) / 2.0, (z[1] - z[0]) / 2.0],
        }
    }

    /// The smallest world-axis box holding it: min x, y, z, then max.
    pub fn bounds(&self) -> [f64; 6] {
        let mut out = [0.0; 6];
        for k in 0..3 {
            let reach: f64 = (0..3).map(|a| (self.axes[a][k] * self.half[a]).abs()).sum();
            out[k] = self.centre[k] - reach;
            out[k + 3] = self.centre[k] + reach;
        }
        out
    }

    /// How far it reaches from its centre along the unit direction `d`.
    fn radius(&self, d: [f64; 3]) -> f64 {
        (0..3).map(|a| (dot(self.axes[a], d) * self.half[a]).abs()).sum()
    }

    /// Whether the two boxes, each shrunk by `shrink` on every face, share any volume: the
    /// separating-axis test over their face normals and the cross products of their edges.
    pub fn intersects(&self, other: &WorldBox, shrink: f64) -> bool {
        let (a, b) = (self.shrunk(shrink), other.shrunk(shrink));
        if a.half.iter().chain(&b.half).any(|&h| h <= 0.0) {
            return false;
        }
        let t = sub(b.centre, a.centre);
        let mut axes: Vec<[f64; 3]> = a.axes.iter().chain(&b.axes).copied().collect();
        for p in &a.axes {
            for q in &b.axes {
                let c = cross(*p, *q);
                let n = dot(c, c).sqrt();
                // Parallel edges: the face normals already hold the separating axis.
                if n > 1e-9 {
                    axes.push(c.map(|v| v / n));
                }
            }
        }
        axes.iter().all(|&d| dot(t, d).abs() < a.radius(d) + b.radius(d))
    }

    fn shrunk(&self, by: f64) -> WorldBox {
        WorldBox {
            half: self.half.map(|h| h - by),
            ..*self
        }
    }
}

/// A plane a unit is cut to (world, mm): it keeps where (p − point) · normal ≤ 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Cut {
    pub point: [f64; 3],
    pub normal: [f64; 3],
}

impl Cut {
    /// A spec's cut plane (metres).
    pub fn of_spec(plane: &SpecPlane) -> Cut {
        Cut {
            point: plane.point.map(|c| c * 1000.0),
            normal: plane.normal,
        }
    }
}

/// A convex solid as half-spaces n · p ≤ d (n of unit length).
struct Solid {
    planes: Vec<([f64; 3], f64)>,
    corners: Vec<[f64; 3]>,
}

impl Solid {
    fn of(b: &WorldBox, cuts: &[Cut]) -> Solid {
        let mut planes = Vec::with_capacity(6 + cuts.len());
        for (axis, half) in b.axes.iter().zip(b.half) {
            for n in [*axis, axis.map(|v| -v)] {
                planes.push((n, dot(n, b.centre) + half));
            }
        }
        for cut in cuts {
            let length = dot(cut.normal, cut.normal).sqrt();
            let n = cut.normal.map(|v| v / length);
            planes.push((n, dot(n, cut.point)));
        }
        // Its corners: where three planes meet, kept by all (a handful of planes: every triple).
        let mut corners = Vec::new();
        for i in 0..planes.len() {
            for j in i + 1..planes.len() {
                for k in j + 1..planes.len() {
                    let ((a, da), (b, db), (c, dc)) = (planes[i], planes[j], planes[k]);
                    let (bc, ca, ab) = (cross(b, c), cross(c, a), cross(a, b));
                    let det = dot(a, bc);
                    if det.abs() < 1e-9 {
                        continue;
                    }
                    let p = [0, 1, 2].map(|m| (da * bc[m] + db * ca[m] + dc * ab[m]) / det);
                    if planes.iter().all(|&(n, d)| dot(n, p) <= d + 1e-6) {
                        corners.push(p);
                    }
                }
            }
        }
        Solid { planes, corners }
    }

    fn extent(&self, d: [f64; 3]) -> (f64, f64) {
        self.corners.iter().fold((f64::MAX, f64::MIN), |(lo, hi), &p| {
            let s = dot(p, d);
            (lo.min(s), hi.max(s))
        })
    }

    /// The directions its edges may run in: along the lines where two of its planes meet.
    fn edges(&self) -> Vec<[f64; 3]> {
        let mut out = Vec::new();
        for (i, &(a, _)) in self.planes.iter().enumerate() {
            for &(b, _) in &self.planes[i + 1..] {
                if let Some(e) = normalised(cross(a, b)) {
                    out.push(e);
                }
            }
        }
        out
    }
}

impl WorldBox {
    /// Whether the box cut to `cuts` and `other` cut to `other_cuts` share volume, reaching
    /// into each other by more than `tolerance`: the separating-axis test of two convex solids
    /// (the face normals of both, and the cross products of their edges). Without cuts it is
    /// [`WorldBox::intersects`] with each box shrunk by half the tolerance.
    pub fn intersects_cut(&self, cuts: &[Cut], other: &WorldBox, other_cuts: &[Cut], tolerance: f64) -> bool {
        if cuts.is_empty() && other_cuts.is_empty() {
            return self.intersects(other, tolerance / 2.0);
        }
        let (a, b) = (Solid::of(self, cuts), Solid::of(other, other_cuts));
        if a.corners.is_empty() || b.corners.is_empty() {
            return false;
        }
        let overlap = |d: [f64; 3]| {
            let ((a0, a1), (b0, b1)) = (a.extent(d), b.extent(d));
            a1.min(b1) - a0.max(b0) > tolerance
        };
        let normals = a.planes.iter().chain(&b.planes).map(|&(n, _)| n);
        if !normals.into_iter().all(overlap) {
            return false;
        }
        let edges_b = b.edges();
        a.edges()
            .iter()
            .flat_map(|&p| edges_b.iter().filter_map(move |&q| normalised(cross(p, q))))
            .all(overlap)
    }
}

fn normalised(v: [f64; 3]) -> Option<[f64; 3]> {
    let n = dot(v, v).sqrt();
    (n > 1e-9).then(|| v.map(|c| c / n))
}

/// `v` rotated by the unit quaternion `q` = (x, y, z, w).
fn rotate(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
    let u = [q[0], q[1], q[2]];
    let w = q[3];
    let uv = cross(u, v);
    let uuv = cross(u, uv);
    [0, 1, 2].map(|k| v[k] + 2.0 * (w * uv[k] + uuv[k]))
}

fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    const AXES: [[f64; 3]; 3] = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]];

    #[test]
    fn boxes_touching_at_a_face_do_not_intersect_and_overlapping_ones_do() {
        let a = WorldBox::of_local([0.0; 3], AXES, [0.0, 240.0], [0.0, 115.0], [0.0, 71.0]);
        let touching = WorldBox::of_local([240.0, 0.0, 0.0], AXES, [0.0, 240.0], [0.0, 115.0], [0.0, 71.0]);
        let into = WorldBox::of_local([239.0, 0.0, 0.0], AXES, [0.0, 240.0], [0.0, 115.0], [0.0, 71.0]);
        assert!(!a.intersects(&touching, 0.5));
        assert!(
            !a.intersects(&into, 0.5),
            "1 mm into it is within twice the shrink"
        );
        let deeper = WorldBox::of_local([230.0, 0.0, 0.0], AXES, [0.0, 240.0], [0.0, 115.0], [0.0, 71.0]);
        assert!(a.intersects(&deeper, 0.5));
    }

    #[test]
    fn a_box_turned_45_degrees_is_separated_along_its_own_axis() {
        let (s, c) = std::f64::consts::FRAC_PI_4.sin_cos();
        let turned = [[c, s, 0.0], [-s, c, 0.0], [0.0, 0.0, 1.0]];
        let a = WorldBox::of_local([0.0; 3], AXES, [0.0, 100.0], [0.0, 100.0], [0.0, 100.0]);
        // Its corner points at a's corner (100, 100) from 5 mm beyond it along the diagonal.
        let corner = 100.0 + 5.0 / 2f64.sqrt();
        let b = WorldBox::of_local(
            [corner, corner, 0.0],
            turned,
            [0.0, 50.0],
            [-25.0, 25.0],
            [0.0, 100.0],
        );
        let b = WorldBox {
            centre: [corner + 25.0 * c, corner + 25.0 * s, 50.0],
            ..b
        };
        // The world axes do not separate their bounding boxes' overlap; b's own axis does.
        assert!(!a.intersects(&b, 0.0));
        let pushed = WorldBox {
            centre: [b.centre[0] - 10.0, b.centre[1] - 10.0, 50.0],
            ..b
        };
        assert!(a.intersects(&pushed, 0.0));
    }

    #[test]
    fn boxes_cut_apart_do_not_intersect_and_the_cut_is_what_separates_them() {
        let a = WorldBox::of_local([0.0; 3], AXES, [0.0, 240.0], [0.0, 115.0], [0.0, 71.0]);
        let b = WorldBox::of_local([200.0, 0.0, 0.0], AXES, [0.0, 240.0], [0.0, 115.0], [0.0, 71.0]);
        // A diagonal across both: a keeps what is left of it, b what is right of it, 1 mm apart.
        let n = [0.6, 0.8, 0.0];
        let (on_a, on_b) = ([220.0, 0.0, 0.0], [220.0 + 0.6, 0.8, 0.0]);
        let cut_a = [Cut {
            point: on_a,
            normal: n,
        }];
        let cut_b = [Cut {
            point: on_b,
            normal: n.map(|v| -v),
        }];
        assert!(a.intersects_cut(&[], &b, &[], 0.1));
        assert!(a.intersects_cut(&cut_a, &b, &[], 0.1));
        assert!(!a.intersects_cut(&cut_a, &b, &cut_b, 0.1));
        // The same cut on b's side of a's: they share the 1 mm strip and more.
        let deeper = [Cut {
            point: [210.0, 0.0, 0.0],
            normal: n.map(|v| -v),
        }];
        assert!(a.intersects_cut(&cut_a, &b, &deeper, 0.1));
        // Cut away whole: nothing to intersect.
        let gone = [Cut {
            point: [-1.0, 0.0, 0.0],
            normal: [1.0, 0.0, 0.0],
        }];
        assert!(!a.intersects_cut(&gone, &b, &[], 0.1));
    }
}
