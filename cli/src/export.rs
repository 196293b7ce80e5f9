//! `asmc export`: a task spec as a USD stage, a ROS PoseArray document, or a cut list; a
//! building as one USD stage; or task specs written into their IFC model (`--format ifc
//! --model MODEL`).

use asmrep::export::ifc::{IfcError, IfcOptions};
use asmrep::export::ros::RosOptions;
use asmrep::spec::TaskSpec;
use clap::builder::PossibleValue;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// USD stage (text) for Isaac Sim: one rigid prim per unit.
    Usda,
    /// geometry_msgs/PoseArray-shaped JSON with per-unit pick-and-place metadata.
    Ros,
    /// The same ROS document as YAML.
    RosYaml,
    /// Cut list and material take-off (mm).
    Csv,
}

impl Format {
    /// The file extension of the format, for `asmc compile --out-dir`.
    pub fn extension(self) -> &'static str {
        match self {
            Format::Usda => "usda",
            Format::Ros => "ros.json",
            Format::RosYaml => "ros.yaml",
            Format::Csv => "csv",
        }
    }
}

/// The options every export format shares, for `asmc export` and `asmc compile --format`.
#[derive(clap::Args, Clone)]
pub struct ExportOptions {
    /// USD: add the wall and its openings as a translucent reference.
    #[arg(long)]
    pub with_wall: bool,
    /// ROS: the `header.frame_id` of the poses.
    #[arg(long, default_value = "world")]
    pub frame_id: String,
    /// ROS: how far above its target the gripper starts its approach, in metres.
    #[arg(long, default_value_t = 0.1)]
    pub approach_distance: f64,
}

/// What `asmc export` writes: one of the spec's own formats, or the model with its units.
#[derive(Clone, Copy)]
enum Target {
    Spec(Format),
    Ifc,
}

impl clap::ValueEnum for Target {
    fn value_variants<'a>() -> &'a [Self] {
        &[
            Target::Spec(Format::Usda),
            Target::Spec(Format::Ros),
            Target::Spec(Format::RosYaml),
            Target::Spec(Format::Csv),
            Target::Ifc,
        ]
    }

    fn to_possible_value(&self) -> Option<PossibleValue> {
        match self {
            Target::Spec(format) => format.to_possible_value(),
            Target::Ifc => Some(PossibleValue::new("ifc").help(
                "The IFC model (--model) with each spec's wall decomposed into its units (one SPEC per wall)",
            )),
        }
    }
}

#[derive(clap::Args)]
pub struct Args {
    /// The task spec (what `asmc compile` wrote), or a building (the `building.json` of `asmc
    /// build`, `--format usda`: one stage of all its walls); with `--format ifc`, one spec per
    /// wall of the model.
    #[arg(required = true)]
    specs: Vec<PathBuf>,
    #[arg(long, value_enum)]
    format: Target,
    /// IFC: the model the specs were compiled from, which the output is a copy of.
    #[arg(long)]
    model: Option<PathBuf>,
    /// IFC: also write the laying order as IfcTasks linked by IfcRelSequence (IFC4 and later).
    #[arg(long)]
    tasks: bool,
    /// Write here (default: standard output).
    #[arg(short, long)]
    output: Option<PathBuf>,
    #[command(flatten)]
    options: ExportOptions,
}

pub fn render(spec: &TaskSpec, format: Format, options: &ExportOptions) -> String {
    let ros = RosOptions {
        frame_id: options.frame_id.clone(),
        approach_distance: options.approach_distance,
    };
    match format {
        Format::Usda => asmrep::export::usda::to_usda(spec, options.with_wall),
        Format::Ros => asmrep::export::ros::to_json(spec, &ros),
        Format::RosYaml => asmrep::export::ros::to_yaml(spec, &ros),
        Format::Csv => asmrep::export::csv::to_csv(spec),
    }
}

pub fn run(args: Args) -> ExitCode {
    let format = match args.format {
        Target::Ifc => return run_ifc(&args),
        Target::Spec(format) => format,
    };
    let [spec_path] = args.specs.as_slice() else {
        eprintln!(
            "error: --format {} exports one spec; several are for --format ifc",
            format.extension()
        );
        return ExitCode::from(2);
    };
    if args.model.is_some() || args.tasks {
        eprintln!("error: --model and --tasks are for --format ifc");
        return ExitCode::from(2);
    }
    if crate::inputs::is_building(spec_path) {
        return export_building(spec_path, format, &args);
    }
    let spec = match crate::inputs::read_spec(spec_path) {
        Ok(spec) => spec,
        Err(failure) => return ExitCode::from(failure.code()),
    };
    if !(args.options.approach_distance.is_finite() && args.options.approach_distance >= 0.0) {
        eprintln!("error: --approach-distance must be a length in metres, 0 or more");
        return ExitCode::from(2);
    }
    let text = render(&spec, format, &args.options);
    match crate::inputs::write_output(args.output.as_deref(), text.as_bytes()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => ExitCode::from(failure.code()),
    }
}

/// A building document (what `asmc build` writes) as one USD stage of all its walls.
fn export_building(path: &Path, format: Format, args: &Args) -> ExitCode {
    if format != Format::Usda {
        eprintln!(
            "error: {} is a building: it exports as --format usda (export its walls' specs one by one for --format {})",
            path.display(),
            format.extension()
        );
        return ExitCode::from(2);
    }
    let (building, specs) = match crate::inputs::read_building(path) {
        Ok(read) => read,
        Err(failure) => return ExitCode::from(failure.code()),
    };
    let text = asmrep::export::usda::to_usda_building(&building, &specs, args.options.with_wall);
    match crate::inputs::write_output(args.output.as_deref(), text.as_bytes()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => ExitCode::from(failure.code()),
    }
}

/// `--format ifc`: every spec checked against the model before a byte is written, the copy
/// streamed into the output (atomically to a file).
fn run_ifc(args: &Args) -> ExitCode {
    let Some(model_path) = &args.model else {
        eprintln!("error: --format ifc needs --model MODEL.ifc, the model the specs were compiled from");
        return ExitCode::from(2);
    };
    let mut specs = Vec::with_capacity(args.specs.len());
    let mut texts = Vec::with_capacity(args.specs.len());
    for path in &args.specs {
        match crate::inputs::read_spec_text(path) {
            Ok((text, spec)) => {
                texts.push(text);
                specs.push(spec);
            }
            Err(failure) => return ExitCode::from(failure.code()),
        }
    }
    let bytes = match crate::files::read_bytes(model_path, crate::files::Kind::Model) {
        Ok(bytes) => bytes,
        Err(e) => {
            eprintln!("error: cannot read {}: {e}", model_path.display());
            return ExitCode::from(2);
        }
    };
    let color = std::io::stderr().is_terminal();
    let name = model_path.display().to_string();
    let step = match asmrep::elem::step::StepFile::index(bytes) {
        Ok(step) => step,
        Err((bytes, d)) => return model_failure(&name, &bytes, *d, color),
    };
    let options = IfcOptions { tasks: args.tasks };
    let export = match asmrep::export::ifc::prepare(&step, &specs, options) {
        Ok(export) => export,
        Err(IfcError::Model(d)) => return model_failure(&name, step.bytes(), *d, color),
        Err(IfcError::Spec { spec, mut diagnostic }) => {
            let name = args.specs[spec].display().to_string();
            // Not a place in the spec's text, so the renderer shows no file: the message does.
            diagnostic.message = format!("{name}: {}", diagnostic.message);
            let file = asmrep::SourceFile::new(name, texts[spec].clone());
            eprint!("{}", asmrep::report::render_human(&file, &[*diagnostic], color));
            return ExitCode::from(1);
        }
    };
    let written = match args.output.as_deref() {
        Some(path) if path != Path::new("-") => {
            crate::output::write_atomic_with(path, |out| export.write(out).map(drop)).map_err(|e| {
                eprintln!("error: cannot write {}: {e}", path.display());
                crate::inputs::Failure::Usage
            })
        }
        _ => export
            .write(&mut std::io::stdout().lock())
            .map(drop)
            .map_err(crate::inputs::stdout_failed),
    };
    match written {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => ExitCode::from(failure.code()),
    }
}

/// A diagnostic in the model, drawn on its text; exit 1 (bad input).
fn model_failure(name: &str, bytes: &[u8], diagnostic: asmrep::Diagnostic, color: bool) -> ExitCode {
    let (source, diagnostics) = asmrep::elem::with_source(name.to_string(), bytes, vec![diagnostic]);
    eprint!("{}", asmrep::report::render_human(&source, &diagnostics, color));
    ExitCode::from(1)
}
