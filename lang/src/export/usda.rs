//! A USD stage in text form (`.usda`) that Isaac Sim opens as it is.
//!
//! Conventions: `metersPerUnit = 1`, `upAxis = "Z"`, IFC world coordinates. `/Wall` is the
//! default prim; each unit is an Xform `/Wall/Unit_NNNN` named by its place in the laying
//! sequence, with `xformOp:translate` (its centroid) and `xformOp:orient` (a `quatd`, which
//! USD writes real part first: (w, x, y, z)), a rigid body with a `Cube` child as its shape.
//! The cube's `size` is set to 1 (USD's default is 2) and scaled to the unit's (l, w, h).
//! Each unit carries `asmrep:` attributes: id, course, kind, cut length (0 for whole units)
//! and sequence index. Cut units have their own display colour. With `with_wall`, the wall and
//! its openings are added as a translucent guide under `/Wall/Reference`.
//!
//! A whole building ([`to_usda_building`]) is one stage of the same wall prims under
//! `/Building`, one per laid wall.

use super::{cut_length, in_sequence, rounded};
use crate::building::document::{Building, BuildingWall};
use crate::spec::{SpecKind, SpecUnit, TaskSpec, DIRECTION_DECIMALS, LENGTH_DECIMALS};
use nalgebra::{Rotation3, UnitQuaternion, Vector3};
use std::collections::{BTreeMap, HashMap, HashSet};
use std::fmt::Write as _;

const WHOLE_COLOUR: &str = "(0.80, 0.62, 0.45)";
const CUT_COLOUR: &str = "(0.85, 0.20, 0.15)";

pub fn to_usda(spec: &TaskSpec, with_wall: bool) -> String {
    let mut out = String::new();
    let units = in_sequence(spec);
    let source = &spec.source;
    let doc = format!(
        "asmrep task spec of wall {}: {} units in laying order; {CONVENTIONS}",
        spec.wall.id,
        units.len()
    );
    let data = [
        ("format", spec.format.as_str()),
        ("rules", source.rules.as_str()),
        ("rulesSha256", source.rules_sha256.as_str()),
        ("model", source.model.as_str()),
        ("modelSha256", source.model_sha256.as_str()),
    ];
    let wall = WallPrim {
        name: "Wall",
        storey: None,
        building_index: None,
    };
    // Writing into a String cannot fail.
    let _ = write_layer(&mut out, "Wall", &doc, &data)
        .and_then(|()| write_wall(&mut out, spec, &units, &wall, with_wall, ""));
    out
}

/// The whole building as one stage: `/Building` (an assembly) holds one Xform per laid wall,
/// `Wall_<id>` with the id's characters outside `[A-Za-z0-9_]` as `_` (and `_2`, `_3`, … should
/// two ids become one name), written as [`to_usda`] writes its `/Wall`, plus the wall's storey
/// and each unit's `asmrep:buildingSequenceIndex`: its place in the building's order, whose
/// steps each lay one course of a wall in the wall's own order. `specs` are the walls' specs in
/// the order of `building.walls`; a wall without one (errors stopped it) has no prim.
pub fn to_usda_building(building: &Building, specs: &[Option<TaskSpec>], with_wall: bool) -> String {
    let laid: Vec<(&BuildingWall, &TaskSpec, Vec<&SpecUnit>)> = building
        .walls
        .iter()
        .zip(specs)
        .filter_map(|(wall, spec)| spec.as_ref().map(|spec| (wall, spec, in_sequence(spec))))
        .collect();
    let indices = building_indices(building, &laid);
    let storey: HashMap<&str, &str> = building
        .storeys
        .iter()
        .flat_map(|s| s.walls.iter().map(|w| (w.as_str(), s.name.as_str())))
        .collect();
    let units: usize = laid.iter().map(|(_, _, units)| units.len()).sum();
    let doc = format!(
        "asmrep building of {} walls: {units} units, each wall's in its laying order, buildingSequenceIndex the building's; {CONVENTIONS}",
        laid.len()
    );
    let source = &building.source;
    let data = [
        ("format", building.format.as_str()),
        ("project", source.project.as_str()),
        ("model", source.model.as_str()),
        ("modelSha256", source.model_sha256.as_str()),
    ];
    let mut out = String::new();
    let mut names = HashSet::new();
    // Writing into a String cannot fail.
    let _ = (|| {
        write_layer(&mut out, "Building", &doc, &data)?;
        writeln!(out, "def Xform \"Building\" (")?;
        writeln!(out, "    kind = \"assembly\"")?;
        writeln!(out, ")")?;
        writeln!(out, "{{")?;
        for ((wall, spec, units), indices) in laid.iter().zip(&indices) {
            let name = prim_name(&format!("Wall_{}", wall.id), &mut names);
            let prim = WallPrim {
                name: &name,
                storey: storey.get(wall.id.as_str()).copied(),
                building_index: Some(indices),
            };
            writeln!(out)?;
            write_wall(&mut out, spec, units, &prim, with_wall, "    ")?;
        }
        writeln!(out, "}}")
    })();
    out
}

/// What the stage's header says of its frame and its prims.
const CONVENTIONS: &str =
    "metres, IFC world frame, z up; unit prims at their centroids, xformOp:orient as (w, x, y, z)";

/// The layer's header: the default prim, the frame, `doc` and `customLayerData` (`asmrep:` keys).
fn write_layer(out: &mut String, default_prim: &str, doc: &str, data: &[(&str, &str)]) -> std::fmt::Result {
    writeln!(out, "#usda 1.0")?;
    writeln!(out, "(")?;
    writeln!(out, "    defaultPrim = \"{default_prim}\"")?;
    writeln!(out, "    metersPerUnit = 1")?;
    writeln!(out, "    upAxis = \"Z\"")?;
    writeln!(out, "    doc = \"{}\"", escape(doc))?;
    writeln!(out, "    customLayerData = {{")?;
    for (key, value) in data {
        writeln!(out, "        string \"asmrep:{key}\" = \"{}\"", escape(value))?;
    }
    writeln!(out, "    }}")?;
    writeln!(out, ")")?;
    writeln!(out)
}

/// A wall's prim as a stage holds it: its name, and what a building adds.
struct WallPrim<'a> {
    name: &'a str,
    storey: Option<&'a str>,
    /// Each unit's place in the building's order, by its place in the wall's (`None`: not
    /// reached by the building's order, which `asmc verify` rejects).
    building_index: Option<&'a [Option<usize>]>,
}

/// The wall's Xform with its units in laying order under it, each line indented by `indent`.
fn write_wall(
    out: &mut String,
    spec: &TaskSpec,
    units: &[&SpecUnit],
    prim: &WallPrim,
    with_wall: bool,
    indent: &str,
) -> std::fmt::Result {
    let p = indent;
    let width = units.len().saturating_sub(1).to_string().len().max(4);
    writeln!(out, "{p}def Xform \"{}\" (", prim.name)?;
    writeln!(out, "{p}    kind = \"assembly\"")?;
    writeln!(out, "{p})")?;
    writeln!(out, "{p}{{")?;
    writeln!(
        out,
        "{p}    custom string asmrep:wallId = \"{}\"",
        escape(&spec.wall.id)
    )?;
    if let Some(storey) = prim.storey {
        writeln!(out, "{p}    custom string asmrep:storey = \"{}\"", escape(storey))?;
    }
    for (index, unit) in units.iter().enumerate() {
        writeln!(out)?;
        writeln!(out, "{p}    def Xform \"Unit_{index:0width$}\" (")?;
        writeln!(out, "{p}        prepend apiSchemas = [\"PhysicsRigidBodyAPI\"]")?;
        writeln!(out, "{p}    )")?;
        writeln!(out, "{p}    {{")?;
        let [x, y, z] = unit.position;
        let [qx, qy, qz, qw] = unit.orientation;
        writeln!(out, "{p}        double3 xformOp:translate = ({x}, {y}, {z})")?;
        writeln!(out, "{p}        quatd xformOp:orient = ({qw}, {qx}, {qy}, {qz})")?;
        writeln!(
            out,
            "{p}        uniform token[] xformOpOrder = [\"xformOp:translate\", \"xformOp:orient\"]"
        )?;
        writeln!(
            out,
            "{p}        custom string asmrep:id = \"{}\"",
            escape(&unit.id)
        )?;
        writeln!(out, "{p}        custom int asmrep:course = {}", unit.course)?;
        writeln!(
            out,
            "{p}        custom string asmrep:kind = \"{}\"",
            unit.kind.name()
        )?;
        if let Some(cut) = unit.cut {
            writeln!(out, "{p}        custom string asmrep:cut = \"{}\"", cut.name())?;
        }
        writeln!(
            out,
            "{p}        custom double asmrep:cutLength = {}",
            cut_length(unit).unwrap_or(0.0)
        )?;
        writeln!(out, "{p}        custom int asmrep:sequenceIndex = {index}")?;
        if let Some(Some(i)) = prim.building_index.map(|b| b[index]) {
            writeln!(out, "{p}        custom int asmrep:buildingSequenceIndex = {i}")?;
        }
        let colour = if unit.kind == SpecKind::Cut {
            CUT_COLOUR
        } else {
            WHOLE_COLOUR
        };
        let [l, w, h] = unit.size;
        write_cube(
            out,
            "Brick",
            [l, w, h],
            None,
            colour,
            None,
            &format!("{p}        "),
        )?;
        writeln!(out, "{p}    }}")?;
    }
    if with_wall {
        write_reference(out, spec, &format!("{p}    "))?;
    }
    writeln!(out, "{p}}}")
}

/// Each laid wall's units' places in the building's order (by their places in the wall's): the
/// steps of `building.sequence` in turn, a step the units of its course in the wall's order.
fn building_indices(
    building: &Building,
    laid: &[(&BuildingWall, &TaskSpec, Vec<&SpecUnit>)],
) -> Vec<Vec<Option<usize>>> {
    // Per wall id: its place in `laid`, and its units' places in its order by course.
    let mut courses: HashMap<&str, (usize, BTreeMap<u32, Vec<usize>>)> = HashMap::new();
    for (w, (wall, _, units)) in laid.iter().enumerate() {
        let mut by_course: BTreeMap<u32, Vec<usize>> = BTreeMap::new();
        for (i, unit) in units.iter().enumerate() {
            by_course.entry(unit.course).or_default().push(i);
        }
        courses.insert(wall.id.as_str(), (w, by_course));
    }
    let mut indices: Vec<Vec<Option<usize>>> =
        laid.iter().map(|(_, _, units)| vec![None; units.len()]).collect();
    let mut next = 0;
    for step in &building.sequence {
        // A step twice, or of a wall not laid, adds nothing: `asmc verify` reports such orders.
        let Some((w, by_course)) = courses.get_mut(step.wall.as_str()) else {
            continue;
        };
        for i in by_course.remove(&step.course).unwrap_or_default() {
            indices[*w][i] = Some(next);
            next += 1;
        }
    }
    indices
}

/// `name` made a USD prim name (`[A-Za-z_][A-Za-z0-9_]*`) not in `taken`, and taken.
fn prim_name(name: &str, taken: &mut HashSet<String>) -> String {
    let base: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    let mut candidate = base.clone();
    let mut n = 1;
    while taken.contains(&candidate) {
        n += 1;
        candidate = format!("{base}_{n}");
    }
    taken.insert(candidate.clone());
    candidate
}

/// A unit cube scaled to `size`, optionally placed (translate, orient) itself.
fn write_cube(
    out: &mut String,
    name: &str,
    size: [f64; 3],
    placement: Option<([f64; 3], [f64; 4])>,
    colour: &str,
    opacity: Option<f64>,
    indent: &str,
) -> std::fmt::Result {
    // Bricks collide; the translucent reference is only to look at.
    if opacity.is_none() {
        writeln!(out, "{indent}def Cube \"{name}\" (")?;
        writeln!(out, "{indent}    prepend apiSchemas = [\"PhysicsCollisionAPI\"]")?;
        writeln!(out, "{indent})")?;
    } else {
        writeln!(out, "{indent}def Cube \"{name}\"")?;
    }
    writeln!(out, "{indent}{{")?;
    writeln!(out, "{indent}    double size = 1")?;
    writeln!(
        out,
        "{indent}    float3[] extent = [(-0.5, -0.5, -0.5), (0.5, 0.5, 0.5)]"
    )?;
    writeln!(out, "{indent}    color3f[] primvars:displayColor = [{colour}]")?;
    let mut order = Vec::new();
    if let Some(([x, y, z], [qx, qy, qz, qw])) = placement {
        writeln!(out, "{indent}    double3 xformOp:translate = ({x}, {y}, {z})")?;
        writeln!(out, "{indent}    quatd xformOp:orient = ({qw}, {qx}, {qy}, {qz})")?;
        order.extend(["\"xformOp:translate\"", "\"xformOp:orient\""]);
    }
    if let Some(opacity) = opacity {
        writeln!(out, "{indent}    float[] primvars:displayOpacity = [{opacity}]")?;
        writeln!(out, "{indent}    uniform token purpose = \"guide\"")?;
    }
    let [l, w, h] = size;
    writeln!(out, "{indent}    float3 xformOp:scale = ({l}, {w}, {h})")?;
    order.push("\"xformOp:scale\"");
    writeln!(
        out,
        "{indent}    uniform token[] xformOpOrder = [{}]",
        order.join(", ")
    )?;
    writeln!(out, "{indent}}}")
}

/// The wall and its openings as translucent guide boxes (not rigid bodies: nothing collides
/// with them).
fn write_reference(out: &mut String, spec: &TaskSpec, indent: &str) -> std::fmt::Result {
    let p = indent;
    let inner = format!("{p}    ");
    let wall = &spec.wall;
    let x = Vector3::from(wall.x_axis);
    let y = Vector3::from(wall.y_axis);
    let z = Vector3::from(wall.z_axis);
    let rotation = UnitQuaternion::from_rotation_matrix(&Rotation3::from_basis_unchecked(&[x, y, z]));
    let q = rotation.into_inner().coords;
    let quaternion = [q.x, q.y, q.z, q.w].map(|c| rounded(c, DIRECTION_DECIMALS));
    let world = |local: [f64; 3]| {
        let p = Vector3::from(wall.origin) + x * local[0] + y * local[1] + z * local[2];
        [p.x, p.y, p.z].map(|c| rounded(c, LENGTH_DECIMALS))
    };
    let t = wall.thickness;
    writeln!(out)?;
    writeln!(out, "{p}def Scope \"Reference\"")?;
    writeln!(out, "{p}{{")?;
    let centre = world([wall.length / 2.0, t / 2.0, wall.height / 2.0]);
    write_cube(
        out,
        "WallBody",
        [wall.length, t, wall.height],
        Some((centre, quaternion)),
        "(0.6, 0.6, 0.6)",
        Some(0.15),
        &inner,
    )?;
    for (i, opening) in wall.openings.iter().enumerate() {
        let size = [opening.x_max - opening.x_min, t, opening.z_max - opening.z_min];
        let centre = world([
            (opening.x_min + opening.x_max) / 2.0,
            t / 2.0,
            (opening.z_min + opening.z_max) / 2.0,
        ]);
        writeln!(out)?;
        write_cube(
            out,
            &format!("Opening_{i}"),
            size,
            Some((centre, quaternion)),
            "(0.3, 0.5, 0.9)",
            Some(0.3),
            &inner,
        )?;
    }
    writeln!(out, "{p}}}")
}

/// USD string literals take C-style escapes.
fn escape(text: &str) -> String {
    text.replace('\\', "\\\\")
        .replace('"', "\\\"")
        .replace('\n', "\\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn prim_names_are_usd_names_and_stay_apart() {
        let mut taken = HashSet::new();
        // IFC GlobalIds may hold `$`; two ids may become one name.
        assert_eq!(prim_name("Wall_2BAfn5$ta6", &mut taken), "Wall_2BAfn5_ta6");
        assert_eq!(prim_name("Wall_2BAfn5_ta6", &mut taken), "Wall_2BAfn5_ta6_2");
        assert_eq!(prim_name("Wall_a-b.c d", &mut taken), "Wall_a_b_c_d");
        assert_eq!(prim_name("Wall_2BAfn5$ta6", &mut taken), "Wall_2BAfn5_ta6_3");
    }
}
