//! `asmc render`: compile one wall and draw its elevation (the paper's Figure 3) as SVG.

use crate::inputs::{self, Failure};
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
    let job = rules.with(&model);
    let wall = inputs::compile_one(&job, &model, inputs::Shown::All)?;
    let svg = wall.spec().expect("compile_one lays the wall").elevation_svg();
    inputs::write_output(Some(&args.output), svg.as_bytes())?;
    Ok(ExitCode::SUCCESS)
}
