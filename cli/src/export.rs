//! `asmc export`: a task spec as a USD stage, a ROS PoseArray document, or a cut list.

use asmrep::export::ros::RosOptions;
use asmrep::spec::TaskSpec;
use std::path::PathBuf;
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

#[derive(clap::Args)]
pub struct Args {
    /// The task spec (what `asmc compile` wrote).
    spec: PathBuf,
    #[arg(long, value_enum)]
    format: Format,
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
    let spec = match crate::inputs::read_spec(&args.spec) {
        Ok(spec) => spec,
        Err(failure) => return ExitCode::from(failure.code()),
    };
    if !(args.options.approach_distance.is_finite() && args.options.approach_distance >= 0.0) {
        eprintln!("error: --approach-distance must be a length in metres, 0 or more");
        return ExitCode::from(2);
    }
    let text = render(&spec, args.format, &args.options);
    match crate::inputs::write_output(args.output.as_deref(), text.as_bytes()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => ExitCode::from(failure.code()),
    }
}
