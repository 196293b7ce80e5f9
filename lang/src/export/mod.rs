//! Handing a task spec to robots and people: a USD stage for Isaac Sim ([`usda`]), a
//! `geometry_msgs/PoseArray`-shaped document for ROS 2 / MoveIt ([`ros`]), and a cut list with
//! the material take-off for the site ([`csv`]); and the laid units written back into the IFC
//! model as its parts ([`ifc`], which reads the model too).
//!
//! Every export reads only the [`TaskSpec`] (the building's stage: the building document and
//! its walls' specs), so a spec can be exported wherever it was made, and states its units and
//! frame conventions in its own header or metadata. Units are exported
//! in sequence order: index `i` of every export is the `i`-th unit to lay.

pub mod csv;
pub mod ifc;
pub mod ros;
pub mod usda;

use crate::spec::{SpecUnit, TaskSpec};

/// The ids that must be laid before `unit`: its predecessors in the spec's precedence graph, or
/// what carries it in a spec written before the graph.
pub fn predecessors<'s>(spec: &'s TaskSpec, unit: &'s SpecUnit) -> &'s [String] {
    spec.precedence
        .as_ref()
        .and_then(|p| p.get(&unit.id))
        .unwrap_or(&unit.supports)
}

/// The units of `spec` in laying order. Unknown ids in `sequence` (a hand-edited spec) are
/// skipped; `asmc verify` is where such a spec is rejected.
pub fn in_sequence(spec: &TaskSpec) -> Vec<&SpecUnit> {
    let by_id: std::collections::HashMap<&str, &SpecUnit> =
        spec.units.iter().map(|u| (u.id.as_str(), u)).collect();
    spec.sequence
        .iter()
        .filter_map(|id| by_id.get(id.as_str()).copied())
        .collect()
}

/// A unit's cut length in metres: its length when it is a cut unit.
pub fn cut_length(unit: &SpecUnit) -> Option<f64> {
    match unit.cut {
        // A closer is a header split lengthwise: its width is what was cut.
        Some(cut) if cut.is_closer() => Some(unit.size[1]),
        _ => (unit.kind == crate::spec::SpecKind::Cut).then_some(unit.size[0]),
    }
}

/// `value` rounded to `decimals` decimals (the spec's precision for values an export derives
/// itself), −0 as 0.
pub fn rounded(value: f64, decimals: u32) -> f64 {
    let scale = 10f64.powi(decimals as i32);
    let r = (value * scale).round() / scale;
    if r == 0.0 {
        0.0
    } else {
        r
    }
}
