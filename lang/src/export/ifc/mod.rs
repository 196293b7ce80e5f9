//! The laid units written back into the IFC model they were planned for: the input's bytes
//! kept as they are, its header naming asmrep, and new instances appended before the DATA
//! section's `ENDSEC;`, numbered after the input's largest id.
//!
//! Per compiled wall (found by the spec's wall GlobalId, and checked to be the wall the spec
//! was compiled against):
//! * an `IfcRelAggregates` from the wall to one `IfcBuildingElementPart` per unit, in laying
//!   order (IFC4 and IFC4X3: `PredefinedType` USERDEFINED; IFC2X3 has no such attribute), its
//!   `ObjectType` the unit's kind: `brick`, `cut brick`, `closer` (a cut whose cut is a
//!   closer), `lintel`; its `Name` the unit id;
//! * each part placed by an `IfcLocalPlacement` relative to the wall's own placement, its body
//!   an `IfcMappedItem` of one `IfcRepresentationMap` per distinct size (an
//!   `IfcExtrudedAreaSolid` of an `IfcRectangleProfileDef`, centred on the unit), in the
//!   context of the wall's own body;
//! * a property set `asmrep_Unit` per part (`Id`, `Course`, `Kind`, `Cut`, `CutLength`,
//!   `SequenceIndex`); the values parts share (a course, a kind) are written once;
//! * with [`IfcOptions::tasks`] (IFC4 and later), the laying order as one `IfcTask` per unit
//!   assigned its part, consecutive tasks linked by `IfcRelSequence` FINISH_START.
//!
//! Then one `IfcMaterial` per material of the rules (`block.material`, `lintel.material`) with
//! one `IfcRelAssociatesMaterial` listing its parts. GlobalIds are derived from the wall's
//! GlobalId and the unit id ([`guid`]), lengths written in the model's length unit rounded to
//! 1 µm, directions to 1e-9: the same spec and model give the same bytes.

pub mod guid;
pub mod step;

use crate::codes::Code;
use crate::compile::Cut;
use crate::diagnostic::{Diagnostic, Span};
use crate::elem::ifc::attr::{ent, Ent};
use crate::elem::ifc::wall::global_id;
use crate::elem::ifc::{self, ExtractError, ExtractOptions, Model, WALL_CLASSES};
use crate::elem::step::{StepFile, Value};
use crate::elem::ElemRep;
use crate::export::{cut_length, in_sequence};
use crate::spec::{SpecKind, SpecUnit, TaskSpec};
use nalgebra::{Matrix3, Matrix4, Quaternion, UnitQuaternion, Vector3};
use std::collections::HashMap;
use std::io::{self, Write};
use step::StepWriter;

/// The property set's name: `Pset_` is reserved for buildingSMART's own sets.
pub const PSET_NAME: &str = "asmrep_Unit";

/// How far (m) a spec's wall may be from the model's and still be that wall: the spec rounds
/// to 1 µm, so anything this far is another model, or the model changed since.
const WALL_TOLERANCE_M: f64 = 0.001;
/// How far (m) a unit's `position` may be from the centre of its `local` box in the wall frame.
const UNIT_TOLERANCE_M: f64 = 1e-5;

#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct IfcOptions {
    /// Also write the laying order as IfcTasks linked by IfcRelSequence.
    pub tasks: bool,
}

/// Why nothing can be written.
#[derive(Debug, Clone, PartialEq)]
pub enum IfcError {
    /// The model itself: unreadable, or a schema or wall we cannot write to (a diagnostic with
    /// a span into the model).
    Model(Box<Diagnostic>),
    /// Spec number `spec` (0-based, in the order given) does not fit the model (a diagnostic
    /// without a span).
    Spec {
        spec: usize,
        diagnostic: Box<Diagnostic>,
    },
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Schema {
    Ifc2x3,
    /// IFC4 and IFC4X3: the attributes written here are the same in both.
    Ifc4,
}

/// A checked export, ready to write.
pub struct IfcExport<'a> {
    step: &'a StepFile,
    schema: Schema,
    options: IfcOptions,
    /// One file length unit in mm.
    mm: f64,
    /// Decimals of a length in file units that give 1 µm.
    decimals: i32,
    walls: Vec<WallPlan<'a>>,
}

/// One spec's wall in the model.
struct WallPlan<'a> {
    spec: &'a TaskSpec,
    wall: u32,
    /// The wall's OwnerHistory as written (`#5` or `$`), for every instance about it.
    owner_history: &'a [u8],
    /// The wall's ObjectPlacement, which the parts are placed relative to.
    placement: Option<u32>,
    /// World (mm) → the wall placement's coordinates (mm).
    to_wall: Matrix4<f64>,
    /// The wall body's representation context.
    context: u32,
}

/// Checks `specs` against `step` and plans the export.
pub fn prepare<'a>(
    step: &'a StepFile,
    specs: &'a [TaskSpec],
    options: IfcOptions,
) -> Result<IfcExport<'a>, IfcError> {
    let schema = match ifc::schema_family(step.schema()) {
        Some("IFC2X3") => Schema::Ifc2x3,
        Some(_) => Schema::Ifc4,
        None => {
            return Err(model_error(
                step.schema_span(),
                format!("the schema `{}` is not one this export writes", step.schema()),
                "IFC2X3, IFC4 and IFC4X3 models are written; export the model in one of them",
            ))
        }
    };
    if options.tasks && schema == Schema::Ifc2x3 {
        return Err(model_error(
            step.schema_span(),
            "--tasks writes IfcTask and IfcRelSequence as IFC4 defines them; this model is IFC2X3".into(),
            "leave out --tasks for an IFC2X3 model, or export the model as IFC4",
        ));
    }
    if step.layout().data_end.is_none() {
        return Err(model_error(
            Span::at(0),
            "the model has no DATA section to add the units to".into(),
            "an IFC model holds its entities in a `DATA;` … `ENDSEC;` section",
        ));
    }
    let mut warnings = Vec::new();
    let units = ifc::units::project_units(step, &mut warnings).map_err(|d| IfcError::Model(Box::new(d)))?;
    let walls = model_walls(step, specs)?;
    let entities = wall_entities(step, specs)?;
    let mut model = Model::new(step, &units);
    let mut plans = Vec::with_capacity(specs.len());
    for (index, spec) in specs.iter().enumerate() {
        let id = &spec.source.wall_id;
        if let Some(first) = specs[..index].iter().position(|s| &s.source.wall_id == id) {
            return Err(spec_error(
                index,
                Code::E0902,
                format!(
                    "wall {id} is laid by spec {} already: its units would be written twice",
                    first + 1
                ),
                "give one spec per wall".into(),
            ));
        }
        let Some(rep) = walls.get(id.as_str()) else {
            let mut known: Vec<&str> = walls.keys().map(String::as_str).collect();
            known.sort_unstable();
            return Err(spec_error(
                index,
                Code::E0902,
                format!("the model has no wall {id} (the spec's wall)"),
                format!(
                    "give the model the spec was compiled from ({}); this model's walls: {}",
                    spec.source.model,
                    listed(&known)
                ),
            ));
        };
        check_wall(index, spec, rep)?;
        check_units(index, spec)?;
        // The extraction read it, so its instance is there.
        let Some(wall) = entities.get(id.as_str()) else {
            return Err(model_error(
                Span::at(0),
                format!("wall {id} cannot be found again"),
                "the model is malformed",
            ));
        };
        plans.push(plan_wall(&mut model, spec, wall)?);
    }
    let mm = units.mm();
    Ok(IfcExport {
        step,
        schema,
        options,
        mm,
        decimals: (3.0 + mm.log10()).ceil().clamp(0.0, 12.0) as i32,
        walls: plans,
    })
}

fn model_error(span: Span, message: String, hint: &str) -> IfcError {
    IfcError::Model(Box::new(
        Diagnostic::error(Code::E0901, span, message).with_hint(hint.to_string()),
    ))
}

fn spec_error(spec: usize, code: Code, message: String, hint: String) -> IfcError {
    IfcError::Spec {
        spec,
        diagnostic: Box::new(Diagnostic::error(code, None, message).with_hint(hint)),
    }
}

/// At most ten ids, then how many more.
fn listed(ids: &[&str]) -> String {
    let mut text = ids.iter().take(10).copied().collect::<Vec<_>>().join(", ");
    if ids.len() > 10 {
        text.push_str(&format!(" and {} more", ids.len() - 10));
    }
    if ids.is_empty() {
        text.push_str("none");
    }
    text
}

/// The model's walls as the ElemRep extraction reads them, by GlobalId: one spec's only, or
/// every wall for several.
fn model_walls(step: &StepFile, specs: &[TaskSpec]) -> Result<HashMap<String, ElemRep>, IfcError> {
    let options = ExtractOptions {
        wall: match specs {
            [one] => Some(one.source.wall_id.clone()),
            _ => None,
        },
        ..ExtractOptions::default()
    };
    let extraction = match ifc::extract(step, &options) {
        Ok(extraction) => extraction,
        Err(ExtractError::Input(d)) => return Err(IfcError::Model(d)),
        Err(ExtractError::NoSuchWall { query, available }) => {
            return Err(spec_error(
                0,
                Code::E0902,
                format!("the model has no wall {query} (the spec's wall)"),
                format!(
                    "give the model the spec was compiled from ({}); this model's walls: {}",
                    specs[0].source.model,
                    listed(&available.iter().map(String::as_str).collect::<Vec<_>>())
                ),
            ))
        }
        // No reference is asked for, so none can be missing: the model is what is wrong.
        Err(ExtractError::NoSuchReference { query }) => {
            return Err(model_error(
                Span::at(0),
                format!("no reference {query}"),
                "the model is malformed",
            ))
        }
    };
    let walls: HashMap<String, ElemRep> = extraction
        .elem
        .walls
        .into_iter()
        .map(|w| (w.wall.id.clone(), w))
        .collect();
    // A wall that is there but could not be read: its error says why.
    if let Some(unread) = specs.iter().find(|s| !walls.contains_key(&s.source.wall_id)) {
        if let Some(mut error) = extraction
            .diagnostics
            .into_iter()
            .find(|d| d.is_error() && d.message.contains(unread.source.wall_id.as_str()))
        {
            error.message = format!("the spec's wall cannot be read: {}", error.message);
            return Err(IfcError::Model(Box::new(error)));
        }
    }
    Ok(walls)
}

/// The spec's wall is the model's: same frame and size within [`WALL_TOLERANCE_M`].
fn check_wall(index: usize, spec: &TaskSpec, rep: &ElemRep) -> Result<(), IfcError> {
    let (s, m) = (&spec.wall, &rep.wall);
    let off = |what: &str, spec_value: String, model_value: String| {
        spec_error(
            index,
            Code::E0903,
            format!(
                "wall {} is not the spec's: its {what} is {model_value} in the model and {spec_value} in the spec",
                s.id
            ),
            format!(
                "the spec was compiled from another model or the model changed since ({}): compile the rules against this model again",
                spec.source.model
            ),
        )
    };
    let point = |p: [f64; 3], scale: f64| {
        format!(
            "({:.4}, {:.4}, {:.4}) m",
            p[0] * scale,
            p[1] * scale,
            p[2] * scale
        )
    };
    let distance = (0..3)
        .map(|i| (s.origin[i] - m.origin[i] / 1000.0).powi(2))
        .sum::<f64>()
        .sqrt();
    if distance > WALL_TOLERANCE_M {
        return Err(off("origin", point(s.origin, 1.0), point(m.origin, 0.001)));
    }
    for (name, a, b) in [("x axis", s.x_axis, m.x_axis), ("z axis", s.z_axis, m.z_axis)] {
        let dot: f64 = (0..3).map(|i| a[i] * b[i]).sum();
        if dot < 1.0 - 1e-6 {
            return Err(off(
                name,
                point(a, 1.0).replace(" m", ""),
                point(b, 1.0).replace(" m", ""),
            ));
        }
    }
    for (name, a, b) in [
        ("length", s.length, m.length),
        ("height", s.height, m.height),
        ("thickness", s.thickness, m.thickness),
    ] {
        if (a - b / 1000.0).abs() > WALL_TOLERANCE_M {
            return Err(off(name, format!("{a} m"), format!("{} m", b / 1000.0)));
        }
    }
    Ok(())
}

/// A unit's pose in the wall frame: its `local` box centre, and its rotation in the wall
/// (stretcher, header, …).
struct Pose {
    centre: Vector3<f64>,
    rotation: Matrix3<f64>,
}

fn wall_rotation(spec: &TaskSpec) -> Matrix3<f64> {
    let w = &spec.wall;
    Matrix3::from_columns(&[w.x_axis.into(), w.y_axis.into(), w.z_axis.into()])
}

/// The unit in the wall frame (m), from its `local` box and its world orientation.
fn pose_in_wall(frame: &Matrix3<f64>, unit: &SpecUnit) -> Pose {
    let b = &unit.local;
    let [x, y, z, w] = unit.orientation;
    let world = UnitQuaternion::from_quaternion(Quaternion::new(w, x, y, z));
    Pose {
        centre: Vector3::new(
            (b.x_min + b.x_max) / 2.0,
            (b.y_min + b.y_max) / 2.0,
            (b.z_min + b.z_max) / 2.0,
        ),
        // A unit lies along or across the wall (its facing): the entries are 0 and ±1 but for
        // the quaternion's rounding, which would otherwise show in every direction written.
        rotation: (frame.transpose() * world.to_rotation_matrix().into_inner()).map(|v| {
            if (v - v.round()).abs() < 1e-6 {
                v.round()
            } else {
                v
            }
        }),
    }
}

/// Each unit's `local` box agrees with its world `position`, `orientation` and `size`: a spec
/// edited by hand is refused rather than written wrong.
fn check_units(index: usize, spec: &TaskSpec) -> Result<(), IfcError> {
    let frame = wall_rotation(spec);
    let origin = Vector3::from(spec.wall.origin);
    for unit in &spec.units {
        let pose = pose_in_wall(&frame, unit);
        let world = origin + frame * pose.centre;
        let extent = pose.rotation.abs() * Vector3::from(unit.size);
        let b = &unit.local;
        let boxed = Vector3::new(b.x_max - b.x_min, b.y_max - b.y_min, b.z_max - b.z_min);
        let position_off = (world - Vector3::from(unit.position)).norm();
        let size_off = (extent - boxed).abs().max();
        if position_off > UNIT_TOLERANCE_M || size_off > UNIT_TOLERANCE_M {
            return Err(spec_error(
                index,
                Code::E0904,
                format!(
                    "unit {}: its local box does not agree with its position, orientation and size ({:.6} m and {:.6} m off)",
                    unit.id, position_off, size_off
                ),
                "the spec was edited by hand: compile it again (`asmc verify` tells what else is wrong)".into(),
            ));
        }
    }
    Ok(())
}

/// The model's wall instances by GlobalId, those the specs name only.
fn wall_entities<'f>(step: &'f StepFile, specs: &[TaskSpec]) -> Result<HashMap<String, Ent<'f>>, IfcError> {
    let wanted: std::collections::HashSet<&str> = specs.iter().map(|s| s.source.wall_id.as_str()).collect();
    let names: Vec<&str> = WALL_CLASSES.iter().map(|c| c.0).collect();
    let mut walls = HashMap::with_capacity(wanted.len());
    for inst in step.instances_of(&names) {
        let wall = ent(step, inst.id, None).map_err(|d| IfcError::Model(Box::new(d)))?;
        let id = global_id(&wall);
        if wanted.contains(id.as_str()) {
            walls.insert(id, wall);
        }
    }
    Ok(walls)
}

fn plan_wall<'a>(
    model: &mut Model<'a>,
    spec: &'a TaskSpec,
    wall: &Ent<'a>,
) -> Result<WallPlan<'a>, IfcError> {
    let error = |d: Diagnostic| IfcError::Model(Box::new(d));
    let placement = wall.opt_ref(5, "ObjectPlacement").map_err(error)?;
    let world = model.object_placement(wall, 5, false).map_err(error)?;
    let to_wall = world.try_inverse().ok_or_else(|| {
        model_error(
            wall.attr_span(5),
            format!("the placement of wall {} cannot be inverted", spec.source.wall_id),
            "the wall's placement axes are degenerate; the file is broken",
        )
    })?;
    let body = model.representation(wall, "Body").map_err(error)?;
    let own = match body {
        Some(rep) => rep.opt_ref(0, "ContextOfItems").map_err(error)?,
        None => None,
    };
    let context = match own {
        Some(context) => context,
        _ => body_context(model.step).ok_or_else(|| {
            model_error(
                wall.inst.head_span(),
                format!(
                    "wall {} has no Body representation and the model no 3D context",
                    spec.source.wall_id
                ),
                "a model with walls has an IfcGeometricRepresentationContext of type 'Model'",
            )
        })?,
    };
    let span = wall.attr_span(1);
    Ok(WallPlan {
        spec,
        wall: wall.id(),
        owner_history: &model.step.bytes()[span.start..span.end],
        placement,
        to_wall,
        context,
    })
}

/// The model's body subcontext, else its 3D model context.
fn body_context(step: &StepFile) -> Option<u32> {
    let is = |inst: &crate::elem::step::Instance<'_>, index: usize, text: &str| {
        inst.args()
            .ok()
            .and_then(|args| args.iter().nth(index))
            .is_some_and(|v| matches!(v, Ok((Value::String(s), _)) if s.is(text)))
    };
    step.instances_of(&["IFCGEOMETRICREPRESENTATIONSUBCONTEXT"])
        .find(|i| is(i, 0, "Body"))
        .or_else(|| {
            step.instances_of(&["IFCGEOMETRICREPRESENTATIONCONTEXT"])
                .find(|i| is(i, 1, "Model"))
        })
        .map(|i| i.id)
}

/// A part's ObjectType.
fn object_type(unit: &SpecUnit) -> &'static str {
    match unit.kind {
        SpecKind::Whole => "brick",
        SpecKind::Lintel => "lintel",
        SpecKind::Cut if unit.cut.is_some_and(Cut::is_closer) => "closer",
        SpecKind::Cut => "cut brick",
    }
}

/// Instances several parts share, written once.
struct Shared {
    identity: u32,
    operator: u32,
    profile_position: u32,
    /// By the size in µm and the context: the mapped item of its representation map.
    sizes: HashMap<([i64; 3], u32), u32>,
    /// IfcDirections by their components in 1e-9.
    directions: HashMap<[i64; 3], u32>,
    /// Property values by name and value: a course, a kind, a cut.
    properties: HashMap<(&'static str, i64), u32>,
    /// Material name → the parts of it, in the order first met.
    materials: Vec<(String, Vec<u32>)>,
}

impl IfcExport<'_> {
    /// Writes the model with the units; returns the bytes written.
    pub fn write(&self, out: &mut dyn Write) -> io::Result<u64> {
        let bytes = self.step.bytes();
        let layout = self.step.layout();
        let data_end = layout.data_end.unwrap_or(bytes.len());
        let newline: &'static [u8] = if bytes[..data_end].ends_with(b"\r\n") {
            b"\r\n"
        } else {
            b"\n"
        };
        let mut w = StepWriter::new(out, self.step.max_id() + 1, newline);
        match layout.file_name {
            Some(span) => {
                w.bytes(&bytes[..span.start])?;
                self.file_name(&mut w, Some(span))?;
                w.bytes(&bytes[span.end..data_end])?;
            }
            None => {
                w.bytes(&bytes[..layout.file_schema.start])?;
                self.file_name(&mut w, None)?;
                w.bytes(newline)?;
                w.bytes(&bytes[layout.file_schema.start..data_end])?;
            }
        }
        if !bytes[..data_end].ends_with(b"\n") {
            w.bytes(newline)?;
        }
        let mut shared = self.shared(&mut w)?;
        for plan in &self.walls {
            self.wall(&mut w, &mut shared, plan)?;
        }
        self.materials(&mut w, &shared)?;
        w.bytes(&bytes[data_end..])?;
        w.finish()
    }

    /// FILE_NAME with asmrep as the preprocessor and originating system; the name, time
    /// stamp, authors, organisations and authorisation kept from the input (so that the
    /// output depends on nothing but the inputs).
    fn file_name(&self, w: &mut StepWriter<'_>, input: Option<Span>) -> io::Result<()> {
        let bytes = self.step.bytes();
        let kept: Vec<&[u8]> = input
            .and_then(|span| {
                let open = span.start + bytes[span.start..].iter().position(|&b| b == b'(')?;
                let args = crate::elem::step::List::at(bytes, open).ok()?;
                args.iter()
                    .map(|v| v.ok().map(|(_, s)| &bytes[s.start..s.end]))
                    .collect::<Option<Vec<_>>>()
            })
            .filter(|args| args.len() == 7)
            .unwrap_or_else(|| vec![b"''", b"''", b"('')", b"('')", b"", b"", b"''"]);
        let tool = concat!("asmrep ", env!("CARGO_PKG_VERSION"));
        w.begin_header("FILE_NAME");
        for (i, value) in kept.iter().enumerate() {
            match i {
                4 | 5 => w.string(tool),
                _ => w.raw(value),
            }
        }
        w.end_header();
        Ok(())
    }

    fn shared(&self, w: &mut StepWriter<'_>) -> io::Result<Shared> {
        let origin = w.begin("IFCCARTESIANPOINT");
        w.open();
        (0..3).for_each(|_| w.real(0.0));
        w.close();
        w.end()?;
        let identity = w.begin("IFCAXIS2PLACEMENT3D");
        w.reference(origin);
        w.null();
        w.null();
        w.end()?;
        let operator = w.begin("IFCCARTESIANTRANSFORMATIONOPERATOR3D");
        w.null();
        w.null();
        w.reference(origin);
        w.null();
        w.null();
        w.end()?;
        let origin_2d = w.begin("IFCCARTESIANPOINT");
        w.open();
        w.real(0.0);
        w.real(0.0);
        w.close();
        w.end()?;
        let profile_position = w.begin("IFCAXIS2PLACEMENT2D");
        w.reference(origin_2d);
        w.null();
        w.end()?;
        Ok(Shared {
            identity,
            operator,
            profile_position,
            sizes: HashMap::new(),
            directions: HashMap::new(),
            properties: HashMap::new(),
            materials: Vec::new(),
        })
    }

    /// A length in metres in file units, rounded to 1 µm.
    fn length(&self, metres: f64) -> f64 {
        self.file_units(metres * 1000.0)
    }

    fn file_units(&self, mm: f64) -> f64 {
        super::rounded(mm / self.mm, self.decimals as u32)
    }

    fn wall(&self, w: &mut StepWriter<'_>, shared: &mut Shared, plan: &WallPlan<'_>) -> io::Result<()> {
        let spec = plan.spec;
        let wall_id = spec.source.wall_id.as_str();
        let frame = wall_rotation(spec);
        let origin = Vector3::from(spec.wall.origin);
        let units = in_sequence(spec);
        let mut parts = Vec::with_capacity(units.len());
        let mut previous_task = None;
        for (index, unit) in units.iter().enumerate() {
            let pose = pose_in_wall(&frame, unit);
            let world_mm = (origin + frame * pose.centre) * 1000.0;
            let rotation = frame * pose.rotation;
            let to_wall = plan.to_wall.fixed_view::<3, 3>(0, 0);
            let location = to_wall * world_mm + plan.to_wall.fixed_view::<3, 1>(0, 3);
            let rotation = to_wall * rotation;
            let mapped = self.size(w, shared, unit, plan.context)?;
            let point = w.begin("IFCCARTESIANPOINT");
            w.open();
            location.iter().for_each(|&c| w.real(self.file_units(c)));
            w.close();
            w.end()?;
            let axis = direction(w, shared, rotation.column(2).into())?;
            let x = direction(w, shared, rotation.column(0).into())?;
            let a2p = w.begin("IFCAXIS2PLACEMENT3D");
            w.reference(point);
            w.reference(axis);
            w.reference(x);
            w.end()?;
            let placement = w.begin("IFCLOCALPLACEMENT");
            match plan.placement {
                Some(p) => w.reference(p),
                None => w.null(),
            }
            w.reference(a2p);
            w.end()?;
            let representation = w.begin("IFCSHAPEREPRESENTATION");
            w.reference(plan.context);
            w.string("Body");
            w.string("MappedRepresentation");
            references(w, &[mapped]);
            w.end()?;
            let shape = w.begin("IFCPRODUCTDEFINITIONSHAPE");
            w.null();
            w.null();
            references(w, &[representation]);
            w.end()?;
            let part = root(
                w,
                "IFCBUILDINGELEMENTPART",
                &[wall_id, &unit.id],
                plan.owner_history,
                Some(&unit.id),
            );
            w.string(object_type(unit));
            w.reference(placement);
            w.reference(shape);
            w.null();
            if self.schema == Schema::Ifc4 {
                w.enumeration("USERDEFINED");
            }
            w.end()?;
            parts.push(part);
            self.properties(w, shared, plan, unit, index, part)?;
            let material = match unit.kind {
                SpecKind::Lintel => &spec.asmrep.lintel.material,
                _ => &spec.asmrep.block.material,
            };
            if let Some(name) = material {
                match shared.materials.iter_mut().find(|(n, _)| n == name) {
                    Some((_, list)) => list.push(part),
                    None => shared.materials.push((name.clone(), vec![part])),
                }
            }
            if self.options.tasks {
                previous_task = Some(self.task(w, plan, unit, index, part, previous_task)?);
            }
        }
        root(
            w,
            "IFCRELAGGREGATES",
            &[wall_id, "aggregates"],
            plan.owner_history,
            Some("asmrep units"),
        );
        w.reference(plan.wall);
        references(w, &parts);
        w.end()
    }

    /// The mapped item of the representation map of `unit`'s size, written the first time.
    fn size(
        &self,
        w: &mut StepWriter<'_>,
        shared: &mut Shared,
        unit: &SpecUnit,
        context: u32,
    ) -> io::Result<u32> {
        let key = (unit.size.map(|m| (m * 1e6).round() as i64), context);
        if let Some(&mapped) = shared.sizes.get(&key) {
            return Ok(mapped);
        }
        let [l, wd, h] = unit.size.map(|m| self.length(m));
        let profile = w.begin("IFCRECTANGLEPROFILEDEF");
        w.enumeration("AREA");
        w.null();
        w.reference(shared.profile_position);
        w.real(l);
        w.real(wd);
        w.end()?;
        // The extrusion starts half the height below the unit's centre, its placement's origin.
        let base = w.begin("IFCCARTESIANPOINT");
        w.open();
        w.real(0.0);
        w.real(0.0);
        w.real(-self.length(unit.size[2] / 2.0));
        w.close();
        w.end()?;
        let position = w.begin("IFCAXIS2PLACEMENT3D");
        w.reference(base);
        w.null();
        w.null();
        w.end()?;
        let up = direction(w, shared, Vector3::z())?;
        let solid = w.begin("IFCEXTRUDEDAREASOLID");
        w.reference(profile);
        w.reference(position);
        w.reference(up);
        w.real(h);
        w.end()?;
        let representation = w.begin("IFCSHAPEREPRESENTATION");
        w.reference(context);
        w.string("Body");
        w.string("SweptSolid");
        references(w, &[solid]);
        w.end()?;
        let map = w.begin("IFCREPRESENTATIONMAP");
        w.reference(shared.identity);
        w.reference(representation);
        w.end()?;
        let mapped = w.begin("IFCMAPPEDITEM");
        w.reference(map);
        w.reference(shared.operator);
        w.end()?;
        shared.sizes.insert(key, mapped);
        Ok(mapped)
    }

    /// The unit's property set and its relationship to the part.
    fn properties(
        &self,
        w: &mut StepWriter<'_>,
        shared: &mut Shared,
        plan: &WallPlan<'_>,
        unit: &SpecUnit,
        index: usize,
        part: u32,
    ) -> io::Result<()> {
        let wall_id = plan.spec.source.wall_id.as_str();
        let mut props = Vec::with_capacity(6);
        props.push(single(w, "Id", "IFCIDENTIFIER", Prop::Text(&unit.id))?);
        props.push(shared_single(w, shared, "Course", i64::from(unit.course), |w| {
            single(w, "Course", "IFCINTEGER", Prop::Int(i64::from(unit.course)))
        })?);
        let kind = unit.kind as i64;
        props.push(shared_single(w, shared, "Kind", kind, |w| {
            single(w, "Kind", "IFCLABEL", Prop::Text(unit.kind.name()))
        })?);
        if let Some(cut) = unit.cut {
            props.push(shared_single(w, shared, "Cut", cut as i64, |w| {
                single(w, "Cut", "IFCLABEL", Prop::Text(cut.name()))
            })?);
        }
        if let Some(length) = cut_length(unit) {
            let value = self.length(length);
            props.push(shared_single(
                w,
                shared,
                "CutLength",
                (length * 1e6).round() as i64,
                |w| single(w, "CutLength", "IFCPOSITIVELENGTHMEASURE", Prop::Real(value)),
            )?);
        }
        props.push(single(w, "SequenceIndex", "IFCINTEGER", Prop::Int(index as i64))?);
        let pset = root(
            w,
            "IFCPROPERTYSET",
            &[wall_id, &unit.id, "pset"],
            plan.owner_history,
            Some(PSET_NAME),
        );
        references(w, &props);
        w.end()?;
        root(
            w,
            "IFCRELDEFINESBYPROPERTIES",
            &[wall_id, &unit.id, "defines"],
            plan.owner_history,
            None,
        );
        references(w, &[part]);
        w.reference(pset);
        w.end()
    }

    /// The unit's IfcTask, assigned its part and sequenced after `previous`; returns its id.
    fn task(
        &self,
        w: &mut StepWriter<'_>,
        plan: &WallPlan<'_>,
        unit: &SpecUnit,
        index: usize,
        part: u32,
        previous: Option<u32>,
    ) -> io::Result<u32> {
        let wall_id = plan.spec.source.wall_id.as_str();
        let task = root(
            w,
            "IFCTASK",
            &[wall_id, &unit.id, "task"],
            plan.owner_history,
            Some(&format!("Lay {}", unit.id)),
        );
        w.null();
        w.string(&index.to_string());
        w.null();
        w.null();
        w.null();
        w.enumeration("F");
        w.null();
        w.null();
        w.enumeration("CONSTRUCTION");
        w.end()?;
        root(
            w,
            "IFCRELASSIGNSTOPROCESS",
            &[wall_id, &unit.id, "assigns"],
            plan.owner_history,
            None,
        );
        references(w, &[part]);
        w.null();
        w.reference(task);
        w.null();
        w.end()?;
        if let Some(previous) = previous {
            root(
                w,
                "IFCRELSEQUENCE",
                &[wall_id, &unit.id, "sequence"],
                plan.owner_history,
                None,
            );
            w.reference(previous);
            w.reference(task);
            w.null();
            w.enumeration("FINISH_START");
            w.null();
            w.end()?;
        }
        Ok(task)
    }

    /// One IfcMaterial per material and the relationship listing its parts.
    fn materials(&self, w: &mut StepWriter<'_>, shared: &Shared) -> io::Result<()> {
        let Some(first) = self.walls.first() else {
            return Ok(());
        };
        let walls: Vec<&str> = self
            .walls
            .iter()
            .map(|p| p.spec.source.wall_id.as_str())
            .collect();
        let walls = walls.join("/");
        for (name, parts) in &shared.materials {
            let material = w.begin("IFCMATERIAL");
            w.string(name);
            if self.schema == Schema::Ifc4 {
                w.null();
                w.null();
            }
            w.end()?;
            root(
                w,
                "IFCRELASSOCIATESMATERIAL",
                &[&walls, "material", name],
                first.owner_history,
                None,
            );
            references(w, parts);
            w.reference(material);
            w.end()?;
        }
        Ok(())
    }
}

/// Opens an IfcRoot instance with its first four attributes: the GlobalId named by `guid`,
/// the OwnerHistory as written in the input, the Name and no Description; returns its id.
fn root(w: &mut StepWriter<'_>, ty: &str, guid: &[&str], owner: &[u8], name: Option<&str>) -> u32 {
    let id = w.begin(ty);
    w.string(&String::from_utf8_lossy(&guid::global_id(guid)));
    w.raw(owner);
    match name {
        Some(name) => w.string(name),
        None => w.null(),
    }
    w.null();
    id
}

/// A list of references.
fn references(w: &mut StepWriter<'_>, ids: &[u32]) {
    w.open();
    ids.iter().for_each(|&id| w.reference(id));
    w.close();
}

/// An IfcDirection, shared by every instance that points the same way.
fn direction(w: &mut StepWriter<'_>, shared: &mut Shared, d: Vector3<f64>) -> io::Result<u32> {
    let d = d.map(|c| super::rounded(c, crate::spec::DIRECTION_DECIMALS));
    let key = [d.x, d.y, d.z].map(|c| (c * 1e9).round() as i64);
    if let Some(&id) = shared.directions.get(&key) {
        return Ok(id);
    }
    let id = w.begin("IFCDIRECTION");
    w.open();
    d.iter().for_each(|&c| w.real(c));
    w.close();
    w.end()?;
    shared.directions.insert(key, id);
    Ok(id)
}

enum Prop<'t> {
    Text(&'t str),
    Int(i64),
    Real(f64),
}

/// `IfcPropertySingleValue(name, $, TYPE(value), $)`.
fn single(w: &mut StepWriter<'_>, name: &str, ty: &str, value: Prop<'_>) -> io::Result<u32> {
    let id = w.begin("IFCPROPERTYSINGLEVALUE");
    w.string(name);
    w.null();
    w.typed(ty);
    match value {
        Prop::Text(text) => w.string(text),
        Prop::Int(n) => w.int(n),
        Prop::Real(x) => w.real(x),
    }
    w.close();
    w.null();
    w.end()?;
    Ok(id)
}

/// The property `name` of value `key`, written by `make` the first time.
fn shared_single(
    w: &mut StepWriter<'_>,
    shared: &mut Shared,
    name: &'static str,
    key: i64,
    make: impl FnOnce(&mut StepWriter<'_>) -> io::Result<u32>,
) -> io::Result<u32> {
    if let Some(&id) = shared.properties.get(&(name, key)) {
        return Ok(id);
    }
    let id = make(w)?;
    shared.properties.insert((name, key), id);
    Ok(id)
}
