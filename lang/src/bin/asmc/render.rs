//! `asmc render`: compile one wall and draw its elevation (the paper's Figure 3) as SVG.

use crate::inputs::{self, Failure};
use asmrep::spec::{self, SpecDiagnostic};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    inputs: inputs::RulesAndModel,
    /// Where to write the SVG.
    #[arg(short, long)]
    output: PathBuf,
}

pub fn run(args: Args) -> ExitCode {
    match render(&args) {
        Ok(code) => code,
        Err(failure) => ExitCode::from(failure.code()),
    }
}

fn render(args: &Args) -> Result<ExitCode, Failure> {
    let (rules, model) = args.inputs.read()?;
    let wall = inputs::choose_walls(&model, false)?[0];
    let elem = &model.walls[wall];
    let compiled = asmrep::compile::compile(&rules.rules, &rules.spans, elem);
    inputs::print_diagnostics(&rules.file, &compiled.diagnostics);
    let Some(layout) = compiled
        .layout
        .filter(|_| !compiled.diagnostics.iter().any(|d| d.is_error()))
    else {
        eprintln!("wall {}: not drawn (errors above)", elem.wall.id);
        return Err(Failure::Input);
    };
    let source = spec::Source::new(
        &rules.file.name,
        rules.file.text.as_bytes(),
        &model.name,
        &model.bytes,
        &elem.wall.id,
    );
    let diagnostics = SpecDiagnostic::from_diagnostics(&rules.file, &compiled.diagnostics);
    let svg = asmrep::render::wall_elevation_svg(&source, &rules.rules, &layout, &diagnostics);
    asmrep::output::write_atomic(&args.output, svg.as_bytes()).map_err(|e| {
        eprintln!("error: cannot write {}: {e}", args.output.display());
        Failure::Usage
    })?;
    Ok(ExitCode::SUCCESS)
}
