//! A ROS 2 / MoveIt hand-off: one document per wall in the shape of
//! `geometry_msgs/PoseArray` (a `header` with `frame_id`, the `poses` in laying order), and,
//! keyed by the same index, what a pick-and-place pipeline needs that PoseArray lacks: each
//! unit's size, kind, cut length, approach direction and distance, the indices of the units
//! that carry it, and those that must be laid before it (its predecessors in the spec's
//! precedence graph), with the strategy's report; a unit cut to a clipped top (a gable) has its
//! raking cuts' planes, as the spec gives them.
//!
//! Conventions, also in the document's `conventions`: metres, quaternions (x, y, z, w), poses
//! are unit centroids in the IFC world frame with z up. The approach is straight down onto
//! the bed (world −z), from `approach_distance` above the target pose.

use super::{cut_length, in_sequence, predecessors};
use crate::spec::TaskSpec;
use serde_json::{json, Value};
use std::collections::HashMap;

pub const ROS_FORMAT: &str = "asmrep.ros/1";

/// The JSON Schema of the document (PoseArray plus the metadata), as `asmc schema ros` prints it.
pub const ROS_SCHEMA: &str = include_str!("ros.schema.json");

/// Options of the ROS export.
#[derive(Debug, Clone)]
pub struct RosOptions {
    /// `header.frame_id` of the PoseArray: the TF frame the IFC world is published as.
    pub frame_id: String,
    /// How far above the target the gripper starts its straight approach, metres.
    pub approach_distance: f64,
}

impl Default for RosOptions {
    fn default() -> Self {
        RosOptions {
            frame_id: "world".into(),
            approach_distance: 0.1,
        }
    }
}

pub fn to_document(spec: &TaskSpec, options: &RosOptions) -> Value {
    let units = in_sequence(spec);
    let index_of: HashMap<&str, usize> = units
        .iter()
        .enumerate()
        .map(|(i, u)| (u.id.as_str(), i))
        .collect();
    let poses: Vec<Value> = units
        .iter()
        .map(|u| {
            let [x, y, z] = u.position;
            let [qx, qy, qz, qw] = u.orientation;
            json!({"position": {"x": x, "y": y, "z": z}, "orientation": {"x": qx, "y": qy, "z": qz, "w": qw}})
        })
        .collect();
    let metadata: Vec<Value> = units
        .iter()
        .enumerate()
        .map(|(index, u)| {
            let supports: Vec<usize> = u
                .supports
                .iter()
                .filter_map(|id| index_of.get(id.as_str()).copied())
                .collect();
            let after: Vec<usize> = predecessors(spec, u)
                .iter()
                .filter_map(|id| index_of.get(id.as_str()).copied())
                .collect();
            let mut entry = json!({
                "index": index,
                "id": u.id,
                "course": u.course,
                "kind": u.kind.name(),
                "size": u.size,
                "cut_length": cut_length(u),
                "approach": {"direction": [0.0, 0.0, -1.0], "distance": options.approach_distance},
                "supports": supports,
                "after": after,
            });
            if let Some(cut) = u.cut {
                entry["cut"] = json!(cut.name());
            }
            if !u.openings.is_empty() {
                entry["openings"] = json!(u.openings);
            }
            if !u.cut_planes.is_empty() {
                entry["cut_planes"] = json!(u.cut_planes);
            }
            entry
        })
        .collect();
    json!({
        "format": ROS_FORMAT,
        "conventions": {
            "length_unit": "m",
            "quaternion": "xyzw",
            "frame": spec.frame,
            "poses": "unit centroids in laying order; units[i] describes poses[i]",
            "approach": "straight line along approach.direction, ending at the pose, starting approach.distance before it",
        },
        "source": {"rules": spec.source.rules, "model": spec.source.model, "wall_id": spec.wall.id},
        "laying": spec.laying,
        "header": {"stamp": {"sec": 0, "nanosec": 0}, "frame_id": options.frame_id},
        "poses": poses,
        "units": metadata,
    })
}

/// The document as JSON text: one key of the top level a line, and one pose or unit a line,
/// so that a wall of thousands of units stays readable and diffable.
pub fn to_json(spec: &TaskSpec, options: &RosOptions) -> String {
    let document = to_document(spec, options);
    let mut out = String::from("{\n");
    let fields = document.as_object().expect("the document is an object");
    for (i, (key, value)) in fields.iter().enumerate() {
        out.push_str(&format!("  {}: ", Value::from(key.as_str())));
        match value {
            Value::Array(items) if !items.is_empty() => {
                out.push_str("[\n");
                for (j, item) in items.iter().enumerate() {
                    out.push_str("    ");
                    out.push_str(&item.to_string());
                    out.push_str(if j + 1 < items.len() { ",\n" } else { "\n" });
                }
                out.push_str("  ]");
            }
            other => out.push_str(&other.to_string()),
        }
        out.push_str(if i + 1 < fields.len() { ",\n" } else { "\n" });
    }
    out.push_str("}\n");
    out
}

/// The same document as YAML: block style at the top, one pose or unit a line in flow style
/// (JSON text, which YAML reads as the same mapping), for `ros2 topic pub`-style tooling and
/// launch files.
pub fn to_yaml(spec: &TaskSpec, options: &RosOptions) -> String {
    let mut out =
        String::from("# asmrep PoseArray hand-off: metres, quaternions x y z w, IFC world frame, z up\n");
    let document = to_document(spec, options);
    for (key, value) in document.as_object().expect("the document is an object") {
        out.push_str(key);
        out.push(':');
        match value {
            Value::Object(fields) if !fields.is_empty() => {
                out.push('\n');
                yaml_mapping(&mut out, fields, 2);
            }
            Value::Array(items) if !items.is_empty() => {
                out.push('\n');
                for item in items {
                    out.push_str("  - ");
                    out.push_str(&item.to_string());
                    out.push('\n');
                }
            }
            scalar => {
                out.push(' ');
                out.push_str(&scalar.to_string());
                out.push('\n');
            }
        }
    }
    out
}

fn yaml_mapping(out: &mut String, fields: &serde_json::Map<String, Value>, indent: usize) {
    for (key, value) in fields {
        out.push_str(&" ".repeat(indent));
        out.push_str(key);
        out.push(':');
        match value {
            Value::Object(inner) if !inner.is_empty() => {
                out.push('\n');
                yaml_mapping(out, inner, indent + 2);
            }
            // Scalars, and JSON's flow text of anything else, are valid YAML as they are.
            other => {
                out.push(' ');
                out.push_str(&other.to_string());
                out.push('\n');
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The schema's names of the cuts are the spec's, so that a validating reader accepts
    /// every cut the compiler names.
    #[test]
    fn the_schema_names_every_cut() {
        let schema: serde_json::Value = serde_json::from_str(ROS_SCHEMA).expect("the schema is JSON");
        let names: Vec<&str> = schema["$defs"]["unit"]["properties"]["cut"]["enum"]
            .as_array()
            .expect("the unit's cut is an enum")
            .iter()
            .filter_map(|v| v.as_str())
            .collect();
        let expected: Vec<&str> = crate::compile::Cut::ALL.iter().map(|c| c.name()).collect();
        assert_eq!(names, expected);
    }
}
