//! Placements: IfcLocalPlacement chains (world = world(PlacementRelTo) × relative) over
//! IfcAxis2Placement3D/2D, and the points and directions they are made of. Every length is
//! converted to millimetres as it is read, so everything downstream is in mm.

use super::attr::{ent, At, Ent};
use super::Model;
use crate::diagnostic::Diagnostic;
use crate::elem::codes;
use nalgebra::{Matrix4, Point2, Point3, Vector2, Vector3};

/// Below this length a direction is taken as zero.
const DEGENERATE: f64 = 1e-12;

impl<'f> Model<'f> {
    /// An IfcCartesianPoint in mm; 2D points get z = 0.
    pub fn point(&self, point: &Ent<'f>) -> Result<Point3<f64>, Diagnostic> {
        if !point.is(&["IFCCARTESIANPOINT"]) {
            return Err(point.error(
                0,
                "Coordinates",
                "belong to an entity that is not an IFCCARTESIANPOINT",
            ));
        }
        let [x, y, z] = point.xyz(0, "Coordinates")?;
        Ok(Point3::new(x * self.mm, y * self.mm, z * self.mm))
    }

    pub fn point_ref(&self, owner: &Ent<'f>, index: usize, name: &str) -> Result<Point3<f64>, Diagnostic> {
        let p = owner.follow(self.step, index, name, &["IFCCARTESIANPOINT"])?;
        self.point(&p)
    }

    pub fn point2(&self, owner: &Ent<'f>, index: usize, name: &str) -> Result<Point2<f64>, Diagnostic> {
        let p = self.point_ref(owner, index, name)?;
        Ok(Point2::new(p.x, p.y))
    }

    /// The normalised IfcDirection in attribute `index` of `owner`, or `None` for `$`.
    pub fn direction(
        &self,
        owner: &Ent<'f>,
        index: usize,
        name: &str,
    ) -> Result<Option<Vector3<f64>>, Diagnostic> {
        let Some(id) = owner.opt_ref(index, name)? else {
            return Ok(None);
        };
        // Exporters share a few directions ((0,0,1), (1,0,0)) among thousands of placements.
        if let Some(v) = self.directions.get(id) {
            return Ok(Some(v));
        }
        let dir = owner.follow(self.step, index, name, &["IFCDIRECTION"])?;
        let v = Vector3::from(dir.xyz(0, "DirectionRatios")?);
        if v.norm() < DEGENERATE {
            return Err(dir.error(0, "DirectionRatios", "are all zero: a direction needs a length"));
        }
        let v = v.normalize();
        self.directions.set(id, v);
        Ok(Some(v))
    }

    /// IfcAxis2Placement3D or 2D as a rigid transform (mm).
    pub fn axis_placement(&self, placement: &Ent<'f>) -> Result<Matrix4<f64>, Diagnostic> {
        if placement.is(&["IFCAXIS2PLACEMENT2D"]) {
            let origin = self.point_ref(placement, 0, "Location")?;
            let x = self
                .direction(placement, 1, "RefDirection")?
                .unwrap_or(Vector3::x());
            let x2 = Vector2::new(x.x, x.y);
            if x2.norm() < DEGENERATE {
                return Err(placement.error(1, "RefDirection", "must lie in the plane"));
            }
            let x = Vector3::new(x2.x, x2.y, 0.0).normalize();
            return Ok(frame(origin, x, Vector3::z()));
        }
        if !placement.is(&["IFCAXIS2PLACEMENT3D"]) {
            return Err(placement.error(
                0,
                "Location",
                "belongs to a placement this reader does not support",
            ));
        }
        let origin = self.point_ref(placement, 0, "Location")?;
        let z = self.direction(placement, 1, "Axis")?.unwrap_or(Vector3::z());
        let wanted_x = self
            .direction(placement, 2, "RefDirection")?
            .unwrap_or(Vector3::x());
        // The RefDirection is orthogonalised against the Axis (IFC's "first projected axis").
        let mut x = wanted_x - z * wanted_x.dot(&z);
        if x.norm() < 1e-9 {
            if placement.opt_ref(2, "RefDirection")?.is_some() {
                return Err(placement.error(
                    2,
                    "RefDirection",
                    "is parallel to Axis: the placement has no x direction",
                ));
            }
            // The default (1,0,0) is parallel to the Axis: IFC falls back to the next axis.
            let fallback = if z.x.abs() < 0.9 {
                Vector3::x()
            } else {
                Vector3::y()
            };
            x = fallback - z * fallback.dot(&z);
        }
        Ok(frame(origin, x.normalize(), z))
    }

    /// The global transform of an IfcLocalPlacement (or `$`: identity), following
    /// PlacementRelTo to the root. A cycle is an error naming its members, not a hang.
    /// `shared`: other placements are expected relative to this one (a wall's, by its
    /// openings), so it is cached like the parents on the way.
    pub fn object_placement(
        &mut self,
        owner: &Ent<'f>,
        index: usize,
        shared: bool,
    ) -> Result<Matrix4<f64>, Diagnostic> {
        let Some(first) = owner.opt_ref(index, "ObjectPlacement")? else {
            return Ok(Matrix4::identity());
        };
        // The chain's vector is kept from call to call: every element has a placement.
        let mut chain = std::mem::take(&mut self.placement_chain);
        chain.clear();
        let placement = self.follow_placements(owner, index, first, shared, &mut chain);
        self.placement_chain = chain;
        placement
    }

    /// [`Model::object_placement`] from the placement `first` that attribute `index` of `owner`
    /// refers to, collecting the placements followed in `chain`.
    fn follow_placements(
        &mut self,
        owner: &Ent<'f>,
        index: usize,
        first: u32,
        shared: bool,
        chain: &mut Vec<Ent<'f>>,
    ) -> Result<Matrix4<f64>, Diagnostic> {
        let mut base = Matrix4::identity();
        // Looked up in the cache before it is decoded, since most chains end in a shared
        // storey or wall placement.
        let mut next = Some(first);
        while let Some(id) = next.take() {
            if let Some(known) = self.placements.get(&id) {
                base = *known;
                break;
            }
            let (referrer, at) = match chain.last() {
                Some(previous) => (previous, At::Attr(0)),
                None => (owner, At::Attr(index)),
            };
            let p = ent(self.step, id, Some((referrer, at)))?;
            if let Some(at) = chain.iter().position(|c| c.id() == p.id()) {
                let members: Vec<String> = chain[at..].iter().map(|c| format!("#{}", c.id())).collect();
                let mut d = Diagnostic::error(
                    codes::PLACEMENT_CYCLE,
                    p.inst.head_span(),
                    format!(
                        "the placements {} → #{} form a cycle: each is placed relative to the next",
                        members.join(" → "),
                        p.id()
                    ),
                )
                .with_hint(
                    "PlacementRelTo must lead to a placement relative to the world; the file is broken",
                );
                for c in &chain[at + 1..] {
                    d = d.with_label(c.inst.head_span(), "part of the cycle");
                }
                return Err(d);
            }
            if !p.is(&["IFCLOCALPLACEMENT"]) {
                return Err(p
                    .error(
                        0,
                        "PlacementRelTo",
                        format_args!(
                            "belongs to {}, which this reader does not support (only IFCLOCALPLACEMENT)",
                            p.ty()
                        ),
                    )
                    .with_hint("grid and linear placements are not read; export with local placements")
                    .with_label(owner.inst.head_span(), "placing this element"));
            }
            next = p.opt_ref(0, "PlacementRelTo")?;
            chain.push(p);
        }
        // Only parents (and shared leaves) are cached: they are what other placements share;
        // leaves (most placements) are used once, and caching them all would cost memory on
        // large models.
        for (i, p) in chain.iter().enumerate().rev() {
            let relative = p.follow(
                self.step,
                1,
                "RelativePlacement",
                &["IFCAXIS2PLACEMENT3D", "IFCAXIS2PLACEMENT2D"],
            )?;
            base *= self.axis_placement(&relative)?;
            if i > 0 || shared {
                self.placements.insert(p.id(), base);
            }
        }
        Ok(base)
    }
}

/// The rigid transform with origin `o`, x axis `x` and z axis `z` (orthonormal).
pub fn frame(o: Point3<f64>, x: Vector3<f64>, z: Vector3<f64>) -> Matrix4<f64> {
    let y = z.cross(&x);
    Matrix4::new(
        x.x, y.x, z.x, o.x, //
        x.y, y.y, z.y, o.y, //
        x.z, y.z, z.z, o.z, //
        0.0, 0.0, 0.0, 1.0,
    )
}
