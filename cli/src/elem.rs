//! `asmc elem MODEL.ifc [--wall ID_OR_NAME] [--reference ID] [--format json|table] [-o OUT]`:
//! the ElemRep of every wall of an IFC model (or of an ElemRep JSON file, read back);
//! with `--junctions`, the wall graph of those walls instead (where they meet, which ends are free).

use crate::files::ModelError;
use asmrep::building::{WallGraph, DEFAULT_TOLERANCE_MM};
use asmrep::elem::{self, ExtractOptions, LoadError};
use asmrep::report::render_human;
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// The IFC model (STEP text, .ifc), or an ElemRep JSON file.
    model: PathBuf,
    /// Only this wall: its GlobalId, its Name, or its STEP id (`#44`).
    #[arg(long)]
    wall: Option<String>,
    /// Use this element (GlobalId, Name or `#id`) as the reference structure.
    #[arg(long)]
    reference: Option<String>,
    /// How far (mm) a face may be from a wall end and still touch it.
    #[arg(long, default_value_t = elem::ifc::DEFAULT_TOUCH_TOLERANCE)]
    touch_tolerance: f64,
    /// Print the wall graph instead: the junctions of the walls (corners, tees, crossings, walls
    /// in line), their free ends, and a warning for each junction not at 90°.
    #[arg(long)]
    junctions: bool,
    /// With `--junctions`: how far apart (mm) two walls' faces may be and still meet.
    #[arg(long, default_value_t = DEFAULT_TOLERANCE_MM, requires = "junctions")]
    junction_tolerance: f64,
    #[arg(long, value_enum, default_value_t = Format::Json)]
    format: Format,
    /// Write to this file (atomically) instead of standard output.
    #[arg(short, long)]
    output: Option<PathBuf>,
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum Format {
    /// The ElemRep JSON (`{"schema", "length_unit_m", "walls": […], "warnings": […]}`).
    Json,
    /// A summary to read.
    Table,
}

pub fn run(args: Args) -> ExitCode {
    if !(args.touch_tolerance.is_finite() && args.touch_tolerance >= 0.0) {
        eprintln!("error: --touch-tolerance must be a length in mm, zero or more");
        return ExitCode::from(2);
    }
    if !(args.junction_tolerance.is_finite() && args.junction_tolerance >= 0.0) {
        eprintln!("error: --junction-tolerance must be a length in mm, zero or more");
        return ExitCode::from(2);
    }
    let options = ExtractOptions {
        wall: args.wall,
        reference: args.reference,
        touch_tolerance: args.touch_tolerance,
    };
    let color = std::io::stderr().is_terminal();
    let loaded = match crate::files::load_model(&args.model, &options) {
        Ok((loaded, _)) => loaded,
        Err(ModelError::Load(LoadError::Input { source, diagnostics })) => {
            eprint!("{}", render_human(&source, &diagnostics, color));
            return ExitCode::from(1);
        }
        Err(ModelError::Io(e)) => {
            eprintln!("error: cannot read {}: {e}", args.model.display());
            return ExitCode::from(2);
        }
        Err(ModelError::Load(e)) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    if let Some(source) = &loaded.source {
        eprint!("{}", render_human(source, &loaded.diagnostics, color));
    }
    let graph = args.junctions.then(|| {
        WallGraph::of(&loaded.elem.walls, args.junction_tolerance)
            .with_connections(&loaded.elem.walls, &loaded.elem.connections)
    });
    let text = match (&graph, args.format) {
        (None, Format::Json) => elem::to_json(&loaded.elem),
        (None, Format::Table) => elem::to_table(&loaded.elem),
        (Some(graph), Format::Json) => graph.to_json(),
        (Some(graph), Format::Table) => graph.to_table(),
    };
    if let Err(failure) = crate::inputs::write_output(args.output.as_deref(), text.as_bytes()) {
        return ExitCode::from(failure.code());
    }
    if loaded.has_errors() {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    }
}
