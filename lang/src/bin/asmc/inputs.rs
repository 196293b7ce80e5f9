//! Reading the inputs shared by `compile` and `render`, and printing diagnostics.

use asmrep::asmrep::{AsmRep, RuleSpans};
use asmrep::compile::input;
use asmrep::{Diagnostic, ElemRep, SourceFile};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};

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

pub struct Rules {
    pub file: SourceFile,
    pub rules: AsmRep,
    pub spans: RuleSpans,
}

/// Reads rules: a `.asm` rule file (checked; its errors are reported) or, for `.json`, the
/// AsmRep JSON form.
pub fn read_rules(path: &Path) -> Result<Rules, Failure> {
    if path.extension().and_then(|e| e.to_str()) == Some("json") {
        let text = std::fs::read_to_string(path).map_err(|e| {
            eprintln!("error: cannot read rules {}: {e}", path.display());
            Failure::Usage
        })?;
        let file = SourceFile::new(path.display().to_string(), text);
        return match input::rules_from_json(&file) {
            Ok((rules, spans)) => Ok(Rules { file, rules, spans }),
            Err(d) => {
                print_diagnostics(&file, &[*d]);
                Err(Failure::Input)
            }
        };
    }
    let (file, analysis) = asmrep::check::analyze_path(path).map_err(|e| {
        eprintln!("error: cannot read rules {}: {e}", path.display());
        Failure::Usage
    })?;
    print_diagnostics(&file, &analysis.diagnostics);
    match analysis.asmrep {
        Some(rules) => Ok(Rules {
            file,
            rules,
            spans: analysis.spans,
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
    pub bytes: Vec<u8>,
    pub walls: Vec<ElemRep>,
}

pub fn read_model(elem: Option<&PathBuf>, ifc: Option<&PathBuf>) -> Result<Model, Failure> {
    let path = match (elem, ifc) {
        (Some(path), None) => path,
        (None, Some(path)) => {
            eprintln!(
                "error: {}: reading IFC directly comes with the IFC reader; convert it with `asmc elem` \
                 and pass --elem",
                path.display()
            );
            return Err(Failure::Usage);
        }
        _ => {
            eprintln!("error: give the geometry with exactly one of --elem ELEM.json or --ifc MODEL.ifc");
            return Err(Failure::Usage);
        }
    };
    let bytes = std::fs::read(path).map_err(|e| {
        eprintln!("error: cannot read model {}: {e}", path.display());
        Failure::Usage
    })?;
    let text = String::from_utf8_lossy(&bytes);
    let walls = input::walls_from_json(&text).map_err(|e| {
        eprintln!("error: {}: {e}", path.display());
        Failure::Input
    })?;
    Ok(Model {
        name: path.display().to_string(),
        bytes,
        walls,
    })
}

/// The walls to compile: the one named, every one (`all`), or the only one.
pub fn choose_walls(model: &Model, wall: Option<&str>, all: bool) -> Result<Vec<usize>, Failure> {
    match (wall, all) {
        (Some(_), true) => {
            eprintln!("error: --wall and --all exclude each other");
            Err(Failure::Usage)
        }
        (Some(wanted), false) => match input::select_wall(&model.walls, wanted) {
            Some(i) => Ok(vec![i]),
            None => {
                let known: Vec<&str> = model.walls.iter().map(|w| w.wall.id.as_str()).collect();
                eprintln!(
                    "error: {} has no wall {wanted:?}; its walls are: {}",
                    model.name,
                    known.join(", ")
                );
                Err(Failure::Usage)
            }
        },
        (None, true) => Ok((0..model.walls.len()).collect()),
        (None, false) if model.walls.len() == 1 => Ok(vec![0]),
        (None, false) => {
            eprintln!(
                "error: {} has {} walls: choose one with --wall ID_OR_NAME, or compile them all with --all",
                model.name,
                model.walls.len()
            );
            Err(Failure::Usage)
        }
    }
}

/// Diagnostics that point at a rule are shown in the rules file; the others (about the
/// geometry) as plain lines.
pub fn print_diagnostics(file: &SourceFile, diagnostics: &[Diagnostic]) {
    let color = std::io::stderr().is_terminal();
    eprint!(
        "{}",
        asmrep::report::render_human_or_plain(file, diagnostics, color)
    );
}

/// Reads a task spec (what `asmc compile` wrote), for `verify` and `export`.
pub fn read_spec(path: &Path) -> Result<asmrep::spec::TaskSpec, Failure> {
    let text = std::fs::read_to_string(path).map_err(|e| {
        eprintln!("error: cannot read {}: {e}", path.display());
        Failure::Usage
    })?;
    serde_json::from_str(&text).map_err(|e| {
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
