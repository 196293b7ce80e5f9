//! The IFC subset (IFC2X3, IFC4, IFC4X3 where the names coincide) and the extraction of one
//! [`ElemRep`] per wall.
//!
//! Decisions (see also [`wall`] and [`reference`]):
//! * Wall ids are IFC GlobalIds; a wall is selected by GlobalId, Name or STEP id (`#44`).
//! * All output lengths and global coordinates are millimetres whatever the file's unit.
//! * Walls come in file order (STEP id), their openings in the order of their voiding
//!   relationships; numbers are rounded to 1 nm (directions to 1e-12) so that the JSON is
//!   stable across platforms.
//! * A wall that cannot be read is an error that names it, and the other walls are still
//!   reported. A wall that is not a straight box is reported with a warning.

pub mod attr;
pub mod material;
pub mod placement;
pub mod reference;
pub mod relations;
pub mod shape;
pub mod units;
pub mod wall;

use crate::diagnostic::{Diagnostic, Severity};
use crate::elem::codes;
use crate::elem::rep::{ElemFile, ElemRep, ElemWarning, Reference, Wall};
use crate::elem::step::{FxHashMap, StepFile};
use crate::format_length::figure_in_message;
use attr::{ent, Ent};
use nalgebra::{Matrix4, Point3, Vector3};
use reference::{candidate_id, Candidate, CandidateIndex};
use relations::Relations;
use wall::{global_id, Bounds};

/// Default distance within which an element touches a wall end (mm).
pub const DEFAULT_TOUCH_TOLERANCE: f64 = 20.0;

/// The wall entity types, in their IFC spelling.
pub const WALL_CLASSES: &[(&str, &str)] = &[
    ("IFCWALL", "IfcWall"),
    ("IFCWALLSTANDARDCASE", "IfcWallStandardCase"),
    ("IFCWALLELEMENTEDCASE", "IfcWallElementedCase"),
];

/// The element types that can be a wall's reference structure (walls too).
pub const REFERENCE_CLASSES: &[(&str, &str)] = &[
    ("IFCCOLUMN", "IfcColumn"),
    ("IFCCOLUMNSTANDARDCASE", "IfcColumnStandardCase"),
    ("IFCSLAB", "IfcSlab"),
    ("IFCSLABSTANDARDCASE", "IfcSlabStandardCase"),
    ("IFCSLABELEMENTEDCASE", "IfcSlabElementedCase"),
    ("IFCMEMBER", "IfcMember"),
    ("IFCMEMBERSTANDARDCASE", "IfcMemberStandardCase"),
];

/// What to extract.
#[derive(Debug, Clone, PartialEq)]
pub struct ExtractOptions {
    /// Only the walls with this GlobalId, Name or STEP id (`#44`).
    pub wall: Option<String>,
    /// Use this element (GlobalId, Name or `#id`) as every wall's reference instead of
    /// searching for one.
    pub reference: Option<String>,
    /// How far (mm) an element's face may be from a wall end and still touch it.
    pub touch_tolerance: f64,
}

impl Default for ExtractOptions {
    fn default() -> Self {
        ExtractOptions {
            wall: None,
            reference: None,
            touch_tolerance: DEFAULT_TOUCH_TOLERANCE,
        }
    }
}

/// The walls that could be read, and every diagnostic (errors for walls that could not).
#[derive(Debug, Clone)]
pub struct Extraction {
    pub elem: ElemFile,
    pub diagnostics: Vec<Diagnostic>,
}

impl Extraction {
    pub fn has_errors(&self) -> bool {
        self.diagnostics.iter().any(Diagnostic::is_error)
    }
}

/// Why nothing could be extracted.
#[derive(Debug, Clone, PartialEq)]
pub enum ExtractError {
    /// The model as a whole is unreadable (an unknown schema).
    Input(Box<Diagnostic>),
    /// `--wall` matched nothing; `available` lists the walls there are.
    NoSuchWall { query: String, available: Vec<String> },
    /// `--reference` matched no element.
    NoSuchReference { query: String },
}

/// The reading context: the file, its unit and the placement cache.
pub struct Model<'f> {
    pub step: &'f StepFile,
    /// One file length unit in mm.
    pub mm: f64,
    /// One file plane-angle unit in radians.
    pub angle_rad: f64,
    placements: FxHashMap<u32, Matrix4<f64>>,
    /// Scratch space of [`Model::object_placement`].
    placement_chain: Vec<Ent<'f>>,
    /// Normalised IfcDirections.
    directions: IdCache<Vector3<f64>>,
    /// Total thickness of IfcMaterialLayerSets (mm).
    layer_sums: IdCache<f64>,
}

/// A direct-mapped cache by instance id: fixed size, for the few instances (directions, layer
/// sets) that thousands of others share; a miss just decodes again.
pub struct IdCache<T: Copy>(Box<[std::cell::Cell<(u32, T)>]>);

impl<T: Copy + Default> IdCache<T> {
    fn new() -> Self {
        IdCache(
            (0..256)
                .map(|_| std::cell::Cell::new((u32::MAX, T::default())))
                .collect(),
        )
    }

    pub fn get(&self, id: u32) -> Option<T> {
        let (cached, value) = self.0[id as usize % self.0.len()].get();
        (cached == id).then_some(value)
    }

    pub fn set(&self, id: u32, value: T) {
        self.0[id as usize % self.0.len()].set((id, value));
    }
}

/// `IFC4`, `IFC2X3` or `IFC4X3` for the schema names we read, with their addenda.
pub fn schema_family(name: &str) -> Option<&'static str> {
    let upper = name.to_ascii_uppercase();
    if upper.starts_with("IFC2X3") {
        Some("IFC2X3")
    } else if upper.starts_with("IFC4X3") {
        Some("IFC4X3")
    } else if upper == "IFC4" || upper.starts_with("IFC4_") {
        Some("IFC4")
    } else {
        None
    }
}

/// Extracts the walls of `step`.
pub fn extract(step: &StepFile, options: &ExtractOptions) -> Result<Extraction, ExtractError> {
    let schema = known_schema(step)?;
    let mut diagnostics = Vec::new();
    let units = units::project_units(step, &mut diagnostics).map_err(|e| ExtractError::Input(Box::new(e)))?;
    warn_of_complex_instances(step, &mut diagnostics);
    let relations = Relations::read(step, &mut diagnostics);
    let mut model = Model::new(step, &units);
    let walls = selected_walls(step, options.wall.as_deref(), &mut diagnostics)?;
    let mut extracted = model.extract_walls(&walls, &relations, &mut diagnostics);
    let connections = connections(step, &relations, &extracted.reps);
    // What the walls needed is not needed for their references: free it before the peak.
    drop(walls);
    drop(relations);
    let index = model.reference_index(&mut diagnostics, &mut extracted);
    let chosen = chosen_reference(&index, options)?;
    extracted.attach_references(step, &index, chosen.as_ref(), options.touch_tolerance);
    let ExtractedWalls { mut reps, notes, .. } = extracted;
    reps.iter_mut().for_each(round);
    let warnings = elem_warnings(step, &mut diagnostics, notes);
    Ok(Extraction {
        elem: ElemFile {
            schema: schema.to_string(),
            length_unit_m: units.length_m,
            walls: reps,
            warnings,
            connections,
        },
        diagnostics,
    })
}

/// The model's connections between walls that were read, by GlobalId: one whose element is
/// not a wall read here (a column, a wall left out) is not the wall graph's.
fn connections(step: &StepFile, relations: &Relations, reps: &[ElemRep]) -> Vec<crate::elem::Connection> {
    if relations.path_connections.is_empty() {
        return Vec::new();
    }
    let read: std::collections::HashSet<&str> = reps.iter().map(|r| r.wall.id.as_str()).collect();
    let id_of = |id: u32| attr::ent(step, id, None).ok().map(|e| wall::global_id(&e));
    relations
        .path_connections
        .iter()
        .filter_map(|(relating, related, relating_end, related_end)| {
            let (a, b) = (id_of(*relating)?, id_of(*related)?);
            (read.contains(a.as_str()) && read.contains(b.as_str())).then(|| crate::elem::Connection {
                relating: a,
                related: b,
                relating_end: crate::elem::ConnectionEnd::of_step(relating_end.as_deref()),
                related_end: crate::elem::ConnectionEnd::of_step(related_end.as_deref()),
            })
        })
        .collect()
}

/// The schema family of `step`, or the error that the reader does not know it.
fn known_schema(step: &StepFile) -> Result<&'static str, ExtractError> {
    schema_family(step.schema()).ok_or_else(|| {
        ExtractError::Input(Box::new(
            Diagnostic::error(
                codes::UNKNOWN_SCHEMA,
                step.schema_span(),
                format!("the schema `{}` is not one this reader knows", step.schema()),
            )
            .with_hint("IFC2X3, IFC4 and IFC4X3 models are read; export the model in one of them"),
        ))
    })
}

/// One warning for all the complex instances, which the reader skips.
fn warn_of_complex_instances(step: &StepFile, diagnostics: &mut Vec<Diagnostic>) {
    if let Some(first) = step.complex_instances().next() {
        let count = step.complex_instances().count();
        diagnostics.push(
            Diagnostic::warning(
                codes::COMPLEX_SKIPPED,
                first.head_span(),
                format!("{count} complex instance(s) `#n=(A(…)B(…))` skipped: none is needed to read walls, openings or references"),
            )
            .with_hint("walls, openings or units written as complex instances would be reported as errors where used"),
        );
    }
}

/// The walls `query` (`--wall`) selects, all without one; the error lists every wall when it
/// selects none.
fn selected_walls<'f>(
    step: &'f StepFile,
    query: Option<&str>,
    diagnostics: &mut Vec<Diagnostic>,
) -> Result<Vec<Ent<'f>>, ExtractError> {
    let wall_names: Vec<&str> = WALL_CLASSES.iter().map(|c| c.0).collect();
    let mut walls = Vec::new();
    let mut available = Vec::new();
    for inst in step.instances_of(&wall_names) {
        let wall = match ent(step, inst.id, None) {
            Ok(w) => w,
            Err(e) => {
                diagnostics.push(e);
                continue;
            }
        };
        // Without `--wall` every wall is wanted, and nothing is listed.
        if let Some(q) = query {
            let id = global_id(&wall);
            let name = wall.string(2);
            let selected =
                q == id || name.as_deref() == Some(q) || q.strip_prefix('#') == Some(&inst.id.to_string());
            available.push(match &name {
                Some(n) => format!("{id} ({n}, #{})", inst.id),
                None => format!("{id} (#{})", inst.id),
            });
            if !selected {
                continue;
            }
        }
        walls.push(wall);
    }
    match query {
        Some(query) if walls.is_empty() => Err(ExtractError::NoSuchWall {
            query: query.to_string(),
            available,
        }),
        _ => Ok(walls),
    }
}

/// The walls read: each one's ElemRep, and its step id, frame and size; each one as a
/// reference candidate (from the geometry just computed); the warnings about them, with the
/// wall's GlobalId and step id.
struct ExtractedWalls {
    reps: Vec<ElemRep>,
    placed: Vec<(u32, wall::Frame, [f64; 3])>,
    candidates: Vec<Candidate>,
    notes: Vec<(Diagnostic, Option<String>, u32)>,
}

impl ExtractedWalls {
    /// Each wall's reference: the `chosen` one (a warning where it does not touch the wall),
    /// else the structure that touches an end of it.
    fn attach_references(
        &mut self,
        step: &StepFile,
        index: &CandidateIndex,
        chosen: Option<&Candidate>,
        tolerance: f64,
    ) {
        for (rep, &(step_id, ref frame, size)) in self.reps.iter_mut().zip(&self.placed) {
            rep.reference = match chosen {
                Some(c) => c.against(frame, size, tolerance).map(|(r, touching)| {
                    if !touching {
                        let d = Diagnostic::warning(
                            codes::REFERENCE_NOT_TOUCHING,
                            step.get(c.step_id).map_or(Default::default(), |i| i.head_span()),
                            format!(
                                "the chosen reference {} does not touch an end of wall {} within {} mm (its nearest face is {} mm from the end)",
                                c.global_id,
                                rep.wall.id,
                                figure_in_message(tolerance),
                                figure_in_message(r.offset)
                            ),
                        );
                        self.notes.push((d, Some(rep.wall.id.clone()), step_id));
                    }
                    r
                }),
                None => index.touching(step_id, frame, size, tolerance),
            };
        }
    }
}

/// The reference `--reference` chooses for every wall, if given; the error if it matches none.
fn chosen_reference(
    index: &CandidateIndex,
    options: &ExtractOptions,
) -> Result<Option<Candidate>, ExtractError> {
    options
        .reference
        .as_ref()
        .map(|query| {
            index
                .find(query)
                .cloned()
                .ok_or_else(|| ExtractError::NoSuchReference { query: query.clone() })
        })
        .transpose()
}

/// The warnings of the ElemFile: the model's, then those about each wall (which join
/// `diagnostics`).
fn elem_warnings(
    step: &StepFile,
    diagnostics: &mut Vec<Diagnostic>,
    notes: Vec<(Diagnostic, Option<String>, u32)>,
) -> Vec<ElemWarning> {
    let mut warnings: Vec<ElemWarning> = diagnostics
        .iter()
        .filter(|d| d.severity == Severity::Warning)
        .map(|d| elem_warning(step, d, None, None))
        .collect();
    for (d, wall, entity) in notes {
        warnings.push(elem_warning(step, &d, wall, Some(entity)));
        diagnostics.push(d);
    }
    warnings
}

fn elem_warning(step: &StepFile, d: &Diagnostic, wall: Option<String>, entity: Option<u32>) -> ElemWarning {
    let entity = entity.or_else(|| {
        let text = d.span.and_then(|span| step.bytes().get(span.start..span.end))?;
        let digits: String = text
            .strip_prefix(b"#")?
            .iter()
            .take_while(|b| b.is_ascii_digit())
            .map(|&b| char::from(b))
            .collect();
        digits.parse().ok()
    });
    ElemWarning {
        code: d.code.to_string(),
        message: d.message.clone(),
        wall,
        entity: entity.map(|id| format!("#{id}")),
        line: d.span.map(|span| step.line_of(span.start)),
    }
}

fn class_name(table: &[(&str, &'static str)], step_name: &str) -> &'static str {
    table
        .iter()
        .find(|c| c.0 == step_name)
        .map_or("IfcProduct", |c| c.1)
}

/// The ElemRep of a wall on `storey`; takes the openings out of `g`.
fn wall_rep(wall: &Ent<'_>, storey: Option<String>, g: &mut wall::WallGeometry) -> ElemRep {
    ElemRep {
        wall: Wall {
            id: global_id(wall),
            name: wall.string(2),
            ifc_class: class_name(WALL_CLASSES, wall.ty()).to_string(),
            storey,
            origin: g.frame.origin.coords.into(),
            x_axis: g.frame.x.into(),
            y_axis: g.frame.y.into(),
            z_axis: g.frame.z.into(),
            length: g.length,
            height: g.height,
            thickness: g.thickness,
        },
        openings: std::mem::take(&mut g.openings),
        reference: None,
        clips: std::mem::take(&mut g.clips),
    }
}

impl<'f> Model<'f> {
    pub(crate) fn new(step: &'f StepFile, units: &units::Units) -> Self {
        Model {
            step,
            mm: units.mm(),
            angle_rad: units.angle_rad,
            placements: FxHashMap::default(),
            placement_chain: Vec::new(),
            directions: IdCache::new(),
            layer_sums: IdCache::new(),
        }
    }

    /// Reads each wall; one that cannot be read is an error in `diagnostics`.
    fn extract_walls(
        &mut self,
        walls: &[Ent<'f>],
        relations: &Relations,
        diagnostics: &mut Vec<Diagnostic>,
    ) -> ExtractedWalls {
        // Sized for every wall up front: growing them would copy them, at the peak of memory.
        let mut extracted = ExtractedWalls {
            reps: Vec::with_capacity(walls.len()),
            placed: Vec::with_capacity(walls.len()),
            candidates: Vec::with_capacity(walls.len()),
            notes: Vec::new(),
        };
        for wall in walls {
            match self.wall(wall, relations) {
                Ok(mut geometry) => {
                    let storey = relations.storey(self.step, wall.id());
                    let rep = wall_rep(wall, storey, &mut geometry);
                    if let Err(why) = crate::elem::json::check(&rep) {
                        diagnostics.push(
                            Diagnostic::error(
                                codes::UNLAYABLE_WALL,
                                wall.inst.head_span(),
                                format!("{}: {why}; no layout can be made for it, so it is left out", wall::wall_label(wall)),
                            )
                            .with_hint("check the wall's placement, profile and extrusion depth, and the model's length unit"),
                        );
                        continue;
                    }
                    for w in &geometry.warnings {
                        extracted
                            .notes
                            .push((w.clone(), Some(rep.wall.id.clone()), wall.id()));
                    }
                    let ids = (wall.id(), rep.wall.id.clone(), rep.wall.name.clone());
                    let class = class_name(WALL_CLASSES, wall.ty());
                    let vertices = std::mem::take(&mut geometry.body_world);
                    extracted.candidates.extend(Candidate::new(
                        ids,
                        class,
                        vertices,
                        geometry.centroid,
                        geometry.frame.x,
                    ));
                    let size = [geometry.length, geometry.thickness, geometry.height];
                    extracted.reps.push(rep);
                    extracted.placed.push((wall.id(), geometry.frame, size));
                }
                Err(e) => diagnostics.push(e),
            }
        }
        extracted
    }

    /// Every reference candidate: the other elements read now, the extracted walls as they
    /// were read (taken out of `extracted`); by step id.
    fn reference_index(
        &mut self,
        diagnostics: &mut Vec<Diagnostic>,
        extracted: &mut ExtractedWalls,
    ) -> CandidateIndex {
        let placed = &extracted.placed;
        let mut candidates = self.candidates(diagnostics, |id| {
            placed.binary_search_by_key(&id, |e| e.0).is_ok()
        });
        candidates.append(&mut extracted.candidates);
        candidates.sort_by_key(|c| c.step_id);
        CandidateIndex::new(candidates)
    }

    /// Every element that could be a reference (but those `known` already), in world
    /// coordinates. One that cannot be read is reported as a warning (it is only a candidate)
    /// and left out.
    fn candidates(
        &mut self,
        diagnostics: &mut Vec<Diagnostic>,
        known: impl Fn(u32) -> bool,
    ) -> Vec<Candidate> {
        let names: Vec<&str> = WALL_CLASSES
            .iter()
            .chain(REFERENCE_CLASSES)
            .map(|c| c.0)
            .collect();
        let mut out = Vec::new();
        for inst in self.step.instances_of(&names).filter(|i| !known(i.id)) {
            match self.candidate(inst.id) {
                Ok(Some(c)) => out.push(c),
                Ok(None) => {}
                Err(mut e) if !inst.type_name.starts_with("IFCWALL") => {
                    e.severity = Severity::Warning;
                    e.message = format!("not considered as a reference structure: {}", e.message);
                    diagnostics.push(e);
                }
                // A wall's own error is already reported by its extraction.
                Err(_) => {}
            }
        }
        out
    }

    fn candidate(&mut self, id: u32) -> Result<Option<Candidate>, crate::diagnostic::Diagnostic> {
        let element = ent(self.step, id, None)?;
        let Some(body) = self.body(&element)? else {
            return Ok(None);
        };
        let placement = self.object_placement(&element, 5, false)?;
        let own = Bounds::of(body.vertices().map(|v| v.coords));
        let Some(own) = own else { return Ok(None) };
        let centroid = placement.transform_point(&Point3::from(own.centre()));
        let is_wall = element.ty().starts_with("IFCWALL");
        let local_axis = if is_wall {
            self.axis(&element)?
                .and_then(|a| {
                    let (s, e) = (*a.curve.points.first()?, *a.curve.points.last()?);
                    let d = e - s;
                    (d.norm() > 0.0).then(|| Vector3::new(d.x, d.y, 0.0).normalize())
                })
                .unwrap_or(Vector3::x())
        } else {
            body.solids
                .iter()
                .find_map(|s| s.extrusion)
                .filter(|e| e.norm() > 0.0)
                .map_or(Vector3::z(), |e| e.normalize())
        };
        let axis = placement.transform_vector(&local_axis).normalize();
        let vertices = body.vertices().map(|v| placement.transform_point(v)).collect();
        let class = class_name(
            if is_wall { WALL_CLASSES } else { REFERENCE_CLASSES },
            element.ty(),
        );
        Ok(Candidate::new(
            candidate_id(&element),
            class,
            vertices,
            centroid,
            axis,
        ))
    }
}

/// Lengths rounded to 1e-6 mm, directions to 1e-12, −0 written as 0: stable output.
fn round(rep: &mut ElemRep) {
    let len = |x: &mut f64| *x = round_to(*x, 1e6);
    let dir = |v: &mut [f64; 3]| v.iter_mut().for_each(|x| *x = round_to(*x, 1e12));
    let w = &mut rep.wall;
    w.origin.iter_mut().for_each(len);
    dir(&mut w.x_axis);
    dir(&mut w.y_axis);
    dir(&mut w.z_axis);
    [&mut w.length, &mut w.height, &mut w.thickness]
        .into_iter()
        .for_each(len);
    for o in &mut rep.openings {
        [&mut o.x_min, &mut o.x_max, &mut o.z_min, &mut o.z_max]
            .into_iter()
            .for_each(len);
    }
    for c in &mut rep.clips {
        c.point.iter_mut().for_each(len);
        dir(&mut c.normal);
    }
    if let Some(Reference {
        centroid,
        axis,
        offset,
        face_x,
        ..
    }) = &mut rep.reference
    {
        centroid.iter_mut().for_each(len);
        dir(axis);
        len(offset);
        len(face_x);
    }
}

fn round_to(x: f64, per_unit: f64) -> f64 {
    let r = (x * per_unit).round() / per_unit;
    if r == 0.0 {
        0.0
    } else {
        r
    }
}
