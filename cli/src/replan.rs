//! `asmc replan`: a compiled task spec and an as-built measurement file → the spec of the rest
//! of the wall (see `asmrep::replan`).

use crate::files;
use crate::inputs::{self, Failure};
use asmrep::SourceFile;
use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// The task spec, as `asmc compile` wrote it.
    spec: PathBuf,
    /// What was laid so far (`asmc schema as-built` prints its format).
    #[arg(long = "as-built", value_name = "MEASURED.json")]
    as_built: PathBuf,
    /// Write the new spec here (default: standard output); not written when re-planning fails.
    #[arg(short, long)]
    output: Option<PathBuf>,
}

pub fn run(args: Args) -> ExitCode {
    match replan(&args) {
        Ok(code) => code,
        Err(failure) => ExitCode::from(failure.code()),
    }
}

fn replan(args: &Args) -> Result<ExitCode, Failure> {
    let (spec_text, spec) = inputs::read_spec_text(&args.spec)?;
    let text = files::read_text(&args.as_built, files::Kind::Spec).map_err(|e| {
        eprintln!("error: cannot read {}: {e}", args.as_built.display());
        Failure::Usage
    })?;
    let file = SourceFile::new(args.as_built.display().to_string(), text);
    let as_built = asmrep::replan::asbuilt::parse(&file.text).map_err(|d| {
        inputs::print_diagnostics(&file, &[*d]);
        Failure::Input
    })?;
    let replanned = asmrep::replan::replan(&spec_text, &spec, &as_built);
    inputs::print_diagnostics(&file, &replanned.diagnostics);
    match replanned.spec {
        Some(bytes) => inputs::write_output(args.output.as_deref(), &bytes).map(|()| ExitCode::SUCCESS),
        None => {
            eprintln!("{}: not re-planned (errors above)", args.spec.display());
            Ok(ExitCode::from(1))
        }
    }
}
