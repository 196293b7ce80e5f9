//! Step 1, framing: the wall-local frame of the ElemRep's wall as a rigid transform.
//!
//! Wall-local coordinates: origin at the start of the wall's axis, x along it, y across the
//! thickness, z up (the frame of [`crate::elem::Wall`]). The ElemRep already gives openings and
//! the reference face in this frame; what framing adds is the validated, orthonormal transform
//! that lifts unit boxes back to world poses.

use crate::codes::Code;
use crate::diagnostic::Diagnostic;
use crate::elem::Wall;
use nalgebra::{Isometry3, Point3, Rotation3, Translation3, UnitQuaternion, Vector3};

/// Axes whose lengths or mutual dot products are further than this from 1 and 0 are refused
/// rather than silently repaired: IFC writers round direction ratios to about 6 digits, so
/// 1e-4 accepts every real file and rejects axes that are wrong.
const AXIS_TOLERANCE: f64 = 1e-4;

/// The wall → world transform.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WallFrame {
    pub to_world: Isometry3<f64>,
}

impl WallFrame {
    /// Validates the wall's axes (unit length, orthogonal, right-handed) and re-orthonormalises
    /// them (x kept, z made orthogonal to it, y = z × x) so that every pose is exactly rigid.
    pub fn new(wall: &Wall) -> Result<WallFrame, Box<Diagnostic>> {
        let finite = |v: &[f64; 3]| v.iter().all(|c| c.is_finite());
        if ![&wall.origin, &wall.x_axis, &wall.y_axis, &wall.z_axis]
            .into_iter()
            .all(finite)
        {
            return Err(frame_error(wall, "its origin or an axis is not a finite number"));
        }
        let x = Vector3::from(wall.x_axis);
        let y = Vector3::from(wall.y_axis);
        let z = Vector3::from(wall.z_axis);
        for (name, v) in [("x", &x), ("y", &y), ("z", &z)] {
            if (v.norm() - 1.0).abs() > AXIS_TOLERANCE {
                return Err(frame_error(
                    wall,
                    &format!("its {name} axis has length {:.6}, not 1", v.norm()),
                ));
            }
        }
        for (name, a, b) in [("x and y", &x, &y), ("y and z", &y, &z), ("x and z", &x, &z)] {
            if a.dot(b).abs() > AXIS_TOLERANCE {
                return Err(frame_error(
                    wall,
                    &format!("its {name} axes are not perpendicular"),
                ));
            }
        }
        if x.cross(&y).dot(&z) < 0.0 {
            return Err(frame_error(wall, "its axes form a left-handed frame"));
        }
        let x = x.normalize();
        let z = (z - x * x.dot(&z)).normalize();
        let y = z.cross(&x);
        let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_basis_unchecked(&[x, y, z]));
        // q and −q are the same rotation; fixing the sign keeps the output deterministic.
        let rotation = if rotation.w < 0.0 {
            UnitQuaternion::new_unchecked(-rotation.into_inner())
        } else {
            rotation
        };
        Ok(WallFrame {
            to_world: Isometry3::from_parts(Translation3::from(Vector3::from(wall.origin)), rotation),
        })
    }

    /// A wall-local point (mm) in world coordinates (mm).
    pub fn point_to_world(&self, local: [f64; 3]) -> [f64; 3] {
        let p = self.to_world.transform_point(&Point3::from(local));
        [p.x, p.y, p.z]
    }

    /// A world point (mm) in wall-local coordinates (mm).
    pub fn point_to_local(&self, world: [f64; 3]) -> [f64; 3] {
        let p = self.to_world.inverse_transform_point(&Point3::from(world));
        [p.x, p.y, p.z]
    }

    /// The orientation of a unit laid along the wall, as (x, y, z, w).
    pub fn quaternion_xyzw(&self) -> [f64; 4] {
        let q = self.to_world.rotation;
        [q.i, q.j, q.k, q.w]
    }

    /// The (orthonormalised) wall axes in world coordinates.
    pub fn axes(&self) -> [[f64; 3]; 3] {
        let m = self.to_world.rotation.to_rotation_matrix();
        let column = |i: usize| [m[(0, i)], m[(1, i)], m[(2, i)]];
        [column(0), column(1), column(2)]
    }

    pub fn origin(&self) -> [f64; 3] {
        let t = self.to_world.translation.vector;
        [t.x, t.y, t.z]
    }
}

fn frame_error(wall: &Wall, problem: &str) -> Box<Diagnostic> {
    Box::new(
        Diagnostic::error(
            Code::E0501,
            None,
            format!("wall {} has no usable frame: {problem}", wall.id),
        )
        .with_hint("the wall's x, y and z axes must be unit vectors at right angles (y = z × x)"),
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn wall(x: [f64; 3], y: [f64; 3]) -> Wall {
        Wall {
            id: "w".into(),
            name: None,
            ifc_class: "IfcWall".into(),
            storey: None,
            origin: [10000.0, 5000.0, 3000.0],
            x_axis: x,
            y_axis: y,
            z_axis: [0.0, 0.0, 1.0],
            length: 6000.0,
            height: 3000.0,
            thickness: 115.0,
        }
    }

    #[test]
    fn the_paper_wall_rotated_30_degrees_maps_its_end_to_world() {
        let c = 0.75f64.sqrt();
        let frame = WallFrame::new(&wall([c, 0.5, 0.0], [-0.5, c, 0.0])).unwrap();
        let end = frame.point_to_world([6000.0, 0.0, 0.0]);
        let back = frame.point_to_local(end);
        assert!((back[0] - 6000.0).abs() < 1e-9 && back[1].abs() < 1e-9 && back[2].abs() < 1e-9);
        let expected = [10000.0 + 6000.0 * c, 5000.0 + 3000.0, 3000.0];
        for (a, b) in end.iter().zip(expected) {
            assert!((a - b).abs() < 1e-9, "{end:?} vs {expected:?}");
        }
        let [qx, qy, qz, qw] = frame.quaternion_xyzw();
        let half = 15f64.to_radians();
        assert!(qx.abs() < 1e-12 && qy.abs() < 1e-12);
        assert!((qz - half.sin()).abs() < 1e-9 && (qw - half.cos()).abs() < 1e-9);
    }

    #[test]
    fn left_handed_and_skewed_axes_are_refused() {
        let left = WallFrame::new(&wall([1.0, 0.0, 0.0], [0.0, -1.0, 0.0])).unwrap_err();
        assert!(left.message.contains("left-handed"), "{}", left.message);
        let skew = WallFrame::new(&wall([1.0, 0.0, 0.0], [0.1, 0.995, 0.0])).unwrap_err();
        assert!(skew.message.contains("perpendicular"), "{}", skew.message);
    }
}
