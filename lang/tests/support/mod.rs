//! The disk, for tests of the core (which reads none itself): rule files with their imports,
//! and models.
#![allow(dead_code)] // each test file uses a different part

use asmrep::check::{analyze, Analysis, FileLoader, FileSystem};
use asmrep::elem::{self, ExtractOptions, Loaded};
use asmrep::SourceFile;
use std::path::{Path, PathBuf};

pub mod asbuilt;
pub mod summary;

struct TestDisk;

impl FileSystem for TestDisk {
    fn read_to_string(&self, path: &Path) -> std::io::Result<String> {
        std::fs::read_to_string(path)
    }

    fn canonicalize(&self, path: &Path) -> std::io::Result<PathBuf> {
        path.canonicalize()
    }
}

/// Checks the rule file at `path`, imports relative to it.
pub fn analyze_file(path: &Path) -> (SourceFile, Analysis) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let file = SourceFile::new(path.display().to_string(), text);
    let analysis = analyze(&file, &FileLoader(TestDisk));
    (file, analysis)
}

/// The inputs of the golden case in `dir`: its rules (`rules.asm`, or `rules.json` in the AsmRep
/// JSON form), named as the spec names them, and the bytes of its `elem.json`.
pub fn case_inputs(dir: &Path) -> (SourceFile, Vec<u8>) {
    let name = if dir.join("rules.asm").exists() {
        "rules.asm"
    } else {
        "rules.json"
    };
    let text = std::fs::read_to_string(dir.join(name))
        .unwrap_or_else(|e| panic!("{}: a case has rules.asm or rules.json: {e}", dir.display()));
    let model = std::fs::read(dir.join("elem.json"))
        .unwrap_or_else(|e| panic!("{}: a case has elem.json: {e}", dir.display()));
    (SourceFile::new(name, text), model)
}

/// Reads the model at `path` as `asmc` does.
pub fn load_model(path: &Path, options: &ExtractOptions) -> Loaded {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    elem::read(&path.display().to_string(), bytes, options)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The spec of the first wall of `model` (ElemRep or ElemFile JSON) laid by `rules_file` (`.asm`,
/// or the AsmRep JSON form), as `asmc compile` writes it; the diagnostics, rendered, when an
/// error stops it.
pub fn spec_bytes(rules_file: &SourceFile, model: &[u8]) -> Result<Vec<u8>, String> {
    spec_written(rules_file, model, |spec| spec.to_vec())
}

/// [`spec_bytes`], the spec written by `write`.
pub fn spec_written(
    rules_file: &SourceFile,
    model: &[u8],
    mut write: impl FnMut(&asmrep::pipeline::Spec) -> Vec<u8>,
) -> Result<Vec<u8>, String> {
    let (rules, spans) = if rules_file.name.ends_with(".asm") {
        let analysis = asmrep::check::analyze(rules_file, &asmrep::check::StdlibOnly);
        match analysis.asmrep {
            Some(rules) => (rules, analysis.spans),
            None => {
                return Err(asmrep::report::render_human(
                    rules_file,
                    &analysis.diagnostics,
                    false,
                ))
            }
        }
    } else {
        asmrep::compile::input::rules_from_json(rules_file).map_err(|d| d.message)?
    };
    let walls = asmrep::elem::from_json(&String::from_utf8_lossy(model))
        .map_err(|d| {
            asmrep::report::render_human(
                &SourceFile::new("elem.json", String::from_utf8_lossy(model)),
                &[d],
                false,
            )
        })?
        .walls;
    let inputs = asmrep::pipeline::Inputs::new(&rules, &spans, rules_file, "elem.json", model);
    let wall = inputs.compile(&walls[0]);
    match wall.spec() {
        Some(spec) => Ok(write(&spec)),
        None => Err(asmrep::report::render_human(rules_file, &wall.diagnostics, false)),
    }
}
