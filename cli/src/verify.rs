//! `asmc verify`: re-check a task spec on its own, or a building (`building.json`, what
//! `asmc build` writes): each wall's spec, then the checks across walls.

use std::path::PathBuf;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// The task spec (what `asmc compile` or `asmc replan` wrote), or a building.json (what
    /// `asmc build` wrote).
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
    if crate::inputs::is_building(&args.spec) {
        return verify_building(&args);
    }
    let spec = match crate::inputs::read_spec(&args.spec) {
        Ok(spec) => spec,
        Err(failure) => return ExitCode::from(failure.code()),
    };
    match print_report(&args.spec, &spec, args.built_tolerance) {
        Ok(failures) => ExitCode::from(u8::from(failures > 0)),
        Err(failure) => ExitCode::from(failure.code()),
    }
}

/// Verifies each wall of the building, then the building across walls.
fn verify_building(args: &Args) -> ExitCode {
    let (building, specs) = match crate::inputs::read_building(&args.spec) {
        Ok(read) => read,
        Err(failure) => return ExitCode::from(failure.code()),
    };
    let dir = args.spec.parent().unwrap_or(std::path::Path::new(""));
    let mut failures = 0;
    for (wall, spec) in building.walls.iter().zip(&specs) {
        let (Some(name), Some(spec)) = (&wall.spec, spec) else {
            continue;
        };
        match print_report(&dir.join(name), spec, args.built_tolerance) {
            Ok(n) => failures += n,
            Err(failure) => return ExitCode::from(failure.code()),
        }
    }
    let report = asmrep::verify::building::verify_building(&building, &specs);
    print_failures(&report);
    failures += report.failures.len();
    let t = &building.totals;
    let line = format!(
        "{}: {}: {} walls laid of {}, {} units, {} junctions ({} bonded, {} butt), {} ties; across walls {}\n",
        args.spec.display(),
        if failures == 0 { "ok".to_string() } else { format!("{failures} failures") },
        t.laid,
        t.walls,
        t.units,
        t.junctions,
        t.bonded,
        t.butt,
        t.ties,
        if report.failures.is_empty() { "no collision, junctions as declared, order sound".to_string() } else { format!("{} failures", report.failures.len()) }
    );
    match crate::inputs::print(line.as_bytes()) {
        Ok(()) => ExitCode::from(u8::from(failures > 0)),
        Err(failure) => ExitCode::from(failure.code()),
    }
}

fn print_failures(report: &asmrep::verify::Report) {
    for f in report.failures.iter().take(SHOWN) {
        eprintln!("error[{}]: {}", f.code, f.message);
    }
    if report.failures.len() > SHOWN {
        eprintln!("… and {} more failures", report.failures.len() - SHOWN);
    }
}

/// Verifies one spec and prints its failures and its one-line summary; returns how many failures.
fn print_report(
    path: &std::path::Path,
    spec: &asmrep::spec::TaskSpec,
    built_tolerance: f64,
) -> Result<usize, crate::inputs::Failure> {
    let report = asmrep::verify::verify_built(spec, built_tolerance);
    print_failures(&report);
    let s = &report.summary;
    let lintels = match s.lintels {
        0 => String::new(),
        n => format!(", {n} lintels"),
    };
    // Only walls of a building have other walls' units in their courses, and only a wall with
    // a clipped top has face beyond it.
    let joined = match s.joined_area {
        a if a > 0.0 => format!(" + other walls' units {a:.4}"),
        _ => String::new(),
    };
    let clipped = if s.clipped_area > 0.0 {
        format!(" + beyond the clipped top {:.4}", s.clipped_area)
    } else {
        String::new()
    };
    let summary = format!(
        "{} units ({} whole, {} cut{lintels}) in {} courses; face {:.4} m² = units {:.4} + joints {:.4} + openings {:.4}{joined} + gaps {:.4}{clipped} + bed joints and top {:.4}",
        s.units, s.whole, s.cut, s.courses, s.wall_area, s.unit_area, s.joint_area, s.opening_area, s.gap_area, s.bed_area
    );
    let failures = report.failures.len();
    let line = if failures == 0 {
        format!("{}: ok: {summary}\n", path.display())
    } else {
        format!("{}: {failures} failures; {summary}\n", path.display())
    };
    crate::inputs::print(line.as_bytes()).map(|()| failures)
}
