//! Shapes: a product's representations by identifier (`Body`, `Axis`, in any context), read as
//! what extraction needs — the vertices of each solid in the product's own coordinates (mm),
//! with its extrusion and volume where known — never as a full B-rep.
//!
//! Read: IfcExtrudedAreaSolid (and Tapered) over rectangle, circle, ellipse, I/L/U/T/C
//! sections (by their bounding rectangle) and arbitrary closed profiles (with voids) bounded by
//! IfcPolyline, IfcIndexedPolyCurve (arcs included), IfcCompositeCurve and IfcTrimmedCurve;
//! IfcBooleanResult / IfcBooleanClippingResult (the first operand; a half-space it is cut by
//! or intersected with as a plane, any other cut marked unread);
//! IfcMappedItem with its IfcCartesianTransformationOperator3D; IfcBoundingBox; faceted
//! B-reps and polygonal/triangulated face sets (by their vertices).

use super::attr::Ent;
use super::placement::frame;
use super::Model;
use crate::diagnostic::{Diagnostic, Span};
use crate::elem::codes;
use crate::elem::step::Value;
use nalgebra::{Matrix4, Point2, Point3, Vector2, Vector3};

/// Segments used to sample a circle or an arc; enough for sub-millimetre bounding boxes
/// of building-sized arcs (the error is r·(1 − cos(π/N))).
const ARC_SEGMENTS: usize = 256;

/// One solid of a body, in the product's coordinates (mm).
#[derive(Debug, Clone)]
pub struct Solid {
    pub vertices: Vec<Point3<f64>>,
    /// Extrusion vector (direction × depth), for swept solids.
    pub extrusion: Option<Vector3<f64>>,
    /// Exact volume where the solid is a prism over a simple polygon or a box.
    pub volume: Option<f64>,
    /// The side faces of a prism over a convex polygon, outward: what bounds it besides its
    /// ends (a gable extruded from its elevation is bounded by its sloped faces).
    pub faces: Vec<Plane>,
    /// The item the solid came from.
    pub item: u32,
}

/// A product's body.
#[derive(Debug, Clone, Default)]
pub struct Body {
    pub solids: Vec<Solid>,
    /// Half-spaces the body was cut by (or intersected with), as planes.
    pub clips: Vec<Plane>,
    /// The cuts not read as planes (a solid cut out, a bounded half-space that does not cover
    /// the body, a curved surface): what each is, for the warning.
    pub unread_cuts: Vec<String>,
    /// A profile is bounded by arcs or circles (approximated by [`ARC_SEGMENTS`] chords).
    pub curved: bool,
    /// Items skipped because we do not read them (warnings).
    pub ignored: Vec<Diagnostic>,
}

impl Body {
    pub fn vertices(&self) -> impl Iterator<Item = &Point3<f64>> {
        self.solids.iter().flat_map(|s| s.vertices.iter())
    }
}

/// A plane, in the product's coordinates (mm): what lies where (p − point) · normal > 0 is
/// outside (cut away, or beyond a face); `normal` is a unit vector.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Plane {
    pub point: Point3<f64>,
    pub normal: Vector3<f64>,
}

impl Plane {
    /// The plane moved by `transform` (an affine map; normals by its inverse transpose).
    pub fn transformed(&self, transform: &Matrix4<f64>) -> Option<Plane> {
        let linear = transform.fixed_view::<3, 3>(0, 0).into_owned();
        let normal = linear.try_inverse()?.transpose() * self.normal;
        let norm = normal.norm();
        (norm > 1e-12).then(|| Plane {
            point: transform.transform_point(&self.point),
            normal: normal / norm,
        })
    }

    /// How far `p` lies beyond the plane.
    pub fn beyond(&self, p: &Point3<f64>) -> f64 {
        (p - self.point).dot(&self.normal)
    }
}

/// A 2D curve as points (mm); `curved` if arcs were sampled.
#[derive(Debug, Clone, Default)]
pub struct Polyline {
    pub points: Vec<Point2<f64>>,
    pub curved: bool,
}

/// A wall's axis: the reference line of its material layers, in the product's coordinates.
#[derive(Debug, Clone)]
pub struct Axis {
    pub curve: Polyline,
    /// The representation item, for messages.
    pub item: Span,
}

const SHAPE_REPRESENTATIONS: &[&str] = &["IFCSHAPEREPRESENTATION"];
/// How deep booleans and mapped items may nest in one shape: far more than any exporter writes,
/// far less than the stack holds.
pub const MAX_NESTING: usize = 64;

impl<'f> Model<'f> {
    /// The product's IfcShapeRepresentation whose RepresentationIdentifier is `identifier`
    /// (case-insensitive), in any context.
    pub fn representation(&self, product: &Ent<'f>, identifier: &str) -> Result<Option<Ent<'f>>, Diagnostic> {
        let [rep] = self.representations(product, [identifier])?;
        Ok(rep)
    }

    /// The product's representations with these identifiers, found in one pass.
    pub fn representations<const N: usize>(
        &self,
        product: &Ent<'f>,
        identifiers: [&str; N],
    ) -> Result<[Option<Ent<'f>>; N], Diagnostic> {
        let mut found = [None; N];
        let Some(shape) = product.opt_follow(self.step, 6, "Representation", &[])? else {
            return Ok(found);
        };
        for (id, span) in shape.refs(2, "Representations")? {
            let rep = shape.follow_item(self.step, id, span)?;
            if !rep.is(SHAPE_REPRESENTATIONS) {
                continue;
            }
            if let Value::String(s) = rep.attr(1, "RepresentationIdentifier")? {
                if let Some(k) = identifiers.iter().position(|i| s.is(i)) {
                    found[k].get_or_insert(rep);
                }
            }
        }
        Ok(found)
    }

    /// The product's body (`Body` representation), or `None` if it has none.
    pub fn body(&self, product: &Ent<'f>) -> Result<Option<Body>, Diagnostic> {
        let [rep] = self.representations(product, ["Body"])?;
        rep.map(|rep| self.body_of(&rep)).transpose()
    }

    /// The body a `Body` representation describes.
    pub fn body_of(&self, rep: &Ent<'f>) -> Result<Body, Diagnostic> {
        let mut body = Body::default();
        self.items(rep, &Matrix4::identity(), &mut body, &mut Vec::new())?;
        Ok(body)
    }

    /// `open`: the items being read, outermost first, that this one is part of.
    fn items(
        &self,
        rep: &Ent<'f>,
        transform: &Matrix4<f64>,
        body: &mut Body,
        open: &mut Vec<Ent<'f>>,
    ) -> Result<(), Diagnostic> {
        for (id, span) in rep.refs(3, "Items")? {
            let item = rep.follow_item(self.step, id, span)?;
            self.item(&item, transform, body, open)?;
        }
        Ok(())
    }

    /// Reads `item` into `body`, unless it is part of itself (a cycle) or nested deeper than
    /// [`MAX_NESTING`]: either is an error, not a stack overflow.
    fn item(
        &self,
        item: &Ent<'f>,
        transform: &Matrix4<f64>,
        body: &mut Body,
        open: &mut Vec<Ent<'f>>,
    ) -> Result<(), Diagnostic> {
        if let Some(at) = open.iter().position(|o| o.id() == item.id()) {
            let members: Vec<String> = open[at..].iter().map(|o| format!("#{}", o.id())).collect();
            let mut d = Diagnostic::error(
                codes::SHAPE_CYCLE,
                item.inst.head_span(),
                format!(
                    "the shape's items {} → #{} form a cycle: each is part of the next",
                    members.join(" → "),
                    item.id()
                ),
            )
            .with_hint("a boolean's operands and a mapped item's representation must not lead back to it; the file is broken");
            for o in &open[at + 1..] {
                d = d.with_label(o.inst.head_span(), "part of the cycle");
            }
            return Err(d);
        }
        if open.len() >= MAX_NESTING {
            return Err(Diagnostic::error(
                codes::SHAPE_CYCLE,
                item.inst.head_span(),
                format!(
                    "#{} {} is nested {} items deep in the shape of #{}: more than this reader follows",
                    item.id(),
                    item.ty(),
                    open.len(),
                    open[0].id()
                ),
            )
            .with_hint(format!(
                "booleans and mapped items nested up to {MAX_NESTING} deep are read; simplify the shape on export"
            )));
        }
        open.push(*item);
        let read = self.read_item(item, transform, body, open);
        open.pop();
        read
    }

    fn read_item(
        &self,
        item: &Ent<'f>,
        transform: &Matrix4<f64>,
        body: &mut Body,
        open: &mut Vec<Ent<'f>>,
    ) -> Result<(), Diagnostic> {
        match item.ty() {
            "IFCEXTRUDEDAREASOLID" | "IFCEXTRUDEDAREASOLIDTAPERED" => {
                let solid = self.extrusion(item, transform, body)?;
                body.solids.push(solid);
            }
            "IFCBOOLEANRESULT" | "IFCBOOLEANCLIPPINGRESULT" => {
                let operator = item.opt_enum(0, "Operator")?.unwrap_or("DIFFERENCE");
                let first = item.follow(self.step, 1, "FirstOperand", &[])?;
                let from = body.solids.len();
                self.operand(&first, transform, body, open)?;
                let second = item.follow(self.step, 2, "SecondOperand", &[])?;
                if operator == "UNION" {
                    self.operand(&second, transform, body, open)?;
                } else if second.ty().contains("HALFSPACE") {
                    self.half_space(&second, transform, operator == "INTERSECTION", from, body)?;
                } else {
                    body.unread_cuts.push(format!(
                        "#{} {} of #{} {}",
                        item.id(),
                        operator.to_lowercase(),
                        second.id(),
                        second.ty()
                    ));
                }
            }
            "IFCMAPPEDITEM" => {
                let source = item.follow(self.step, 0, "MappingSource", &["IFCREPRESENTATIONMAP"])?;
                let origin = source.follow(self.step, 0, "MappingOrigin", &[])?;
                let target = item.follow(self.step, 1, "MappingTarget", &[])?;
                // IfcOpenShell's (and the standard's) order: target × origin.
                let mapped = transform * self.transformation_operator(&target)? * self.axis_placement(&origin)?;
                let rep = source.follow(self.step, 1, "MappedRepresentation", SHAPE_REPRESENTATIONS)?;
                self.items(&rep, &mapped, body, open)?;
            }
            "IFCBOUNDINGBOX" => {
                let corner = self.point_ref(item, 0, "Corner")?;
                let size = Vector3::new(
                    item.real(1, "XDim")? * self.mm,
                    item.real(2, "YDim")? * self.mm,
                    item.real(3, "ZDim")? * self.mm,
                );
                let vertices = (0..8)
                    .map(|i| {
                        let pick = |bit: usize, d: f64| if i & bit == 0 { 0.0 } else { d };
                        transform.transform_point(&(corner + Vector3::new(pick(1, size.x), pick(2, size.y), pick(4, size.z))))
                    })
                    .collect();
                body.solids.push(Solid {
                    vertices,
                    extrusion: None,
                    volume: Some(size.x * size.y * size.z),
                    faces: Vec::new(),
                    item: item.id(),
                });
            }
            "IFCPOLYGONALFACESET" | "IFCTRIANGULATEDFACESET" | "IFCTRIANGULATEDIRREGULARNETWORK" => {
                let coords = item.follow(self.step, 0, "Coordinates", &["IFCCARTESIANPOINTLIST3D"])?;
                let vertices = self
                    .point_list(&coords)?
                    .into_iter()
                    .map(|p| transform.transform_point(&p))
                    .collect();
                body.solids.push(Solid {
                    vertices,
                    extrusion: None,
                    volume: None,
                    faces: Vec::new(),
                    item: item.id(),
                });
            }
            "IFCFACETEDBREP" | "IFCFACETEDBREPWITHVOIDS" => {
                let shell = item.follow(self.step, 0, "Outer", &["IFCCLOSEDSHELL"])?;
                let mut vertices = Vec::new();
                for (face_id, span) in shell.refs(0, "CfsFaces")? {
                    let face = shell.follow_item(self.step, face_id, span)?;
                    for (bound_id, span) in face.refs(0, "Bounds")? {
                        let bound = face.follow_item(self.step, bound_id, span)?;
                        let lp = bound.follow(self.step, 0, "Bound", &["IFCPOLYLOOP"])?;
                        for (p, span) in lp.refs(0, "Polygon")? {
                            let p = self.point(&lp.follow_item(self.step, p, span)?)?;
                            vertices.push(transform.transform_point(&p));
                        }
                    }
                }
                body.solids.push(Solid {
                    vertices,
                    extrusion: None,
                    volume: None,
                    faces: Vec::new(),
                    item: item.id(),
                });
            }
            other => body.ignored.push(
                Diagnostic::warning(
                    codes::IGNORED_ITEM,
                    item.inst.head_span(),
                    format!("#{} {other} is not read: this part of the shape is ignored", item.id()),
                )
                .with_hint("supported: extrusions, booleans, mapped items, bounding boxes, faceted B-reps and face sets"),
            ),
        }
        Ok(())
    }

    /// A boolean operand: a solid, another boolean, or a half-space (which adds nothing).
    fn operand(
        &self,
        operand: &Ent<'f>,
        transform: &Matrix4<f64>,
        body: &mut Body,
        open: &mut Vec<Ent<'f>>,
    ) -> Result<(), Diagnostic> {
        if operand.ty().contains("HALFSPACE") {
            body.unread_cuts
                .push(format!("#{} {} as a first operand", operand.id(), operand.ty()));
            return Ok(());
        }
        self.item(operand, transform, body, open)
    }

    /// The half-space a boolean cuts the solids `body.solids[from..]` by (or, `intersect`,
    /// keeps of them), as the plane that bounds what is kept. IFC: the half-space lies on the
    /// side of its plane the normal points away from when AgreementFlag is true, towards when
    /// false. A polygonal bounded half-space is read as its plane when its boundary (a prism
    /// along its Position's z) holds every vertex on the side it cuts; else it is unread.
    fn half_space(
        &self,
        half: &Ent<'f>,
        transform: &Matrix4<f64>,
        intersect: bool,
        from: usize,
        body: &mut Body,
    ) -> Result<(), Diagnostic> {
        let surface = half.follow(self.step, 0, "BaseSurface", &[])?;
        if !surface.is(&["IFCPLANE"]) {
            body.unread_cuts.push(format!(
                "#{} {} bounded by #{} {}",
                half.id(),
                half.ty(),
                surface.id(),
                surface.ty()
            ));
            return Ok(());
        }
        let placement = surface.follow(self.step, 0, "Position", &["IFCAXIS2PLACEMENT3D"])?;
        let position = self.axis_placement(&placement)?;
        let agreement = half.attr(1, "AgreementFlag")? != Value::Enum("F");
        // The half-space's side is away from the normal when AgreementFlag is true; a difference
        // keeps the other side, an intersection that side.
        let toward = if agreement == intersect { 1.0 } else { -1.0 };
        let local = Plane {
            point: Point3::origin(),
            normal: Vector3::z() * toward,
        };
        let Some(plane) = local.transformed(&(transform * position)) else {
            body.unread_cuts
                .push(format!("#{} {} whose plane is degenerate", half.id(), half.ty()));
            return Ok(());
        };
        if half.is(&["IFCPOLYGONALBOUNDEDHALFSPACE"]) {
            let placement = half.follow(self.step, 2, "Position", &["IFCAXIS2PLACEMENT3D"])?;
            let to_boundary = (transform * self.axis_placement(&placement)?)
                .try_inverse()
                .unwrap_or_else(Matrix4::identity);
            let boundary = self.curve(&half.follow(self.step, 3, "PolygonalBoundary", &[])?)?;
            let cut = cut_points(&body.solids[from..], &plane);
            let covered = cut.iter().all(|v| {
                let q = to_boundary.transform_point(v);
                inside_or_on(
                    &boundary.points,
                    Point2::new(q.x, q.y),
                    super::wall::LENGTH_TOLERANCE,
                )
            });
            if !covered {
                body.unread_cuts.push(format!(
                    "#{} IFCPOLYGONALBOUNDEDHALFSPACE whose boundary does not cover the part of the body it cuts",
                    half.id()
                ));
                return Ok(());
            }
        }
        body.clips.push(plane);
        Ok(())
    }

    fn extrusion(
        &self,
        solid: &Ent<'f>,
        transform: &Matrix4<f64>,
        body: &mut Body,
    ) -> Result<Solid, Diagnostic> {
        let profile_ent = solid.follow(self.step, 0, "SweptArea", &[])?;
        let profile = self.profile(&profile_ent)?;
        body.curved |= profile.curve.curved;
        let position = match solid.opt_follow(self.step, 1, "Position", &["IFCAXIS2PLACEMENT3D"])? {
            Some(p) => self.axis_placement(&p)?,
            None => Matrix4::identity(),
        };
        let direction = self
            .direction(solid, 2, "ExtrudedDirection")?
            .ok_or_else(|| solid.error(2, "ExtrudedDirection", "is required but not given (`$`)"))?;
        let depth = solid.positive_length(3, "Depth")? * self.mm;
        let to_product = transform * position;
        let sweep = direction * depth;
        let mut vertices = Vec::with_capacity(profile.curve.points.len() * 2);
        // A closed polyline repeats its first point: one copy is enough.
        let points = match profile.curve.points.as_slice() {
            [first, rest @ .., last] if first == last => &profile.curve.points[..rest.len() + 1],
            all => all,
        };
        for p in points {
            let base = Point3::new(p.x, p.y, 0.0);
            vertices.push(to_product.transform_point(&base));
            vertices.push(to_product.transform_point(&(base + sweep)));
        }
        let scale = to_product.fixed_view::<3, 3>(0, 0).determinant().abs();
        // A tapered extrusion's far end is another profile: its sides are not these planes.
        let faces = if solid.ty() == "IFCEXTRUDEDAREASOLID" && profile.area.is_some() {
            prism_faces(points, &sweep, &to_product)
        } else {
            Vec::new()
        };
        Ok(Solid {
            vertices,
            extrusion: Some(to_product.transform_vector(&sweep)),
            volume: profile.area.map(|a| a * depth * direction.z.abs() * scale),
            faces,
            item: solid.id(),
        })
    }

    /// A profile's outline in its own plane (mm), with its area when it is a simple polygon.
    pub fn profile(&self, profile: &Ent<'f>) -> Result<Profile, Diagnostic> {
        let ty = profile.ty();
        if ty == "IFCARBITRARYCLOSEDPROFILEDEF" || ty == "IFCARBITRARYPROFILEDEFWITHVOIDS" {
            let outer = profile.follow(self.step, 2, "OuterCurve", &[])?;
            let curve = self.curve(&outer)?;
            // Voids reduce the area; it is only known without them.
            let area =
                (ty == "IFCARBITRARYCLOSEDPROFILEDEF" && !curve.curved).then(|| polygon_area(&curve.points));
            return Ok(Profile { curve, area });
        }
        let position = match profile.opt_follow(self.step, 2, "Position", &["IFCAXIS2PLACEMENT2D"])? {
            Some(p) => self.axis_placement(&p)?,
            None => Matrix4::identity(),
        };
        let dim = |i: usize, name: &str| -> Result<f64, Diagnostic> {
            Ok(profile.positive_length(i, name)? * self.mm)
        };
        let (outline, area, curved) = match ty {
            "IFCRECTANGLEPROFILEDEF" | "IFCROUNDEDRECTANGLEPROFILEDEF" => {
                let (x, y) = (dim(3, "XDim")?, dim(4, "YDim")?);
                (
                    rectangle(x, y),
                    (ty == "IFCRECTANGLEPROFILEDEF").then_some(x * y),
                    false,
                )
            }
            "IFCRECTANGLEHOLLOWPROFILEDEF" => (rectangle(dim(3, "XDim")?, dim(4, "YDim")?), None, false),
            "IFCCIRCLEPROFILEDEF" | "IFCCIRCLEHOLLOWPROFILEDEF" => {
                let r = dim(3, "Radius")?;
                (ellipse(r, r), None, true)
            }
            "IFCELLIPSEPROFILEDEF" => (ellipse(dim(3, "SemiAxis1")?, dim(4, "SemiAxis2")?), None, true),
            // Sections by their bounding rectangle, centred as IFC places them.
            "IFCISHAPEPROFILEDEF" | "IFCASYMMETRICISHAPEPROFILEDEF" => (
                rectangle(dim(3, "OverallWidth")?, dim(4, "OverallDepth")?),
                None,
                false,
            ),
            "IFCLSHAPEPROFILEDEF" => {
                let depth = dim(3, "Depth")?;
                let width = profile.opt_real(4, "Width")?.map_or(depth, |w| w * self.mm);
                (rectangle(width, depth), None, false)
            }
            "IFCUSHAPEPROFILEDEF" | "IFCTSHAPEPROFILEDEF" => {
                (rectangle(dim(4, "FlangeWidth")?, dim(3, "Depth")?), None, false)
            }
            "IFCCSHAPEPROFILEDEF" => (rectangle(dim(4, "Width")?, dim(3, "Depth")?), None, false),
            _ => return Err(Diagnostic::error(
                codes::UNSUPPORTED_GEOMETRY,
                profile.inst.head_span(),
                format!("#{} {ty} is a profile this reader does not support", profile.id()),
            )
            .with_hint(
                "supported: rectangles, circles, ellipses, I/L/U/T/C sections and arbitrary closed profiles",
            )),
        };
        let points = outline
            .into_iter()
            .map(|p| {
                let q = position.transform_point(&Point3::new(p.x, p.y, 0.0));
                Point2::new(q.x, q.y)
            })
            .collect();
        Ok(Profile {
            curve: Polyline { points, curved },
            area,
        })
    }

    /// A bounded 2D curve as points (mm).
    pub fn curve(&self, curve: &Ent<'f>) -> Result<Polyline, Diagnostic> {
        let mut out = Polyline::default();
        self.append_curve(curve, &mut out)?;
        Ok(out)
    }

    fn append_curve(&self, curve: &Ent<'f>, out: &mut Polyline) -> Result<(), Diagnostic> {
        match curve.ty() {
            "IFCPOLYLINE" => {
                for (id, span) in curve.refs(0, "Points")? {
                    let p = self.point(&curve.follow_item(self.step, id, span)?)?;
                    out.points.push(Point2::new(p.x, p.y));
                }
            }
            "IFCINDEXEDPOLYCURVE" => {
                let list = curve.follow(
                    self.step,
                    0,
                    "Points",
                    &["IFCCARTESIANPOINTLIST2D", "IFCCARTESIANPOINTLIST3D"],
                )?;
                let points: Vec<Point2<f64>> = self
                    .coordinates_mm(&list)?
                    .map(|[x, y, _]| Point2::new(x, y))
                    .collect();
                match curve.opt_list(1, "Segments")? {
                    None if out.points.is_empty() => out.points = points,
                    None => out.points.extend(points),
                    Some(segments) => {
                        for segment in segments.iter() {
                            let (value, span) =
                                segment.map_err(|e| super::attr::syntax_error(&curve.inst, e))?;
                            self.indexed_segment(curve, value, span, &points, out)?;
                        }
                    }
                }
            }
            "IFCCOMPOSITECURVE" | "IFCCOMPOSITECURVEONSURFACE" => {
                for (id, span) in curve.refs(0, "Segments")? {
                    let segment = curve.follow_item(self.step, id, span)?;
                    let parent = segment.follow(self.step, 2, "ParentCurve", &[])?;
                    let mut part = Polyline::default();
                    self.append_curve(&parent, &mut part)?;
                    if segment.attr(1, "SameSense")? == Value::Enum("F") {
                        part.points.reverse();
                    }
                    out.curved |= part.curved;
                    out.points.extend(part.points);
                }
            }
            "IFCTRIMMEDCURVE" => self.trimmed_curve(curve, out)?,
            other => return Err(Diagnostic::error(
                codes::UNSUPPORTED_GEOMETRY,
                curve.inst.head_span(),
                format!("#{} {other} is a curve this reader does not support", curve.id()),
            )
            .with_hint(
                "supported: polylines, indexed poly curves, composite curves and trimmed lines and circles",
            )),
        }
        Ok(())
    }

    /// One IfcLineIndex or IfcArcIndex of an IfcIndexedPolyCurve (1-based indices).
    fn indexed_segment(
        &self,
        curve: &Ent<'f>,
        segment: Value<'f>,
        span: Span,
        points: &[Point2<f64>],
        out: &mut Polyline,
    ) -> Result<(), Diagnostic> {
        let bad = |message: String| {
            Diagnostic::error(codes::BAD_ATTRIBUTE, span, format!("{}: {message}", curve.name()))
        };
        let Value::Typed(kind, list) = segment else {
            return Err(bad(format!(
                "a segment should be IFCLINEINDEX(…) or IFCARCINDEX(…), found {}",
                segment.kind()
            )));
        };
        let Some(Ok((Value::List(indices), _))) = list.iter().next() else {
            return Err(bad(format!("{kind} should hold a list of indices")));
        };
        let indices = curve.numbers_of(indices, "Segments")?;
        let mut picked = Vec::with_capacity(indices.len());
        for i in indices {
            let at = i as usize;
            if i.fract() != 0.0 || at == 0 || at > points.len() {
                return Err(bad(format!(
                    "index {i} is outside its point list (1..{})",
                    points.len()
                )));
            }
            picked.push(points[at - 1]);
        }
        let start = usize::from(out.points.last().is_some_and(|last| Some(last) == picked.first()));
        match (kind, picked.as_slice()) {
            ("IFCARCINDEX", [a, b, c]) => {
                out.curved = true;
                let arc = arc_through(*a, *b, *c);
                out.points.extend(arc.into_iter().skip(start));
            }
            ("IFCARCINDEX", _) => return Err(bad("an IFCARCINDEX has three indices".into())),
            _ => out.points.extend(picked.into_iter().skip(start)),
        }
        Ok(())
    }

    /// IfcTrimmedCurve over an IfcLine or an IfcCircle, trimmed by points or parameters.
    fn trimmed_curve(&self, curve: &Ent<'f>, out: &mut Polyline) -> Result<(), Diagnostic> {
        let basis = curve.follow(self.step, 0, "BasisCurve", &["IFCLINE", "IFCCIRCLE"])?;
        let sense = curve.attr(3, "SenseAgreement")? != Value::Enum("F");
        let trims = [self.trim(curve, 1, "Trim1")?, self.trim(curve, 2, "Trim2")?];
        if basis.is(&["IFCLINE"]) {
            let origin = self.point2(&basis, 0, "Pnt")?;
            let vector = basis.follow(self.step, 1, "Dir", &["IFCVECTOR"])?;
            let dir = self
                .direction(&vector, 0, "Orientation")?
                .ok_or_else(|| vector.error(0, "Orientation", "is required"))?;
            let step = Vector2::new(dir.x, dir.y) * vector.real(1, "Magnitude")? * self.mm;
            for trim in trims {
                out.points.push(match trim {
                    Trim::Point(p) => p,
                    Trim::Parameter(t) => origin + step * t,
                });
            }
            return Ok(());
        }
        let placement = basis.follow(
            self.step,
            0,
            "Position",
            &["IFCAXIS2PLACEMENT2D", "IFCAXIS2PLACEMENT3D"],
        )?;
        let placement = self.axis_placement(&placement)?;
        let radius = basis.real(1, "Radius")? * self.mm;
        let inverse = placement.try_inverse().unwrap_or_else(Matrix4::identity);
        let angle = |trim: Trim| match trim {
            Trim::Parameter(t) => t * self.angle_rad,
            Trim::Point(p) => {
                let q = inverse.transform_point(&Point3::new(p.x, p.y, 0.0));
                q.y.atan2(q.x)
            }
        };
        let (a0, a1) = (angle(trims[0]), angle(trims[1]));
        let tau = std::f64::consts::TAU;
        let sweep = if sense {
            (a1 - a0).rem_euclid(tau)
        } else {
            -(a0 - a1).rem_euclid(tau)
        };
        let sweep = if sweep == 0.0 { tau } else { sweep };
        let n = ((sweep.abs() / tau) * ARC_SEGMENTS as f64).ceil().max(1.0) as usize;
        for i in 0..=n {
            let a = a0 + sweep * i as f64 / n as f64;
            let q = placement.transform_point(&Point3::new(radius * a.cos(), radius * a.sin(), 0.0));
            out.points.push(Point2::new(q.x, q.y));
        }
        out.curved = true;
        Ok(())
    }

    /// A trimming select: an IfcCartesianPoint (preferred) or an IfcParameterValue.
    fn trim(&self, curve: &Ent<'f>, index: usize, name: &str) -> Result<Trim, Diagnostic> {
        let list = curve.list(index, name)?;
        let mut parameter = None;
        for item in list.iter() {
            match item.map_err(|e| super::attr::syntax_error(&curve.inst, e))?.0 {
                Value::Ref(id) => {
                    let p = self.point(&super::attr::ent(
                        self.step,
                        id,
                        Some((curve, super::attr::At::Attr(index))),
                    )?)?;
                    return Ok(Trim::Point(Point2::new(p.x, p.y)));
                }
                value @ Value::Typed(..) => parameter = value.as_f64(),
                _ => {}
            }
        }
        parameter
            .map(Trim::Parameter)
            .ok_or_else(|| curve.error(index, name, "holds neither a point nor a parameter"))
    }

    /// The points of an IfcCartesianPointList2D/3D (mm).
    pub fn point_list(&self, list: &Ent<'f>) -> Result<Vec<Point3<f64>>, Diagnostic> {
        Ok(self.coordinates_mm(list)?.map(Point3::from).collect())
    }

    /// The coordinates of an IfcCartesianPointList2D/3D in mm, `z` = 0 for 2D.
    fn coordinates_mm(&self, list: &Ent<'f>) -> Result<impl Iterator<Item = [f64; 3]>, Diagnostic> {
        let mm = self.mm;
        Ok(list
            .coordinates(0, "CoordList")?
            .into_iter()
            .map(move |xyz| xyz.map(|c| c * mm)))
    }

    /// IfcCartesianTransformationOperator3D (uniform or not) as a matrix (IFC's BaseAxis).
    fn transformation_operator(&self, op: &Ent<'f>) -> Result<Matrix4<f64>, Diagnostic> {
        if !op.ty().starts_with("IFCCARTESIANTRANSFORMATIONOPERATOR3D") {
            return Err(op.error(
                0,
                "Axis1",
                "belongs to a transformation this reader does not support (only 3D operators)",
            ));
        }
        let origin = self.point_ref(op, 2, "LocalOrigin")?;
        let scale = op.opt_real(3, "Scale")?.unwrap_or(1.0);
        let z = self.direction(op, 4, "Axis3")?.unwrap_or(Vector3::z());
        let wanted_x = self.direction(op, 0, "Axis1")?.unwrap_or(Vector3::x());
        let mut x = wanted_x - z * wanted_x.dot(&z);
        if x.norm() < 1e-9 {
            x = Vector3::y() - z * z.y;
        }
        let x = x.normalize();
        let wanted_y = self.direction(op, 1, "Axis2")?.unwrap_or(Vector3::y());
        let mut y = wanted_y - z * wanted_y.dot(&z) - x * wanted_y.dot(&x);
        if y.norm() < 1e-9 {
            y = z.cross(&x);
        }
        let y = y.normalize();
        let (s2, s3) = if op.ty() == "IFCCARTESIANTRANSFORMATIONOPERATOR3DNONUNIFORM" {
            (
                op.opt_real(5, "Scale2")?.unwrap_or(scale),
                op.opt_real(6, "Scale3")?.unwrap_or(scale),
            )
        } else {
            (scale, scale)
        };
        let mut m = frame(origin, x, z);
        m.fixed_view_mut::<3, 1>(0, 0).scale_mut(scale);
        m.fixed_view_mut::<3, 1>(0, 1).copy_from(&(y * s2));
        m.fixed_view_mut::<3, 1>(0, 2).scale_mut(s3);
        Ok(m)
    }

    /// The product's `Axis` representation: its first curve item.
    pub fn axis(&self, product: &Ent<'f>) -> Result<Option<Axis>, Diagnostic> {
        let [rep] = self.representations(product, ["Axis"])?;
        rep.map_or(Ok(None), |rep| self.axis_of(&rep))
    }

    /// The axis an `Axis` representation describes: its first curve item.
    pub fn axis_of(&self, rep: &Ent<'f>) -> Result<Option<Axis>, Diagnostic> {
        let Some((id, span)) = rep.refs(3, "Items")?.next() else {
            return Ok(None);
        };
        let item = rep.follow_item(self.step, id, span)?;
        Ok(Some(Axis {
            curve: self.curve(&item)?,
            item: item.inst.head_span(),
        }))
    }
}

#[derive(Debug, Clone, Copy)]
enum Trim {
    Point(Point2<f64>),
    Parameter(f64),
}

/// A profile outline and, for simple polygons and rectangles, its area (mm²).
#[derive(Debug, Clone)]
pub struct Profile {
    pub curve: Polyline,
    pub area: Option<f64>,
}

/// The side faces of the prism swept by `sweep` over `points` (a polygon in the plane z = 0 of
/// `to_product`), outward, in the product's coordinates; none unless the polygon is convex.
fn prism_faces(points: &[Point2<f64>], sweep: &Vector3<f64>, to_product: &Matrix4<f64>) -> Vec<Plane> {
    let n = points.len();
    let turn = |i: usize| {
        let (a, b, c) = (points[i], points[(i + 1) % n], points[(i + 2) % n]);
        (b - a).perp(&(c - b))
    };
    let turns: Vec<f64> = (0..n).map(turn).collect();
    let ccw = turns.iter().all(|t| *t >= -1e-9);
    if n < 3 || !(ccw || turns.iter().all(|t| *t <= 1e-9)) || sweep.norm() < 1e-12 {
        return Vec::new();
    }
    (0..n)
        .filter_map(|i| {
            let (a, b) = (points[i], points[(i + 1) % n]);
            let edge = Vector3::new(b.x - a.x, b.y - a.y, 0.0);
            // Outward: to the right of a counter-clockwise boundary, whichever way the sweep goes.
            let across = Vector3::new(edge.y, -edge.x, 0.0) * if ccw { 1.0 } else { -1.0 };
            let normal = edge.cross(sweep);
            let normal = if normal.dot(&across) < 0.0 {
                -normal
            } else {
                normal
            };
            (normal.norm() > 1e-12)
                .then(|| Plane {
                    point: Point3::new(a.x, a.y, 0.0),
                    normal: normal.normalize(),
                })
                .and_then(|p| p.transformed(to_product))
        })
        .collect()
}

/// Points of the part of `solids` beyond `plane`: their vertices there, and where the segments
/// between their vertices cross it (for a convex solid, these span the part's outline).
fn cut_points(solids: &[Solid], plane: &Plane) -> Vec<Point3<f64>> {
    /// Past this many vertices a solid's segments are not searched (a face set's), only its
    /// vertices.
    const PAIRED: usize = 64;
    let mut points = Vec::new();
    for s in solids {
        let v = &s.vertices;
        let beyond: Vec<f64> = v.iter().map(|p| plane.beyond(p)).collect();
        points.extend(
            v.iter()
                .zip(&beyond)
                .filter(|(_, b)| **b > -super::wall::LENGTH_TOLERANCE)
                .map(|(p, _)| *p),
        );
        if v.len() > PAIRED {
            continue;
        }
        for i in 0..v.len() {
            for j in i + 1..v.len() {
                if (beyond[i] > 0.0) != (beyond[j] > 0.0) {
                    let t = beyond[i] / (beyond[i] - beyond[j]);
                    points.push(v[i] + (v[j] - v[i]) * t);
                }
            }
        }
    }
    points
}

/// Whether `p` lies inside the polygon `points` or within `tolerance` of its boundary.
fn inside_or_on(points: &[Point2<f64>], p: Point2<f64>, tolerance: f64) -> bool {
    let n = points.len();
    let mut inside = false;
    for i in 0..n {
        let (a, b) = (points[i], points[(i + 1) % n]);
        let ab = b - a;
        let t = ((p - a).dot(&ab) / ab.norm_squared().max(1e-300)).clamp(0.0, 1.0);
        if (a + ab * t - p).norm() <= tolerance {
            return true;
        }
        if (a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) / (b.y - a.y) * ab.x {
            inside = !inside;
        }
    }
    inside
}

fn rectangle(x: f64, y: f64) -> Vec<Point2<f64>> {
    let (hx, hy) = (x / 2.0, y / 2.0);
    vec![
        Point2::new(-hx, -hy),
        Point2::new(hx, -hy),
        Point2::new(hx, hy),
        Point2::new(-hx, hy),
    ]
}

fn ellipse(a: f64, b: f64) -> Vec<Point2<f64>> {
    (0..ARC_SEGMENTS)
        .map(|i| {
            let t = std::f64::consts::TAU * i as f64 / ARC_SEGMENTS as f64;
            Point2::new(a * t.cos(), b * t.sin())
        })
        .collect()
}

/// Points along the circular arc from `a` through `b` to `c` (just the three if collinear).
pub fn arc_through(a: Point2<f64>, b: Point2<f64>, c: Point2<f64>) -> Vec<Point2<f64>> {
    let d = 2.0 * (a.x * (b.y - c.y) + b.x * (c.y - a.y) + c.x * (a.y - b.y));
    if d.abs() < 1e-12 {
        return vec![a, b, c];
    }
    let sq = |p: Point2<f64>| p.coords.norm_squared();
    let centre = Point2::new(
        (sq(a) * (b.y - c.y) + sq(b) * (c.y - a.y) + sq(c) * (a.y - b.y)) / d,
        (sq(a) * (c.x - b.x) + sq(b) * (a.x - c.x) + sq(c) * (b.x - a.x)) / d,
    );
    let radius = (a - centre).norm();
    let angle = |p: Point2<f64>| (p.y - centre.y).atan2(p.x - centre.x);
    let tau = std::f64::consts::TAU;
    let ccw = (b - a).perp(&(c - b)) > 0.0;
    // The arc from a to c that passes b: counter-clockwise when a → b → c turns left.
    let (a0, ac) = (angle(a), (angle(c) - angle(a)).rem_euclid(tau));
    let sweep = if ccw { ac } else { ac - tau };
    let n = ((sweep.abs() / tau) * ARC_SEGMENTS as f64).ceil().max(2.0) as usize;
    let mut points: Vec<Point2<f64>> = (0..=n)
        .map(|i| {
            let t = a0 + sweep * i as f64 / n as f64;
            Point2::new(centre.x + radius * t.cos(), centre.y + radius * t.sin())
        })
        .collect();
    // The ends exactly as given, so that consecutive segments join without a gap.
    points[0] = a;
    points[n] = c;
    points
}

/// The area of a simple polygon (shoelace), whether or not it repeats its first point.
pub fn polygon_area(points: &[Point2<f64>]) -> f64 {
    let n = points.len();
    let twice: f64 = (0..n)
        .map(|i| {
            let (p, q) = (points[i], points[(i + 1) % n]);
            p.x * q.y - q.x * p.y
        })
        .sum();
    twice.abs() / 2.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arcs_pass_through_their_middle_point_and_bound_the_curve() {
        let arc = arc_through(
            Point2::new(-1.0, 0.0),
            Point2::new(0.0, 1.0),
            Point2::new(1.0, 0.0),
        );
        let top = arc.iter().map(|p| p.y).fold(f64::MIN, f64::max);
        assert!((top - 1.0).abs() < 1e-4, "{top}");
        assert!(arc.iter().all(|p| p.y >= -1e-12));
        let reverse = arc_through(
            Point2::new(1.0, 0.0),
            Point2::new(0.0, -1.0),
            Point2::new(-1.0, 0.0),
        );
        assert!(reverse.iter().all(|p| p.y <= 1e-12));
    }

    #[test]
    fn shoelace_ignores_a_repeated_first_point() {
        let square = [
            Point2::new(0.0, 0.0),
            Point2::new(2.0, 0.0),
            Point2::new(2.0, 3.0),
            Point2::new(0.0, 3.0),
        ];
        assert_eq!(polygon_area(&square), 6.0);
        let mut closed = square.to_vec();
        closed.push(square[0]);
        assert_eq!(polygon_area(&closed), 6.0);
    }
}
