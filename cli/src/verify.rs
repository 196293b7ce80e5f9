//! `asmc verify`: re-check a task spec on its own.

use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// The task spec (what `asmc compile` or `asmc replan` wrote).
    spec: PathBuf,
    /// How far units measured as built may be off (overlaps, joints, course band, turn): a
    /// length with its unit, `5mm` or `0.005m`.
    #[arg(long, value_name = "LENGTH", default_value = "5mm", value_parser = parse_length)]
    built_tolerance: f64,
}

/// A length with its unit (`mm`, `cm` or `m`), in mm.
fn parse_length(text: &str) -> Result<f64, String> {
    let text = text.trim();
    let split = text.find(|c: char| c.is_ascii_alphabetic()).unwrap_or(text.len());
    let (number, unit) = text.split_at(split);
    let scale = match unit.trim() {
        "mm" => 1.0,
        "cm" => 10.0,
        "m" => 1000.0,
        _ => return Err("give a length with its unit: 5mm, 0.5cm or 0.005m".into()),
    };
    match number.trim().parse::<f64>() {
        Ok(v) if v.is_finite() && v >= 0.0 => Ok(v * scale),
        _ => Err(format!("`{}` is not a length of 0 or more", number.trim())),
    }
}

/// Beyond this many failures the rest are counted, not printed.
const SHOWN: usize = 50;

pub fn run(args: Args) -> ExitCode {
    let spec = match crate::inputs::read_spec(&args.spec) {
        Ok(spec) => spec,
        Err(failure) => return ExitCode::from(failure.code()),
    };
    let report = asmrep::verify::verify_built(&spec, args.built_tolerance);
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
    // Only a wall with a clipped top has face beyond it.
    let clipped = if s.clipped_area > 0.0 {
        format!(" + beyond the clipped top {:.4}", s.clipped_area)
    } else {
        String::new()
    };
    let summary = format!(
        "{} units ({} whole, {} cut{lintels}) in {} courses; face {:.4} m² = units {:.4} + joints {:.4} + openings {:.4} + gaps {:.4}{clipped} + bed joints and top {:.4}",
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
