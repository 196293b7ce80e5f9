//! Drawings of task specs. Today: the wall elevation of the paper's Figure 3.

pub mod elevation;

pub use elevation::elevation_svg;

use crate::asmrep::AsmRep;
use crate::compile::WallLayout;
use crate::spec::{self, SpecDiagnostic};

/// The elevation of a compiled wall, drawn from its task spec exactly as `asmc compile` writes
/// it (so `asmc render` and the editor's preview show what the spec file holds).
pub fn wall_elevation_svg(
    source: &spec::Source,
    rules: &AsmRep,
    layout: &WallLayout,
    diagnostics: &[SpecDiagnostic],
) -> String {
    elevation_svg(&spec::to_task_spec(source, rules, layout, diagnostics))
}
