//! As-built files for the re-planning tests, made from a spec.

use asmrep::spec::TaskSpec;
use std::collections::HashMap;

/// An as-built file laying `units` of `spec`: each as planned, or moved by (along, up) mm; and
/// the tops of `courses` measured (course, mm above their plan).
pub fn as_built(spec: &TaskSpec, units: &[(&str, Option<(f64, f64)>)], courses: &[(u32, f64)]) -> String {
    let x = spec.wall.x_axis;
    let by_id: HashMap<&str, _> = spec.units.iter().map(|u| (u.id.as_str(), u)).collect();
    let listed: Vec<serde_json::Value> = units
        .iter()
        .map(|&(id, moved)| {
            let u = by_id[id];
            match moved {
                None => serde_json::json!({ "id": id }),
                Some((along, up)) => {
                    let p: Vec<f64> = (0..3)
                        .map(|k| {
                            u.position[k] + along / 1000.0 * x[k] + if k == 2 { up / 1000.0 } else { 0.0 }
                        })
                        .collect();
                    serde_json::json!({ "id": id, "position": p, "orientation": u.orientation })
                }
            }
        })
        .collect();
    let tops: Vec<serde_json::Value> = courses
        .iter()
        .map(|&(c, up)| {
            let top = spec.wall.origin[2] + spec.courses[c as usize].z_max + up / 1000.0;
            serde_json::json!({ "course": c, "top": top })
        })
        .collect();
    serde_json::json!({ "format": "asmrep.asbuilt/1", "units": listed, "courses": tops }).to_string()
}
