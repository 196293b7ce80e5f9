//! The shipped rule files: the design's sketch (verbatim), the paper's four configurations and
//! the stdlib check clean and are already in the canonical layout; the formatter is idempotent
//! on every `.asm` under `tests/`; `.asm` → AsmRep JSON → `.asm` → AsmRep JSON is the identity
//! for every example and every stdlib preset. The lowered AsmRep of each example is a snapshot.

mod support;

use asmrep::check::{analyze, StdlibOnly};
use asmrep::syntax::{format, format_asmrep};
use asmrep::{AsmRep, SourceFile};
use std::path::{Path, PathBuf};
use support::analyze_file;

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn asm_files(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else if path.extension().is_some_and(|e| e == "asm") {
                out.push(path);
            }
        }
    }
    out.sort();
    out
}

fn shipped() -> Vec<PathBuf> {
    let mut files = asm_files(&workspace().join("examples"));
    files.extend(asm_files(&workspace().join("stdlib")));
    assert!(files.len() >= 7, "{files:?}");
    files
}

/// SHA-256 of the rule-file sketch in the project's design (`shared/design.md`, kept beside the
/// repository, not in it): the shipped sketch must stay that example verbatim.
const DESIGN_SKETCH_SHA256: &str = "ec9c007ebc72db70bbd9838680ce3bc837c3f55c79de26c6cc71c9879ec66268";

#[test]
fn the_design_sketch_is_the_designs_example_verbatim() {
    let sketch = std::fs::read_to_string(workspace().join("examples/design_sketch.asm")).unwrap();
    assert_eq!(asmrep::spec::sha256_hex(sketch.as_bytes()), DESIGN_SKETCH_SHA256);
    // Where the design is at hand (a development checkout), the pinned hash is its example's.
    if let Ok(design) = std::fs::read_to_string(workspace().join("../shared/design.md")) {
        let start = design.find("asmrep 1 ").expect("the sketch");
        let end = start + design[start..].find("```").expect("the sketch's end");
        assert_eq!(sketch, &design[start..end]);
    }
}

#[test]
fn every_example_and_stdlib_file_checks_clean() {
    for path in shipped() {
        let (_, analysis) = analyze_file(&path);
        assert_eq!(analysis.diagnostics, vec![], "{}", path.display());
        let is_library = path.parent().unwrap().ends_with("stdlib");
        assert_eq!(analysis.asmrep.is_some(), !is_library, "{}", path.display());
    }
}

#[test]
fn fmt_leaves_the_shipped_files_unchanged() {
    for path in shipped() {
        let text = std::fs::read_to_string(&path).unwrap();
        assert_eq!(format(&text).unwrap(), text, "{}", path.display());
    }
}

#[test]
fn fmt_twice_equals_fmt_once_on_every_test_input() {
    let mut formatted = 0;
    for path in asm_files(&workspace().join("tests")).into_iter().chain(shipped()) {
        let text = std::fs::read_to_string(&path).unwrap();
        if let Ok(once) = format(&text) {
            formatted += 1;
            assert_eq!(format(&once).unwrap(), once, "{}", path.display());
        }
    }
    assert!(formatted > 40, "only {formatted} inputs formatted");
}

/// Lowers `text`, requiring it to be clean.
fn lower(name: &str, text: &str) -> AsmRep {
    let analysis = analyze(&SourceFile::new(name, text), &StdlibOnly);
    assert_eq!(analysis.diagnostics, vec![], "{name}:\n{text}");
    analysis.asmrep.unwrap_or_else(|| panic!("{name} has rules"))
}

fn assert_round_trip(name: &str, text: &str) {
    let rep = lower(name, text);
    let json = serde_json::to_string(&rep).unwrap();
    let back: AsmRep = serde_json::from_str(&json).unwrap();
    let asm = format_asmrep(&back);
    let again = lower(&format!("{name} (from JSON)"), &asm);
    assert_eq!(serde_json::to_string(&again).unwrap(), json, "{name}:\n{asm}");
    assert_eq!(
        format(&asm).unwrap(),
        asm,
        "format_asmrep writes the canonical layout"
    );
}

#[test]
fn json_round_trip_of_every_example() {
    for path in asm_files(&workspace().join("examples")) {
        let text = std::fs::read_to_string(&path).unwrap();
        assert_round_trip(&path.display().to_string(), &text);
    }
}

/// Every rule written out, `rake = leave` among them: `fmt --from-json` writes back what the
/// JSON holds, the fields written only when not their defaults too.
#[test]
fn json_round_trip_of_every_rule() {
    let text = include_str!("../../tests/grammar/valid/every_rule.asm");
    assert_round_trip("every_rule.asm", text);
}

/// The names a stdlib module defines.
fn presets(module: &str) -> Vec<String> {
    let text = asmrep::stdlib::module(module).unwrap().text;
    let (tree, _) = asmrep::syntax::parse(text);
    tree.entries()
        .filter_map(|e| e.name.as_ref().map(|n| n.text.to_string()))
        .collect()
}

#[test]
fn json_round_trip_of_every_stdlib_preset() {
    let layout = "layout {\n    align  = wall_center\n    anchor = unit_center\n}\n";
    let formats = presets("formats");
    let bonds = presets("bonds");
    assert!(formats.len() >= 8 && bonds.len() >= 4);
    for format in &formats {
        let text = format!(
            "asmrep 1\n\nblock = std::formats::{format}\n\npattern = std::bonds::running\n\n{layout}"
        );
        assert_round_trip(format, &text);
    }
    for bond in &bonds {
        let text =
            format!("asmrep 1\n\nblock = std::formats::NF\n\npattern = std::bonds::{bond}\n\n{layout}");
        assert_round_trip(bond, &text);
    }
}

#[test]
fn the_lowered_examples() {
    let examples = workspace().join("examples");
    for path in asm_files(&examples) {
        let (_, analysis) = analyze_file(&path);
        // Named by the path under examples/: the benchmark's cases each have a `rules.asm`.
        let relative = path.strip_prefix(&examples).unwrap().with_extension("");
        let name = relative.to_string_lossy().replace('/', "__");
        insta::assert_json_snapshot!(name, analysis.asmrep.unwrap());
    }
}

#[test]
fn the_readme_example_checks_clean_and_its_table_lists_every_field() {
    let readme = std::fs::read_to_string(workspace().join("README.md")).unwrap();
    let start = readme.find("```\nasmrep 1").expect("the README's example") + 4;
    let end = start + readme[start..].find("```").unwrap();
    lower("README.md", &readme[start..end]);
    for field in asmrep::check::schema::FIELDS {
        let row = format!("| `{}.{}` |", field.section.spec().json_path, field.name);
        assert!(readme.contains(&row), "README lacks {row}");
    }
}
