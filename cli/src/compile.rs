//! `asmc compile`: rules + geometry → one task spec per wall.

use crate::inputs::{self, Failure};
use crate::progress::Progress;
use asmrep::compile::input;
use rayon::prelude::*;
use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    inputs: inputs::RulesAndModel,
    /// Compile every wall of the model, in parallel, into --out-dir.
    #[arg(long)]
    all: bool,
    /// Write the spec here (default: standard output).
    #[arg(short, long, conflicts_with = "out_dir")]
    output: Option<PathBuf>,
    /// Write one `<wall id>.json` per wall into this directory (`.usda`, `.ros.json`,
    /// `.ros.yaml` or `.csv` with --format).
    #[arg(long)]
    out_dir: Option<PathBuf>,
    /// Write an export of each spec instead of the spec itself (as `asmc export` does).
    #[arg(long, value_enum)]
    format: Option<crate::export::Format>,
    #[command(flatten)]
    export: crate::export::ExportOptions,
}

/// One wall's result, reported in the model's order whatever order the threads finish in.
struct WallResult {
    /// What was laid and what its order asks, for the summary line.
    laid: Option<String>,
    diagnostics: Vec<asmrep::Diagnostic>,
    written: Result<Option<PathBuf>, String>,
}

pub fn run(args: Args) -> ExitCode {
    match compile_walls(&args) {
        Ok(code) => code,
        Err(failure) => ExitCode::from(failure.code()),
    }
}

fn compile_walls(args: &Args) -> Result<ExitCode, Failure> {
    let (rules, model) = args.inputs.read()?;
    if args.inputs.wall.is_some() && args.all {
        eprintln!("error: --wall and --all exclude each other");
        return Err(Failure::Usage);
    }
    let chosen = inputs::choose_walls(&model, args.all)?;
    if chosen.len() > 1 && args.out_dir.is_none() {
        eprintln!("error: several walls need --out-dir DIR (one spec file per wall)");
        return Err(Failure::Usage);
    }
    if let Some(dir) = &args.out_dir {
        std::fs::create_dir_all(dir).map_err(|e| {
            eprintln!("error: cannot create {}: {e}", dir.display());
            Failure::Usage
        })?;
    }
    let names = file_names(&model, &chosen, args.format);
    let progress = Progress::new(chosen.len());
    let job = rules.with(&model);
    let one_wall = |(&wall, name): (&usize, &String)| {
        let wall = job.compile(&model.walls[wall]);
        let mut summary = None;
        let written = match wall.spec() {
            Some(spec) => {
                summary = Some(laid(&spec));
                let write = |w: &mut dyn Write| match args.format {
                    None => crate::spec_writer::write_spec(&spec, w),
                    Some(format) => {
                        w.write_all(crate::export::render(&spec.task_spec(), format, &args.export).as_bytes())
                    }
                };
                let target = match (&args.out_dir, &args.output) {
                    (Some(dir), _) => Some(dir.join(name)),
                    (None, Some(path)) => Some(path.clone()),
                    (None, None) => None,
                };
                match &target {
                    Some(path) => crate::output::write_atomic_with(path, write)
                        .map(|()| target.clone())
                        .map_err(|e| format!("cannot write {}: {e}", path.display())),
                    None => write(&mut std::io::stdout().lock())
                        .map(|()| None)
                        .map_err(|e| format!("cannot write the spec: {e}")),
                }
            }
            None => Ok(None),
        };
        progress.tick();
        WallResult {
            laid: summary,
            diagnostics: wall.diagnostics,
            written,
        }
    };
    let results: Vec<WallResult> = if chosen.len() > 1 {
        chosen.par_iter().zip(names.par_iter()).map(one_wall).collect()
    } else {
        chosen.iter().zip(names.iter()).map(one_wall).collect()
    };
    progress.done();

    let (mut input_errors, mut io_errors) = (0, 0);
    for (result, &wall) in results.iter().zip(&chosen) {
        let id = &model.walls[wall].wall.id;
        if chosen.len() > 1 && !result.diagnostics.is_empty() {
            eprintln!("wall {id}:");
        }
        inputs::print_diagnostics(&rules.file, &result.diagnostics);
        if result.diagnostics.iter().any(|d| d.is_error()) {
            input_errors += 1;
            eprintln!("wall {id}: not compiled (errors above)");
        }
        if let Err(e) = &result.written {
            io_errors += 1;
            eprintln!("error: wall {id}: {e}");
        }
        // One line a wall is readable; twenty thousand are not.
        if let (1, Some(laid), Ok(_)) = (chosen.len(), &result.laid, &result.written) {
            eprintln!("wall {id}: {laid}");
        }
    }
    if chosen.len() > 1 {
        eprintln!(
            "compiled {} of {} walls into {}",
            chosen.len() - input_errors - io_errors,
            chosen.len(),
            args.out_dir
                .as_ref()
                .map_or(String::new(), |d| d.display().to_string())
        );
    }
    Ok(if io_errors > 0 {
        ExitCode::from(2)
    } else if input_errors > 0 {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    })
}

/// `829 units in 37 courses, laid leads_first: 311.8 m along the wall from 123 stations (122
/// moves), leads up to 5 courses ahead`.
fn laid(spec: &asmrep::pipeline::Spec) -> String {
    let (layout, laying) = (spec.layout, &spec.layout.laying);
    format!(
        "{} units in {} courses, laid {}: {:.1} m along the wall from {} stations ({} moves), leads up to {} courses ahead",
        layout.units.len(),
        layout.courses.len(),
        spec.rules.sequence.strategy.name(),
        laying.travel / 1000.0,
        laying.stations,
        laying.moves(),
        laying.lead_ahead
    )
}

/// Output file names, unique even when two sanitised ids collide.
fn file_names(model: &inputs::Model, chosen: &[usize], format: Option<crate::export::Format>) -> Vec<String> {
    let extension = format.map_or("json", crate::export::Format::extension);
    input::spec_file_names(chosen.iter().map(|&w| model.walls[w].wall.id.as_str()), extension)
}
