//! `asmc render`: compile one wall and draw its elevation (the paper's Figure 3) as SVG, or
//! draw a task spec's (a re-planned one shows its built units apart).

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
    let svg = asmrep::render::elevation_svg(&args.inputs.spec()?);
    inputs::write_output(Some(&args.output), svg.as_bytes())?;
    Ok(ExitCode::SUCCESS)
}
