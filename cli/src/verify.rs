//! `asmc verify`: re-check a task spec on its own.

use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// The task spec (what `asmc compile` wrote).
    spec: PathBuf,
}

/// Beyond this many failures the rest are counted, not printed.
const SHOWN: usize = 50;

pub fn run(args: Args) -> ExitCode {
    let spec = match crate::inputs::read_spec(&args.spec) {
        Ok(spec) => spec,
        Err(failure) => return ExitCode::from(failure.code()),
    };
    let report = asmrep::verify::verify(&spec);
    for f in report.failures.iter().take(SHOWN) {
        eprintln!("error[{}]: {}", f.code, f.message);
    }
    if report.failures.len() > SHOWN {
        eprintln!("… and {} more failures", report.failures.len() - SHOWN);
    }
    let s = &report.summary;
    let lintels = match s.lintels {
        0 => String::new(),
        n => format!(", {n} lintels"),
    };
    let summary = format!(
        "{} units ({} whole, {} cut{lintels}) in {} courses; face {:.4} m² = units {:.4} + joints {:.4} + openings {:.4} + gaps {:.4} + bed joints and top {:.4}",
        s.units, s.whole, s.cut, s.courses, s.wall_area, s.unit_area, s.joint_area, s.opening_area, s.gap_area, s.bed_area
    );
    let (line, status) = if report.failures.is_empty() {
        (format!("{}: ok: {summary}\n", args.spec.display()), 0)
    } else {
        let failures = report.failures.len();
        (
            format!("{}: {failures} failures; {summary}\n", args.spec.display()),
            1,
        )
    };
    match crate::inputs::print(line.as_bytes()) {
        Ok(()) => ExitCode::from(status),
        Err(failure) => ExitCode::from(failure.code()),
    }
}
