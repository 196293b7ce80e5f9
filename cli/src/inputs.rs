//! Reading the inputs shared by `compile`, `render` and `draw`, printing diagnostics, and writing
//! an output to a file or to standard output.

use crate::files::{self, FileBytes, ModelError};
use asmrep::asmrep::{AsmRep, RuleSpans};
use asmrep::building::document::Building;
use asmrep::compile::input;
use asmrep::elem::{ExtractOptions, LoadError};
use asmrep::pipeline::{Inputs, Wall};
use asmrep::spec::TaskSpec;
use asmrep::syntax::tree::UnitSystem;
use asmrep::{Diagnostic, ElemRep, SourceFile};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

/// The rules and the geometry, as `compile`, `render` and `draw` take them.
#[derive(clap::Args)]
pub struct RulesAndModel {
    /// The rules: a `.asm` rule file, or the AsmRep JSON form (`RULES.json`).
    pub rules: PathBuf,
    /// The geometry as ElemRep or ElemFile JSON (what `asmc elem` prints).
    #[arg(long)]
    pub elem: Option<PathBuf>,
    /// The geometry as an IFC model.
    #[arg(long)]
    pub ifc: Option<PathBuf>,
    /// The wall, by IFC GlobalId, name or `#id` (needed when the model has several).
    #[arg(long)]
    pub wall: Option<String>,
}

impl RulesAndModel {
    pub fn read(&self) -> Result<(Rules, Model), Failure> {
        let rules = read_rules(&self.rules)?;
        let model = read_model(self.elem.as_ref(), self.ifc.as_ref(), self.wall.as_deref())?;
        Ok((rules, model))
    }

    /// The task spec to draw: the rules compiled on the model, or, with no model given, `rules`
    /// read as a task spec (what `compile` or `replan` wrote).
    pub fn spec(&self) -> Result<TaskSpec, Failure> {
        if self.elem.is_none() && self.ifc.is_none() {
            if self.wall.is_some() {
                eprintln!("error: --wall chooses a wall of --ifc or --elem; a task spec has one wall");
                return Err(Failure::Usage);
            }
            return read_spec(&self.rules);
        }
        let (rules, model) = self.read()?;
        let job = rules.with(&model);
        let wall = compile_one(&job, &model, Shown::All)?;
        Ok(wall.spec().expect("compile_one lays the wall").task_spec())
    }
}

/// What went wrong before compiling: exit 1 (bad input) or 2 (usage, I/O).
pub enum Failure {
    Input,
    Usage,
}

impl Failure {
    pub fn code(&self) -> u8 {
        match self {
            Failure::Input => 1,
            Failure::Usage => 2,
        }
    }
}

/// Writes `bytes` to `output` (atomically) or, without one or for `-`, to standard output; an
/// output that cannot be written is a usage error.
pub fn write_output(output: Option<&Path>, bytes: &[u8]) -> Result<(), Failure> {
    match output {
        Some(path) if path != Path::new("-") => write_file(path, bytes),
        _ => print(bytes),
    }
}

/// Writes `bytes` to standard output. A full disk or a closed terminal is an error (exit 2); a
/// reader that stopped reading (`| head`) ends the run quietly.
pub fn print(bytes: &[u8]) -> Result<(), Failure> {
    use std::io::Write as _;
    let mut out = std::io::stdout().lock();
    match out.write_all(bytes).and_then(|()| out.flush()) {
        Ok(()) => Ok(()),
        Err(e) => Err(stdout_failed(e)),
    }
}

/// Reports an error writing standard output: the usage error (exit 2) it is, or nothing for a
/// closed pipe, whose reader has what it wanted.
pub fn stdout_failed(e: std::io::Error) -> Failure {
    if e.kind() == std::io::ErrorKind::BrokenPipe {
        std::process::exit(0);
    }
    eprintln!("error: cannot write to standard output: {e}");
    Failure::Usage
}

/// Writes `bytes` to `path` atomically; a file that cannot be written is a usage error.
pub fn write_file(path: &Path, bytes: &[u8]) -> Result<(), Failure> {
    crate::output::write_atomic(path, bytes).map_err(|e| {
        eprintln!("error: cannot write {}: {e}", path.display());
        Failure::Usage
    })
}

pub struct Rules {
    pub file: SourceFile,
    pub rules: AsmRep,
    pub spans: RuleSpans,
    /// The units the rule file writes its lengths in (metric for the JSON form, which is in mm).
    pub units: UnitSystem,
}

impl Rules {
    /// The rules with the model they are compiled against, for [`asmrep::pipeline`].
    pub fn with<'a>(&'a self, model: &'a Model) -> Inputs<'a> {
        Inputs::new(
            &self.rules,
            &self.spans,
            &self.file,
            &model.name,
            model.bytes.as_ref(),
        )
    }
}

/// Reads rules: a `.asm` rule file (checked; its errors are reported) or, for `.json`, the
/// AsmRep JSON form.
pub fn read_rules(path: &Path) -> Result<Rules, Failure> {
    if path.extension().and_then(|e| e.to_str()) == Some("json") {
        let text = files::read_text(path, files::Kind::Rules).map_err(|e| {
            eprintln!("error: cannot read rules {}: {e}", path.display());
            Failure::Usage
        })?;
        let file = SourceFile::new(path.display().to_string(), text);
        return match input::rules_from_json(&file) {
            Ok((rules, spans)) => Ok(Rules {
                file,
                rules,
                spans,
                units: UnitSystem::Metric,
            }),
            Err(d) => {
                print_diagnostics(&file, &[*d]);
                Err(Failure::Input)
            }
        };
    }
    let (file, analysis) = files::analyze_path(path).map_err(|e| {
        eprintln!("error: cannot read rules {}: {e}", path.display());
        Failure::Usage
    })?;
    print_diagnostics(&file, &analysis.diagnostics);
    match analysis.asmrep {
        Some(rules) => Ok(Rules {
            file,
            rules,
            spans: analysis.spans,
            units: analysis.tree.unit_system(),
        }),
        None if analysis.has_errors() => Err(Failure::Input),
        None => {
            eprintln!(
                "error: {} defines presets only; it has no rules (block, pattern, layout) to compile",
                path.display()
            );
            Err(Failure::Input)
        }
    }
}

pub struct Model {
    pub name: String,
    pub bytes: FileBytes,
    pub walls: Vec<ElemRep>,
    /// The junctions the model declares (`IfcRelConnectsPathElements`).
    pub connections: Vec<asmrep::elem::Connection>,
}

/// Reads the geometry: an IFC model (`--ifc`) or ElemRep JSON (`--elem`), keeping only the
/// wall `wall` names when given. The reader's warnings are printed; walls it could not read are
/// reported and left out.
pub fn read_model(
    elem: Option<&PathBuf>,
    ifc: Option<&PathBuf>,
    wall: Option<&str>,
) -> Result<Model, Failure> {
    let path = match (elem, ifc) {
        (Some(path), None) | (None, Some(path)) => path,
        _ => {
            eprintln!("error: give the geometry with exactly one of --elem ELEM.json or --ifc MODEL.ifc");
            return Err(Failure::Usage);
        }
    };
    let options = ExtractOptions {
        wall: wall.map(str::to_string),
        ..ExtractOptions::default()
    };
    read_model_at(path, &options)
}

/// Reads the geometry at `path` (IFC, or ElemRep JSON by its first byte), printing the reader's
/// warnings and the walls it could not read.
pub fn read_model_at(path: &Path, options: &ExtractOptions) -> Result<Model, Failure> {
    let color = std::io::stderr().is_terminal();
    let (loaded, bytes) = match files::load_model(path, options) {
        Ok(read) => read,
        Err(ModelError::Load(LoadError::Input { source, diagnostics })) => {
            eprint!("{}", asmrep::report::render_human(&source, &diagnostics, color));
            return Err(Failure::Input);
        }
        Err(ModelError::Io(e)) => {
            eprintln!("error: cannot read model {}: {e}", path.display());
            return Err(Failure::Usage);
        }
        Err(ModelError::Load(e)) => {
            eprintln!("error: {}: {e}", path.display());
            return Err(Failure::Usage);
        }
    };
    if let Some(source) = &loaded.source {
        eprint!(
            "{}",
            asmrep::report::render_human(source, &loaded.diagnostics, color)
        );
    }
    Ok(Model {
        name: path.display().to_string(),
        bytes,
        walls: loaded.elem.walls,
        connections: loaded.elem.connections,
    })
}

/// The walls to compile: every one (`all`), or the only one (the reader already kept just the
/// one `--wall` named).
pub fn choose_walls(model: &Model, all: bool) -> Result<Vec<usize>, Failure> {
    match model.walls.len() {
        0 => {
            eprintln!("error: {} has no wall that could be read", model.name);
            Err(Failure::Input)
        }
        1 => Ok(vec![0]),
        _ if all => Ok((0..model.walls.len()).collect()),
        n => {
            eprintln!(
                "error: {} has {n} walls: choose one with --wall ID_OR_NAME, or compile them all with --all",
                model.name
            );
            Err(Failure::Usage)
        }
    }
}

/// Whether [`compile_one`] shows the warnings too, or only errors.
#[derive(Clone, Copy, PartialEq, Eq)]
pub enum Shown {
    All,
    Errors,
}

/// Compiles the model's one wall (see [`choose_walls`]) and prints the diagnostics; an error in
/// them means no layout (exit 1). The wall returned has a layout.
pub fn compile_one<'a>(inputs: &'a Inputs<'a>, model: &'a Model, shown: Shown) -> Result<Wall<'a>, Failure> {
    let wall = inputs.compile(&model.walls[choose_walls(model, false)?[0]]);
    let printed: Vec<Diagnostic> = wall
        .diagnostics
        .iter()
        .filter(|d| shown == Shown::All || d.is_error())
        .cloned()
        .collect();
    print_diagnostics(inputs.rules_file, &printed);
    if wall.layout.is_none() {
        eprintln!("wall {}: not drawn (errors above)", wall.elem.wall.id);
        return Err(Failure::Input);
    }
    Ok(wall)
}

/// Diagnostics that point at a rule are shown in the rules file; the others (about the
/// geometry) as plain lines.
pub fn print_diagnostics(file: &SourceFile, diagnostics: &[Diagnostic]) {
    let color = std::io::stderr().is_terminal();
    eprint!("{}", asmrep::report::render_human(file, diagnostics, color));
}

/// Reads a task spec (what `asmc compile` wrote), for `verify` and `export`.
pub fn read_spec(path: &Path) -> Result<TaskSpec, Failure> {
    read_spec_text(path).map(|(_, spec)| spec)
}

/// A task spec's text (without a byte-order mark) and the spec it holds, for `replan`.
pub fn read_spec_text(path: &Path) -> Result<(String, TaskSpec), Failure> {
    let text = files::read_text(path, files::Kind::Spec).map_err(|e| {
        eprintln!("error: cannot read {}: {e}", path.display());
        Failure::Usage
    })?;
    parse_spec(path, &text).map(|spec| (text, spec))
}

/// The task spec in `text`, read from `path`.
fn parse_spec(path: &Path, text: &str) -> Result<TaskSpec, Failure> {
    serde_json::from_str(text).map_err(|e| {
        eprintln!(
            "error: {}:{}:{}: not a task spec: {e}",
            path.display(),
            e.line(),
            e.column()
        );
        eprintln!("  hint: a task spec is what `asmc compile` writes (format asmrep.taskspec/1)");
        Failure::Input
    })
}

/// Whether the file is a building document (what `asmc build` writes): its `format` says so
/// near its start.
pub fn is_building(path: &Path) -> bool {
    use std::io::Read;
    let mut head = [0u8; 256];
    let read = std::fs::File::open(path)
        .and_then(|mut f| f.read(&mut head))
        .unwrap_or(0);
    String::from_utf8_lossy(&head[..read]).contains(asmrep::building::document::FORMAT)
}

/// A building document and its walls' specs, read relative to it, in the order of its walls
/// (`None` for a wall errors stopped). A spec it names that cannot be read is bad input (exit
/// 1): the building is not all there.
pub fn read_building(path: &Path) -> Result<(Building, Vec<Option<TaskSpec>>), Failure> {
    let text = files::read_text(path, files::Kind::Spec).map_err(|e| {
        eprintln!("error: cannot read {}: {e}", path.display());
        Failure::Usage
    })?;
    let building: Building = serde_json::from_str(&text).map_err(|e| {
        eprintln!(
            "error: {}:{}:{}: not a building document: {e}",
            path.display(),
            e.line(),
            e.column()
        );
        eprintln!("  hint: a building document is what `asmc build` writes (format asmrep.building/1)");
        Failure::Input
    })?;
    let dir = path.parent().unwrap_or(Path::new(""));
    let mut specs = Vec::with_capacity(building.walls.len());
    for wall in &building.walls {
        let Some(name) = &wall.spec else {
            specs.push(None);
            continue;
        };
        let spec_path = dir.join(name);
        let text = files::read_text(&spec_path, files::Kind::Spec).map_err(|e| {
            eprintln!(
                "error: {}: cannot read the spec of wall {}, {}: {e}",
                path.display(),
                wall.id,
                spec_path.display()
            );
            eprintln!("  hint: a building's specs are beside it as `asmc build` wrote them; build it again");
            Failure::Input
        })?;
        specs.push(Some(parse_spec(&spec_path, &text)?));
    }
    Ok((building, specs))
}
