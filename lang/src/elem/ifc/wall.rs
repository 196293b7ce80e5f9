//! One wall: its frame, size and openings.
//!
//! The frame (paper §3.1, `E`): origin at the start of the wall's axis, moved across the
//! thickness to the face where the material layers start and down to the bottom of the body;
//! x along the axis, y across the thickness (x, y, z right-handed), z up. The wall occupies
//! x ∈ [0, length], y ∈ [0, thickness], z ∈ [0, height]. Lengths:
//! * length: the axis (its chord for a curved or polyline axis; the body's extent without an
//!   axis), checked against the body;
//! * thickness: the sum of the material layers, checked against the body (the body's extent
//!   without layers);
//! * height: the body's extent along z (extrusion depth × its z component for an extrusion);
//!   a clipped top (a gable, a sloped top) is the planes that cut it (`clips`), the height
//!   that of the unclipped body, its apex.
//!
//! Every disagreement is a warning that says what differs and which value was used.

use super::attr::Ent;
use super::material::Layers;
use super::relations::Relations;
use super::shape::{Axis, Body};
use super::Model;
use crate::diagnostic::{Diagnostic, Span};
use crate::elem::codes;
use crate::elem::rep::{ClipPlane, Opening};
use crate::format_length::figure_in_message;
use nalgebra::{Matrix4, Point2, Point3, Vector2, Vector3};

/// Differences below this are floating-point noise, not geometry (mm).
pub const LENGTH_TOLERANCE: f64 = 0.5;

/// An orthonormal frame in world coordinates (mm).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Frame {
    pub origin: Point3<f64>,
    pub x: Vector3<f64>,
    pub y: Vector3<f64>,
    pub z: Vector3<f64>,
}

impl Frame {
    /// World point → frame coordinates.
    pub fn local(&self, p: &Point3<f64>) -> Vector3<f64> {
        let d = p - self.origin;
        Vector3::new(d.dot(&self.x), d.dot(&self.y), d.dot(&self.z))
    }
}

/// An axis-aligned box.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Bounds {
    pub min: Vector3<f64>,
    pub max: Vector3<f64>,
}

impl Bounds {
    pub fn of(points: impl IntoIterator<Item = Vector3<f64>>) -> Option<Bounds> {
        let mut it = points.into_iter();
        let first = it.next()?;
        Some(it.fold(
            Bounds {
                min: first,
                max: first,
            },
            |b, p| Bounds {
                min: b.min.inf(&p),
                max: b.max.sup(&p),
            },
        ))
    }

    pub fn size(&self) -> Vector3<f64> {
        self.max - self.min
    }

    pub fn centre(&self) -> Vector3<f64> {
        (self.min + self.max) / 2.0
    }
}

/// What [`Model::wall`] found.
#[derive(Debug, Clone)]
pub struct WallGeometry {
    pub frame: Frame,
    pub length: f64,
    pub height: f64,
    pub thickness: f64,
    pub openings: Vec<Opening>,
    /// The planes that cut the wall's top, wall-local.
    pub clips: Vec<ClipPlane>,
    pub warnings: Vec<Diagnostic>,
    /// The body's vertices and centre (of its bounding box in the wall's own coordinates),
    /// world mm: what makes this wall another wall's possible reference.
    pub body_world: Vec<Point3<f64>>,
    pub centroid: Point3<f64>,
}

pub const OPENING_TYPES: &[&str] = &["IFCOPENINGELEMENT", "IFCOPENINGSTANDARDCASE"];

impl<'f> Model<'f> {
    /// The frame, size and openings of `wall`, with a warning for each disagreement.
    pub fn wall(&mut self, wall: &Ent<'f>, relations: &Relations) -> Result<WallGeometry, Diagnostic> {
        let has_openings = relations.voids.contains_key(&wall.id());
        let placement = self.object_placement(wall, 5, has_openings)?;
        let [body_rep, axis_rep] = self.representations(wall, ["Body", "Axis"])?;
        let mut body = self
            .checked_body(wall, body_rep.map(|rep| self.body_of(&rep)).transpose()?)
            .map_err(|e| self.explain_parts(e, wall, relations))?;
        let mut warnings = WallWarnings {
            label: WallLabel {
                step: self.step,
                wall: *wall,
                relations,
            },
            at: wall.inst.head_span(),
            list: std::mem::take(&mut body.ignored),
        };

        let axis = axis_rep.map_or(Ok(None), |rep| self.axis_of(&rep))?;
        let line = AxisLine::of(axis.as_ref());
        let extent = Bounds::of(body.vertices().map(|p| line.local(p)))
            .ok_or_else(|| self.no_body(wall, "its body has no solids"))?;
        let length = wall_length(axis.as_ref(), &line, &extent, &mut warnings);
        check_box(&body, &extent, &line, length, &mut warnings);
        let (y_min, thickness) = across_axis(self.layers(wall, relations)?, &extent, &mut warnings);
        let height = extent.size().z;
        // Without an axis the wall starts where its body does.
        let x_start = if line.chord.is_some() { 0.0 } else { extent.min.x };
        let frame = line.frame(&placement, x_start, y_min, extent.min.z);
        let clips = top_clips(&mut body, &placement, &frame, [length, thickness, height]);
        check_clipped(&body, &extent, &mut warnings);
        let openings = self.openings(
            wall,
            &frame,
            [length, thickness, height],
            relations,
            &mut warnings,
        )?;

        let own = Bounds::of(body.vertices().map(|v| v.coords)).expect("the body has vertices");
        Ok(WallGeometry {
            frame,
            length,
            height,
            thickness,
            openings,
            clips,
            warnings: warnings.list,
            body_world: body.vertices().map(|v| placement.transform_point(v)).collect(),
            centroid: placement.transform_point(&Point3::from(own.centre())),
        })
    }

    /// The openings that void `wall`, in the order of their relationships; those that miss it
    /// are left out (with a warning).
    fn openings(
        &mut self,
        wall: &Ent<'f>,
        frame: &Frame,
        size: [f64; 3],
        relations: &Relations,
        warnings: &mut WallWarnings<'_, 'f>,
    ) -> Result<Vec<Opening>, Diagnostic> {
        let mut openings = Vec::new();
        for &(opening_id, rel_id) in relations.voids.get(&wall.id()).map_or(&[][..], Vec::as_slice) {
            if let Some(o) = self.opening(
                opening_id,
                rel_id,
                frame,
                size,
                relations,
                &mut warnings.list,
                &warnings.label,
            )? {
                openings.push(o);
            }
        }
        Ok(openings)
    }

    /// The body, or the error a wall (or opening) without one gets.
    pub fn required_body(&self, element: &Ent<'f>) -> Result<Body, Diagnostic> {
        let body = self.body(element)?;
        self.checked_body(element, body)
    }

    /// `body` if it has a solid with vertices, else the error saying what is missing.
    fn checked_body(&self, element: &Ent<'f>, body: Option<Body>) -> Result<Body, Diagnostic> {
        match body {
            Some(body) if body.solids.iter().any(|s| !s.vertices.is_empty()) => Ok(body),
            Some(_) => Err(self.no_body(
                element,
                "its Body representation has no solid this reader can use",
            )),
            None => Err(self.no_body(element, "it has no Body representation")),
        }
    }

    /// A wall without a body that aggregates parts (an elemented or layered wall): say where
    /// its geometry is.
    fn explain_parts(&self, error: Diagnostic, wall: &Ent<'f>, relations: &Relations) -> Diagnostic {
        match relations.parts.get(&wall.id()) {
            Some(parts) if error.code == codes::NO_BODY => {
                let ids: Vec<String> = parts.iter().map(|(id, _)| format!("#{id}")).collect();
                error.with_hint(format!(
                    "its geometry is in the parts it aggregates ({}); select a part that is a wall, or export the wall as one element",
                    ids.join(", ")
                ))
            }
            _ => error,
        }
    }

    fn no_body(&self, element: &Ent<'f>, why: &str) -> Diagnostic {
        Diagnostic::error(codes::NO_BODY, element.inst.head_span(), format!("{}: {why}", wall_label(element))).with_hint(
            "without a body its size cannot be known; export the element with its 3D geometry (a Body representation)",
        )
    }

    /// One opening as a box in wall-local x and z, clamped to the wall (`size` = length,
    /// thickness, height). `None` (with a warning) if it does not meet the wall at all.
    #[allow(clippy::too_many_arguments)]
    fn opening(
        &mut self,
        opening_id: u32,
        rel_id: u32,
        frame: &Frame,
        size: [f64; 3],
        relations: &Relations,
        warnings: &mut Vec<Diagnostic>,
        wall_label: &WallLabel<'_, 'f>,
    ) -> Result<Option<Opening>, Diagnostic> {
        let opening = super::attr::related(self.step, opening_id, rel_id, 5)?;
        let placement: Matrix4<f64> = self.object_placement(&opening, 5, false)?;
        let body = self.required_body(&opening)?;
        warnings.extend(body.ignored.iter().cloned());
        let local = Bounds::of(
            body.vertices()
                .map(|v| frame.local(&placement.transform_point(v))),
        )
        .ok_or_else(|| self.no_body(&opening, "its body has no vertices"))?;
        let [length, thickness, height] = size;
        let clamp = |lo: f64, hi: f64, max: f64| (lo.max(0.0), hi.min(max));
        let (x_min, x_max) = clamp(local.min.x, local.max.x, length);
        let (y_min, y_max) = clamp(local.min.y, local.max.y, thickness);
        let (z_min, z_max) = clamp(local.min.z, local.max.z, height);
        let label = OpeningLabel(&opening, wall_label);
        if x_max - x_min <= LENGTH_TOLERANCE || y_max - y_min <= 0.0 || z_max - z_min <= LENGTH_TOLERANCE {
            warnings.push(Diagnostic::warning(
                codes::PARTIAL_OPENING,
                opening.inst.head_span(),
                format!("{label} lies outside the wall: it is left out"),
            ));
            return Ok(None);
        }
        if y_min > LENGTH_TOLERANCE || y_max < thickness - LENGTH_TOLERANCE {
            warnings.push(Diagnostic::warning(
                codes::PARTIAL_OPENING,
                opening.inst.head_span(),
                format!(
                    "{label} does not pass through the wall: it spans {} to {} mm of the {} mm thickness \
                     (a recess?); it is reported as a full opening",
                    figure_in_message(y_min),
                    figure_in_message(y_max),
                    figure_in_message(thickness)
                ),
            ));
        }
        let filling = match relations.fills.get(&opening.id()) {
            Some(&(element, fill_rel)) => {
                let element = super::attr::related(self.step, element, fill_rel, 5)?;
                Some(global_id(&element))
            }
            None => None,
        };
        Ok(Some(Opening {
            id: global_id(&opening),
            name: opening.string(2),
            filling,
            x_min,
            x_max,
            z_min,
            z_max,
        }))
    }
}

/// The warnings about one wall, and what they name and point at.
struct WallWarnings<'a, 'f> {
    label: WallLabel<'a, 'f>,
    at: Span,
    list: Vec<Diagnostic>,
}

/// The line the wall's frame follows, in the wall's own coordinates: the chord of its axis
/// from start to end, or (without a usable axis) the placement's x axis.
struct AxisLine {
    chord: Option<(Point2<f64>, Point2<f64>)>,
    start: Point2<f64>,
    direction: Vector2<f64>,
    across: Vector2<f64>,
}

impl AxisLine {
    fn of(axis: Option<&Axis>) -> AxisLine {
        let chord = axis.and_then(|a| {
            let (start, end) = (*a.curve.points.first()?, *a.curve.points.last()?);
            ((end - start).norm() > LENGTH_TOLERANCE).then_some((start, end))
        });
        let (start, direction) = match chord {
            Some((start, end)) => (start, (end - start).normalize()),
            None => (Point2::origin(), Vector2::x()),
        };
        AxisLine {
            chord,
            start,
            direction,
            across: Vector2::new(-direction.y, direction.x),
        }
    }

    /// A point of the wall's own coordinates → (along, across, up) from the line's start.
    #[inline]
    fn local(&self, p: &Point3<f64>) -> Vector3<f64> {
        let d = Point2::new(p.x, p.y) - self.start;
        Vector3::new(d.dot(&self.direction), d.dot(&self.across), p.z)
    }

    /// The world frame whose origin is at (`x`, `y`, `z`) of this line's coordinates.
    fn frame(&self, placement: &Matrix4<f64>, x: f64, y: f64, z: f64) -> Frame {
        let along = Vector3::new(self.direction.x, self.direction.y, 0.0);
        let across = Vector3::new(self.across.x, self.across.y, 0.0);
        let origin = Point3::new(self.start.x, self.start.y, z) + along * x + across * y;
        Frame {
            origin: placement.transform_point(&origin),
            x: placement.transform_vector(&along),
            y: placement.transform_vector(&across),
            z: placement.transform_vector(&Vector3::z()),
        }
    }
}

/// The wall's length: its axis's chord (a warning if the axis bends), else the body's extent
/// along x (a warning: there is no usable axis).
fn wall_length(
    axis: Option<&Axis>,
    line: &AxisLine,
    extent: &Bounds,
    warnings: &mut WallWarnings<'_, '_>,
) -> f64 {
    let label = &warnings.label;
    match (axis, line.chord) {
        (Some(a), Some((s, e))) => {
            if a.curve.curved || !is_straight(&a.curve.points) {
                let developed: f64 = a.curve.points.windows(2).map(|w| (w[1] - w[0]).norm()).sum();
                warnings.list.push(
                    Diagnostic::warning(
                        codes::CURVED_AXIS,
                        a.item,
                        format!(
                            "{label}: its axis is not a straight line (developed length {} mm): the frame follows \
                             the chord from its start to its end, length {} mm",
                            figure_in_message(developed),
                            figure_in_message((e - s).norm())
                        ),
                    )
                    .with_hint("a curved or bent wall cannot be laid as one straight course; split it into straight walls"),
                );
            }
            (e - s).norm()
        }
        _ => {
            warnings.list.push(Diagnostic::warning(
                codes::NO_AXIS,
                warnings.at,
                format!(
                    "{label}: it has no usable Axis representation: the frame follows its placement's x axis and \
                     the length is the body's extent, {} mm",
                    figure_in_message(extent.size().x)
                ),
            ));
            extent.size().x
        }
    }
}

/// Warns when the body is not the straight rectangular box the frame and `length` describe.
fn check_box(
    body: &Body,
    extent: &Bounds,
    line: &AxisLine,
    length: f64,
    warnings: &mut WallWarnings<'_, '_>,
) {
    let differences = box_differences(body, extent, line.chord.map(|_| length));
    if !differences.is_empty() {
        let label = &warnings.label;
        warnings.list.push(
            Diagnostic::warning(
                codes::NOT_A_BOX,
                warnings.at,
                format!(
                    "{label} is not a straight rectangular box: {}; the length used is {} mm ({})",
                    differences.join("; "),
                    figure_in_message(length),
                    if line.chord.is_some() {
                        "the axis"
                    } else {
                        "the body"
                    }
                ),
            )
            .with_hint("mitred or irregular ends: check the wall's ends before laying the end units"),
        );
    }
}

/// How the body differs from a box: ends off the axis (of `axis_length`, when there is an
/// axis), a footprint that is not a rectangle (and no top cut by planes), an extrusion at a
/// slant (neither vertical nor level: a level one sweeps an elevation or a section).
fn box_differences(body: &Body, extent: &Bounds, axis_length: Option<f64>) -> Vec<String> {
    let mut differences = Vec::new();
    if let Some(length) = axis_length {
        if extent.min.x.abs() > LENGTH_TOLERANCE || (extent.max.x - length).abs() > LENGTH_TOLERANCE {
            differences.push(format!(
                "the body spans {} to {} mm along the axis ({} mm), the axis 0 to {} mm",
                figure_in_message(extent.min.x),
                figure_in_message(extent.max.x),
                figure_in_message(extent.size().x),
                figure_in_message(length)
            ));
        }
    }
    let box_volume = extent.size().x * extent.size().y * extent.size().z;
    if let [solid] = body.solids.as_slice() {
        // A top cut by planes (a gable) fills less of its box, as it should.
        let cut_top = !body.clips.is_empty() || solid.faces.iter().any(|f| f.normal.z > 1e-9);
        if let Some(volume) = solid
            .volume
            .filter(|v| !cut_top && *v < box_volume * (1.0 - 1e-6))
        {
            differences.push(format!(
                "its footprint is not a rectangle (the solid fills {:.1} % of its bounding box)",
                100.0 * volume / box_volume
            ));
        }
    }
    if body
        .solids
        .iter()
        .filter_map(|s| s.extrusion)
        .any(|e| e.x.hypot(e.y) > 1e-6 * e.norm() && e.z.abs() > 1e-6 * e.norm())
    {
        differences.push("it is extruded at a slant, not vertically".to_string());
    }
    differences
}

/// The planes that cut the wall's top, in the wall's frame: the half-spaces of its body, else
/// the sloped faces of a body that is one prism over its elevation. A plane that does not cut
/// the box `size` is left out; one that cuts a side or the bottom, not a top, or a body of
/// several solids, goes to `body.unread_cuts` (the box is laid there).
fn top_clips(body: &mut Body, placement: &Matrix4<f64>, frame: &Frame, size: [f64; 3]) -> Vec<ClipPlane> {
    let planes = match body.solids.as_slice() {
        [solid] if body.clips.is_empty() => solid
            .faces
            .iter()
            .filter(|f| f.normal.z > 1e-9)
            .copied()
            .collect(),
        [_] => std::mem::take(&mut body.clips),
        _ if body.clips.is_empty() => Vec::new(),
        _ => {
            body.unread_cuts.push(format!(
                "{} half-space(s) of a body of {} solids",
                body.clips.len(),
                body.solids.len()
            ));
            Vec::new()
        }
    };
    let corners: Vec<[f64; 3]> = (0..8)
        .map(|i| [0, 1, 2].map(|k| if i & (1 << k) == 0 { 0.0 } else { size[k] }))
        .collect();
    let mut clips: Vec<ClipPlane> = Vec::new();
    for plane in planes {
        let Some(world) = plane.transformed(placement) else {
            continue;
        };
        let point = frame.local(&world.point);
        let n = &world.normal;
        let clip = ClipPlane {
            point: point.into(),
            normal: [n.dot(&frame.x), n.dot(&frame.y), n.dot(&frame.z)],
        };
        let beyond = corners.iter().map(|c| clip.beyond(*c));
        let (low, high) = beyond.fold((f64::MAX, f64::MIN), |(lo, hi), b| (lo.min(b), hi.max(b)));
        if high <= LENGTH_TOLERANCE || clips.contains(&clip) {
            continue;
        }
        if clip.normal[2] <= 1e-9 || low >= -LENGTH_TOLERANCE {
            body.unread_cuts.push(format!(
                "a plane with normal ({:.3}, {:.3}, {:.3}) in the wall's frame, which cuts {}",
                clip.normal[0],
                clip.normal[1],
                clip.normal[2],
                if low >= -LENGTH_TOLERANCE {
                    "the whole wall"
                } else {
                    "a side or the bottom, not a top"
                }
            ));
            continue;
        }
        clips.push(clip);
    }
    clips
}

/// Warns when part of the body is cut away in a way not read as clip planes: its box is used.
fn check_clipped(body: &Body, extent: &Bounds, warnings: &mut WallWarnings<'_, '_>) {
    if !body.unread_cuts.is_empty() {
        let label = &warnings.label;
        warnings.list.push(
            Diagnostic::warning(
                codes::CLIPPED_BODY,
                warnings.at,
                format!(
                    "{label}: its body is cut in a way this reader does not read as planes ({}): \
                     the unclipped box is used there, {} mm high",
                    body.unread_cuts.join("; "),
                    figure_in_message(extent.size().z)
                ),
            )
            .with_hint("courses near the cut part would overhang it; lay that part by hand or model the cut as half-spaces on planes"),
        );
    }
}

/// Where the wall starts across the axis, and its thickness: the material layers' (a warning
/// where the body disagrees), else the body's.
fn across_axis(layers: Option<Layers>, extent: &Bounds, warnings: &mut WallWarnings<'_, '_>) -> (f64, f64) {
    let body_thickness = extent.size().y;
    let Some(l) = layers else {
        return (extent.min.y, body_thickness);
    };
    let (low, high) = l.usage.map_or((extent.min.y, extent.min.y + l.thickness), |u| {
        u.span(l.thickness)
    });
    if (l.thickness - body_thickness).abs() > LENGTH_TOLERANCE
        || (low - extent.min.y).abs() > LENGTH_TOLERANCE
        || (high - extent.max.y).abs() > LENGTH_TOLERANCE
    {
        let label = &warnings.label;
        warnings.list.push(Diagnostic::warning(
            codes::THICKNESS_MISMATCH,
            warnings.at,
            format!(
                "{label}: its material layers ({} mm, at {} to {} mm across the axis) and its body ({} mm, at {} to {} mm) \
                 disagree: the layers are used",
                figure_in_message(l.thickness),
                figure_in_message(low),
                figure_in_message(high),
                figure_in_message(body_thickness),
                figure_in_message(extent.min.y),
                figure_in_message(extent.max.y)
            ),
        ));
    }
    (low, l.thickness)
}

/// Are all points on the line through the first and the last (within the tolerance)?
fn is_straight(points: &[Point2<f64>]) -> bool {
    let (Some(&a), Some(&b)) = (points.first(), points.last()) else {
        return true;
    };
    let d = (b - a).normalize();
    points.iter().all(|p| (p - a).perp(&d).abs() <= LENGTH_TOLERANCE)
}

/// The IFC GlobalId (attribute 1 of every IfcRoot), or `#id` if it has none.
pub fn global_id(element: &Ent<'_>) -> String {
    element.string(0).unwrap_or_else(|| format!("#{}", element.id()))
}

/// `'Wall-A' (#44)` or `#44` for messages.
pub fn element_label(element: &Ent<'_>) -> String {
    match element.string(2) {
        Some(name) if !name.is_empty() => format!("'{name}' (#{})", element.id()),
        _ => format!("#{}", element.id()),
    }
}

/// `wall 'Wall-A' (#44) on 'Level 1'`, written only when a message needs it.
struct WallLabel<'a, 'f> {
    step: &'f crate::elem::step::StepFile,
    wall: Ent<'f>,
    relations: &'a Relations,
}

impl std::fmt::Display for WallLabel<'_, '_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}", wall_label(&self.wall))?;
        match self.relations.storey(self.step, self.wall.id()) {
            Some(name) => write!(f, " on '{name}'"),
            None => Ok(()),
        }
    }
}

/// `opening 'O-1' (#70) of wall …`.
struct OpeningLabel<'a, 'b, 'f>(&'a Ent<'f>, &'a WallLabel<'b, 'f>);

impl std::fmt::Display for OpeningLabel<'_, '_, '_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "opening {} of {}", element_label(self.0), self.1)
    }
}

pub fn wall_label(element: &Ent<'_>) -> String {
    let kind = if element.ty().starts_with("IFCWALL") {
        "wall"
    } else if OPENING_TYPES.contains(&element.ty()) {
        "opening"
    } else {
        "element"
    };
    format!("{kind} {}", element_label(element))
}
