//! `asmc build`: a whole building from its project file (`asmrep.toml`): the model read once,
//! the wall graph, every matched wall laid around its junctions in parallel, and
//! `DIR/walls/<id>.json` (each wall's task spec) plus `DIR/building.json` written atomically.

use crate::inputs::{self, Failure, Rules};
use crate::progress::Progress;
use asmrep::building::assemble::{self, WallOutcome, WallSummary};
use asmrep::building::document::BuildingSource;
use asmrep::building::{graph::WallGraph, plan, DEFAULT_TOLERANCE_MM};
use asmrep::compile::input;
use asmrep::elem::ExtractOptions;
use asmrep::pipeline::Inputs;
use asmrep::project;
use asmrep::SourceFile;
use rayon::prelude::*;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// The project file (default: `asmrep.toml` in the current folder).
    project: Option<PathBuf>,
    /// Where to write `walls/<id>.json` and `building.json` (default: `build/` beside the
    /// project file).
    #[arg(long)]
    out_dir: Option<PathBuf>,
    /// How far apart (mm) two walls' faces may be and still meet.
    #[arg(long, value_name = "MM", default_value_t = DEFAULT_TOLERANCE_MM)]
    junction_tolerance: f64,
    /// Print every wall's warnings and advice in full (by default: each kind once per rule
    /// file, with how many walls have it; errors are always printed in full).
    #[arg(long)]
    all_warnings: bool,
}

pub fn run(args: Args) -> ExitCode {
    match build(&args) {
        Ok(code) => code,
        Err(failure) => ExitCode::from(failure.code()),
    }
}

/// A wall's result, in the model's order whatever order the threads finish in.
struct Laid {
    outcome: WallOutcome,
    diagnostics: Vec<asmrep::Diagnostic>,
    written: Result<(), String>,
}

fn build(args: &Args) -> Result<ExitCode, Failure> {
    if !(args.junction_tolerance.is_finite() && args.junction_tolerance >= 0.0) {
        eprintln!("error: --junction-tolerance must be a length in mm of 0 or more");
        return Err(Failure::Usage);
    }
    let project_path = args
        .project
        .clone()
        .unwrap_or_else(|| PathBuf::from(asmrep::project::FILE_NAME));
    let text = crate::files::read_text(&project_path, crate::files::Kind::Rules).map_err(|e| {
        eprintln!("error: cannot read project {}: {e}", project_path.display());
        eprintln!("  hint: `asmc build` reads an asmrep.toml naming the model and the rules of its walls");
        Failure::Usage
    })?;
    let file = SourceFile::new(project_path.display().to_string(), text);
    let (project, diagnostics) = project::parse(&file);
    inputs::print_diagnostics(&file, &diagnostics);
    let project = match project {
        Some(p) if !diagnostics.iter().any(|d| d.is_error()) => p,
        _ => return Err(Failure::Input),
    };
    let base = project_path.parent().unwrap_or(Path::new("")).to_path_buf();
    let Some(model) = &project.model else {
        eprintln!("error: {}: names no model", project_path.display());
        eprintln!("  hint: add `model = \"house.ifc\"` (a path relative to the project file)");
        return Err(Failure::Input);
    };
    let model_path = lexically_clean(&base.join(&model.value));
    let model = inputs::read_model_at(&model_path, &ExtractOptions::default())?;
    if model.walls.is_empty() {
        eprintln!("error: {} has no wall that could be read", model.name);
        return Err(Failure::Input);
    }
    // Each rule file once, however many walls it lays.
    let assignment = project.assign(&model.walls);
    let mut rules: Vec<Rules> = Vec::with_capacity(project.walls.len());
    let mut failed = false;
    for rule in &project.walls {
        match inputs::read_rules(&base.join(&rule.rules.value)) {
            Ok(r) => rules.push(r),
            Err(Failure::Usage) => return Err(Failure::Usage),
            Err(Failure::Input) => failed = true,
        }
    }
    if failed {
        return Err(Failure::Input);
    }
    let graph = WallGraph::of(&model.walls, args.junction_tolerance)
        .with_connections(&model.walls, &model.connections);
    let rules_of: Vec<Option<&asmrep::AsmRep>> =
        assignment.iter().map(|a| a.map(|k| &rules[k].rules)).collect();
    let plan = plan(&model.walls, &graph, &rules_of);
    for d in graph.diagnostics.iter().chain(&plan.diagnostics) {
        eprintln!("warning[{}]: {}", d.code, d.message);
    }
    let unmatched = project::Project::unmatched(&assignment, &model.walls);
    if !unmatched.is_empty() {
        eprintln!(
            "warning: {} wall(s) match no [[walls]] entry of {} and are not laid: {}",
            unmatched.len(),
            project_path.display(),
            unmatched.join(", ")
        );
    }

    let out_dir = args.out_dir.clone().unwrap_or_else(|| base.join("build"));
    let walls_dir = out_dir.join("walls");
    std::fs::create_dir_all(&walls_dir).map_err(|e| {
        eprintln!("error: cannot create {}: {e}", walls_dir.display());
        Failure::Usage
    })?;
    // The model hashed once for every wall's `source`, not once per rule file or wall.
    let model_sha256 = asmrep::spec::sha256_hex(model.bytes.as_ref());
    let jobs: Vec<Inputs> = rules
        .iter()
        .map(|r| {
            Inputs::new(&r.rules, &r.spans, &r.file, &model.name, model.bytes.as_ref())
                .with_model_sha256(model_sha256.clone())
        })
        .collect();
    let names = input::spec_file_names(model.walls.iter().map(|w| w.wall.id.as_str()), "json");
    let progress = Progress::new(model.walls.len());
    let lay = |w: usize| -> Laid {
        let Some(k) = assignment[w] else {
            progress.tick();
            return Laid {
                outcome: WallOutcome {
                    rules: None,
                    spec: None,
                    summary: None,
                    warnings: 0,
                    errors: 0,
                },
                diagnostics: Vec::new(),
                written: Ok(()),
            };
        };
        let wall_plan = &plan.walls[w];
        let laid = assemble::lay_wall(&jobs[k], wall_plan);
        let mut written = Ok(());
        let mut spec_name = None;
        if let Some(spec) = laid.spec() {
            let path = walls_dir.join(&names[w]);
            written =
                crate::output::write_atomic_unsynced(&path, |out| crate::spec_writer::write_spec(&spec, out))
                    .map_err(|e| format!("cannot write {}: {e}", path.display()));
            spec_name = Some(format!("walls/{}", names[w]));
        }
        let errors = laid.diagnostics.iter().filter(|d| d.is_error()).count();
        let bed_max = rules[k].rules.layout.gauge.bed_joint_range.max;
        progress.tick();
        Laid {
            outcome: WallOutcome {
                rules: Some(project.walls[k].rules.value.clone()),
                spec: spec_name,
                summary: laid.layout.as_ref().map(|l| WallSummary::of(l, bed_max)),
                warnings: laid.diagnostics.len() - errors,
                errors,
            },
            diagnostics: laid.diagnostics,
            written,
        }
    };
    let results: Vec<Laid> = (0..model.walls.len()).into_par_iter().map(lay).collect();
    progress.done();

    let mut io_errors = 0;
    let mut warned = Warned::default();
    for (w, result) in results.iter().enumerate() {
        let id = &model.walls[w].wall.id;
        let (errors, warnings): (Vec<_>, Vec<_>) = result
            .diagnostics
            .iter()
            .cloned()
            .partition(asmrep::Diagnostic::is_error);
        if let Some(k) = assignment[w] {
            let shown = if args.all_warnings {
                [errors, warnings].concat()
            } else {
                warned.note(k, id, warnings);
                errors
            };
            if !shown.is_empty() {
                eprintln!("wall {id}:");
                inputs::print_diagnostics(&rules[k].file, &shown);
            }
        }
        if let Err(e) = &result.written {
            io_errors += 1;
            eprintln!("error: wall {id}: {e}");
        }
    }
    warned.print(&rules, &project);
    let outcomes: Vec<WallOutcome> = results.into_iter().map(|r| r.outcome).collect();
    let source = BuildingSource {
        project: project_path.display().to_string(),
        model: model.name.clone(),
        model_sha256,
    };
    let building = assemble::document(source, &model.walls, &graph, &plan, &outcomes);
    // The specs reach the disk before the document that lists them.
    if let Err(e) = crate::output::sync_file_system(&walls_dir) {
        eprintln!(
            "error: cannot flush the wall specs under {} to disk: {e}",
            walls_dir.display()
        );
        return Err(Failure::Usage);
    }
    let building_path = out_dir.join("building.json");
    if let Err(e) = crate::output::write_atomic_with(&building_path, |out| building.write(out)) {
        eprintln!("error: cannot write {}: {e}", building_path.display());
        return Err(Failure::Usage);
    }
    let t = &building.totals;
    eprintln!(
        "{:>7} {:>10} {:>9} {:>10} {:>7} {:>5} {:>5} {:>9}\n{:>7} {:>10} {:>9} {:>10} {:>7} {:>5} {:>5} {:>9}",
        "walls", "laid", "units", "cuts", "bonded", "butt", "ties", "warnings",
        t.walls, t.laid, t.units, t.cuts, t.bonded, t.butt, t.ties, t.warnings
    );
    eprintln!(
        "wrote {} and {} wall spec(s) under {}",
        building_path.display(),
        t.laid,
        walls_dir.display()
    );
    Ok(if io_errors > 0 {
        ExitCode::from(2)
    } else if t.errors > 0 {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    })
}

/// Each kind of warning of each rule file, once: the first in full, then how many there are and
/// in which walls, so a building of a thousand walls does not print a thousand copies of one
/// advice.
#[derive(Default)]
struct Warned {
    /// (rule file, code) → the first diagnostic, how many, and the walls' ids.
    kinds: std::collections::BTreeMap<(usize, String), Kind>,
}

struct Kind {
    first: asmrep::Diagnostic,
    count: usize,
    walls: Vec<String>,
}

/// How many walls' ids a summary line names.
const WALLS_NAMED: usize = 5;

impl Warned {
    fn note(&mut self, rules: usize, wall: &str, warnings: Vec<asmrep::Diagnostic>) {
        for d in warnings {
            let kind = self
                .kinds
                .entry((rules, d.code.to_string()))
                .or_insert_with(|| Kind {
                    first: d,
                    count: 0,
                    walls: Vec::new(),
                });
            kind.count += 1;
            if kind.walls.last().map(String::as_str) != Some(wall) {
                kind.walls.push(wall.to_string());
            }
        }
    }

    fn print(&self, rules: &[Rules], project: &project::Project) {
        for ((k, code), kind) in &self.kinds {
            eprintln!("wall {}:", kind.walls[0]);
            inputs::print_diagnostics(&rules[*k].file, std::slice::from_ref(&kind.first));
            if kind.count == 1 {
                continue;
            }
            let named = kind.walls[..kind.walls.len().min(WALLS_NAMED)].join(", ");
            let more = if kind.walls.len() > WALLS_NAMED {
                ", …"
            } else {
                ""
            };
            eprintln!(
                "  {code}: {} in {} wall(s) laid with {} ({named}{more}); the first above, --all-warnings prints each",
                kind.count,
                kind.walls.len(),
                project.walls[*k].rules.value
            );
        }
    }
}

/// `path` with `dir/..` pairs taken out, so that the spec names `tests/fixtures/x.ifc`, not
/// `tests/building/a/../../fixtures/x.ifc`.
fn lexically_clean(path: &Path) -> PathBuf {
    use std::path::Component;
    let mut out: Vec<Component> = Vec::new();
    for c in path.components() {
        match (c, out.last()) {
            (Component::CurDir, _) => {}
            (Component::ParentDir, Some(Component::Normal(_))) => {
                out.pop();
            }
            _ => out.push(c),
        }
    }
    out.iter().collect()
}
