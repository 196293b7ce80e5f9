//! `asmc render`: compile one wall and draw its elevation (the paper's Figure 3) as SVG, or
//! draw a task spec's (a re-planned one shows its built units apart); or, for a building (the
//! `building.json` of `asmc build`), a storey's plan and each wall's elevation.

use crate::inputs::{self, Failure};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    inputs: inputs::RulesAndModel,
    /// Where to write the SVG (`-`: standard output); for a building, the storey's plan.
    #[arg(short, long, required_unless_present = "walls_dir")]
    output: Option<PathBuf>,
    /// A building: the storey to draw, by name (default: the first).
    #[arg(long)]
    storey: Option<String>,
    /// A building: write each laid wall's elevation here, as `<wall id>.svg`.
    #[arg(long)]
    walls_dir: Option<PathBuf>,
}

pub fn run(args: Args) -> ExitCode {
    match render(&args) {
        Ok(code) => code,
        Err(failure) => ExitCode::from(failure.code()),
    }
}

fn render(args: &Args) -> Result<ExitCode, Failure> {
    if inputs::is_building(&args.inputs.rules) {
        return render_building(args);
    }
    if args.storey.is_some() || args.walls_dir.is_some() {
        eprintln!(
            "error: --storey and --walls-dir draw a building (the building.json of `asmc build`); {} is not one",
            args.inputs.rules.display()
        );
        return Err(Failure::Usage);
    }
    let svg = asmrep::render::elevation_svg(&args.inputs.spec()?);
    inputs::write_output(args.output.as_deref(), svg.as_bytes())?;
    Ok(ExitCode::SUCCESS)
}

/// The storey's plan to `--output`, each wall's elevation into `--walls-dir`.
fn render_building(args: &Args) -> Result<ExitCode, Failure> {
    let path = &args.inputs.rules;
    let given = &args.inputs;
    if given.elem.is_some() || given.ifc.is_some() || given.wall.is_some() {
        eprintln!(
            "error: {} is a building: its walls are laid already (--elem, --ifc and --wall are for rules)",
            path.display()
        );
        return Err(Failure::Usage);
    }
    let (building, specs) = inputs::read_building(path)?;
    if let Some(output) = &args.output {
        let storey = match &args.storey {
            None => building.storeys.first(),
            Some(name) => building.storeys.iter().find(|s| &s.name == name),
        };
        let Some(storey) = storey else {
            let names: Vec<&str> = building.storeys.iter().map(|s| s.name.as_str()).collect();
            return Err(match &args.storey {
                Some(name) => {
                    eprintln!(
                        "error: {} has no storey `{name}`; its storeys: {}",
                        path.display(),
                        names.join(", ")
                    );
                    Failure::Usage
                }
                None => {
                    eprintln!("error: {} has no storeys: no walls to draw", path.display());
                    Failure::Input
                }
            });
        };
        let svg = asmrep::render::storey_plan_svg(&building, &specs, storey);
        inputs::write_output(Some(output), svg.as_bytes())?;
    }
    if let Some(dir) = &args.walls_dir {
        write_elevations(dir, &building, &specs)?;
    }
    Ok(ExitCode::SUCCESS)
}

/// Each laid wall's elevation, named as `asmc build` names its spec.
fn write_elevations(
    dir: &Path,
    building: &asmrep::building::document::Building,
    specs: &[Option<asmrep::spec::TaskSpec>],
) -> Result<(), Failure> {
    std::fs::create_dir_all(dir).map_err(|e| {
        eprintln!("error: cannot create {}: {e}", dir.display());
        Failure::Usage
    })?;
    for (wall, spec) in building.walls.iter().zip(specs) {
        let (Some(name), Some(spec)) = (&wall.spec, spec) else {
            continue;
        };
        let stem = Path::new(name).file_stem().unwrap_or(wall.id.as_ref());
        let svg = asmrep::render::elevation_svg(spec);
        let file = dir.join(format!("{}.svg", stem.to_string_lossy()));
        inputs::write_file(&file, svg.as_bytes())?;
    }
    Ok(())
}
