//! `asmc render`: compile one wall and draw its elevation (the paper's Figure 3) as SVG.

use crate::inputs::{self, Failure};
use asmrep::spec::{self, SpecDiagnostic};
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    inputs: inputs::RulesAndModel,
    /// Where to write the SVG (`-`: standard output).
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
    let wall = inputs::compile_one(&rules, &model, inputs::Shown::All)?;
    let source = spec::Source::new(
        &rules.file.name,
        rules.file.text.as_bytes(),
        &model.name,
        model.bytes.as_ref(),
        &wall.elem.wall.id,
    );
    let diagnostics = SpecDiagnostic::from_diagnostics(&rules.file, &wall.diagnostics);
    let svg = asmrep::render::wall_elevation_svg(&source, &rules.rules, &wall.layout, &diagnostics);
    inputs::write_output(Some(&args.output), svg.as_bytes())?;
    Ok(ExitCode::SUCCESS)
}
