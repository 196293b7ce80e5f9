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

use super::{cut_length, in_sequence, rounded};
use crate::spec::{SpecKind, TaskSpec, DIRECTION_DECIMALS, LENGTH_DECIMALS};
use nalgebra::{Rotation3, UnitQuaternion, Vector3};
use std::fmt::Write as _;

const WHOLE_COLOUR: &str = "(0.80, 0.62, 0.45)";
const CUT_COLOUR: &str = "(0.85, 0.20, 0.15)";

pub fn to_usda(spec: &TaskSpec, with_wall: bool) -> String {
    let mut out = String::new();
    let units = in_sequence(spec);
    let width = units.len().saturating_sub(1).to_string().len().max(4);
    // Writing into a String cannot fail.
    let _ = write_stage(&mut out, spec, &units, width, with_wall);
    out
}

fn write_stage(
    out: &mut String,
    spec: &TaskSpec,
    units: &[&crate::spec::SpecUnit],
    width: usize,
    with_wall: bool,
) -> std::fmt::Result {
    writeln!(out, "#usda 1.0")?;
    writeln!(out, "(")?;
    writeln!(out, "    defaultPrim = \"Wall\"")?;
    writeln!(out, "    metersPerUnit = 1")?;
    writeln!(out, "    upAxis = \"Z\"")?;
    writeln!(
        out,
        "    doc = \"asmrep task spec of wall {}: {} units in laying order; metres, IFC world frame, z up; unit prims at their centroids, xformOp:orient as (w, x, y, z)\"",
        escape(&spec.wall.id),
        units.len()
    )?;
    writeln!(out, "    customLayerData = {{")?;
    writeln!(
        out,
        "        string \"asmrep:format\" = \"{}\"",
        escape(&spec.format)
    )?;
    writeln!(
        out,
        "        string \"asmrep:rules\" = \"{}\"",
        escape(&spec.source.rules)
    )?;
    writeln!(
        out,
        "        string \"asmrep:rulesSha256\" = \"{}\"",
        spec.source.rules_sha256
    )?;
    writeln!(
        out,
        "        string \"asmrep:model\" = \"{}\"",
        escape(&spec.source.model)
    )?;
    writeln!(
        out,
        "        string \"asmrep:modelSha256\" = \"{}\"",
        spec.source.model_sha256
    )?;
    writeln!(out, "    }}")?;
    writeln!(out, ")")?;
    writeln!(out)?;
    writeln!(out, "def Xform \"Wall\" (")?;
    writeln!(out, "    kind = \"assembly\"")?;
    writeln!(out, ")")?;
    writeln!(out, "{{")?;
    writeln!(
        out,
        "    custom string asmrep:wallId = \"{}\"",
        escape(&spec.wall.id)
    )?;
    for (index, unit) in units.iter().enumerate() {
        writeln!(out)?;
        writeln!(out, "    def Xform \"Unit_{index:0width$}\" (")?;
        writeln!(out, "        prepend apiSchemas = [\"PhysicsRigidBodyAPI\"]")?;
        writeln!(out, "    )")?;
        writeln!(out, "    {{")?;
        let [x, y, z] = unit.position;
        let [qx, qy, qz, qw] = unit.orientation;
        writeln!(out, "        double3 xformOp:translate = ({x}, {y}, {z})")?;
        writeln!(out, "        quatd xformOp:orient = ({qw}, {qx}, {qy}, {qz})")?;
        writeln!(
            out,
            "        uniform token[] xformOpOrder = [\"xformOp:translate\", \"xformOp:orient\"]"
        )?;
        writeln!(out, "        custom string asmrep:id = \"{}\"", escape(&unit.id))?;
        writeln!(out, "        custom int asmrep:course = {}", unit.course)?;
        writeln!(
            out,
            "        custom string asmrep:kind = \"{}\"",
            unit.kind.name()
        )?;
        if let Some(cut) = unit.cut {
            writeln!(out, "        custom string asmrep:cut = \"{}\"", cut.name())?;
        }
        writeln!(
            out,
            "        custom double asmrep:cutLength = {}",
            cut_length(unit).unwrap_or(0.0)
        )?;
        writeln!(out, "        custom int asmrep:sequenceIndex = {index}")?;
        let colour = if unit.kind == SpecKind::Cut {
            CUT_COLOUR
        } else {
            WHOLE_COLOUR
        };
        let [l, w, h] = unit.size;
        write_cube(out, "Brick", [l, w, h], None, colour, None, "        ")?;
        writeln!(out, "    }}")?;
    }
    if with_wall {
        write_reference(out, spec)?;
    }
    writeln!(out, "}}")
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
fn write_reference(out: &mut String, spec: &TaskSpec) -> std::fmt::Result {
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
    writeln!(out, "    def Scope \"Reference\"")?;
    writeln!(out, "    {{")?;
    let centre = world([wall.length / 2.0, t / 2.0, wall.height / 2.0]);
    write_cube(
        out,
        "WallBody",
        [wall.length, t, wall.height],
        Some((centre, quaternion)),
        "(0.6, 0.6, 0.6)",
        Some(0.15),
        "        ",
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
            "        ",
        )?;
    }
    writeln!(out, "    }}")
}

/// USD string literals take C-style escapes.
fn escape(text: &str) -> String {
    text.replace('\\', "\\\\")
        .replace('"', "\\\"")
        .replace('\n', "\\n")
}
