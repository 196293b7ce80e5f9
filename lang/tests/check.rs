//! The check corpus: `tests/check/<case>/input.asm`, one mistake each (other `.asm` files in
//! the folder can be imported). Each case snapshots the human and the JSON report; when every
//! error carries a fix, applying the fixes must give a file that checks without errors (and
//! that fixed text is snapshotted too, for review). A case named `lower_…` is a file that
//! checks clean instead: it snapshots what it lowers to, the AsmRep.

use asmrep::check::{analyze, Analysis, MemoryLoader};
use asmrep::diagnostic::{apply_edits, Edit};
use asmrep::report::{render_human, to_json};
use asmrep::SourceFile;
use std::path::Path;

fn loader(case: &Path) -> MemoryLoader {
    let mut loader = MemoryLoader::default();
    for entry in std::fs::read_dir(case).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_some_and(|e| e == "asm") {
            let name = path.file_name().unwrap().to_string_lossy().into_owned();
            loader.files.insert(name, std::fs::read_to_string(&path).unwrap());
        }
    }
    loader
}

/// The first fix of every diagnostic that has one, skipping fixes that would overlap an
/// earlier one (two fixes for the same slip).
fn all_fixes(analysis: &Analysis) -> Vec<Edit> {
    let mut edits: Vec<Edit> = Vec::new();
    for d in &analysis.diagnostics {
        let Some(fix) = d.fixes.first() else { continue };
        let overlaps = fix.edits.iter().any(|e| {
            edits.iter().any(|o| {
                e.span.start < o.span.end.max(o.span.start + 1)
                    && o.span.start < e.span.end.max(e.span.start + 1)
            })
        });
        if !overlaps {
            edits.extend(fix.edits.iter().cloned());
        }
    }
    edits
}

fn run_case(case: &Path) {
    let text = std::fs::read_to_string(case.join("input.asm")).expect("a case has input.asm");
    let loader = loader(case);
    let file = SourceFile::new("input.asm", text.clone());
    let analysis = analyze(&file, &loader);
    let clean = case
        .file_name()
        .is_some_and(|n| n.to_string_lossy().starts_with("lower_"));
    if clean {
        assert_eq!(analysis.diagnostics, vec![], "a `lower_` case checks clean");
        insta::with_settings!({
            snapshot_path => case,
            prepend_module_to_snapshot => false,
            omit_expression => true,
        }, {
            insta::assert_json_snapshot!("asmrep", analysis.asmrep.expect("a clean rule file lowers"));
        });
        return;
    }
    assert!(
        !analysis.diagnostics.is_empty(),
        "an invalid file must get a diagnostic"
    );
    assert_eq!(analysis.asmrep.is_some(), !analysis.has_errors());
    let human = render_human(&file, &analysis.diagnostics, false);
    let json = serde_json::json!({ "files": [to_json(&file, &analysis.diagnostics)] });
    insta::with_settings!({
        snapshot_path => case,
        prepend_module_to_snapshot => false,
        omit_expression => true,
    }, {
        insta::assert_snapshot!("human", human);
        insta::assert_json_snapshot!("json", json);
        let every_error_fixable = analysis.diagnostics.iter().filter(|d| d.is_error()).all(|d| !d.fixes.is_empty());
        let edits = all_fixes(&analysis);
        if every_error_fixable && !edits.is_empty() {
            let fixed = apply_edits(&text, &edits);
            let again = analyze(&SourceFile::new("input.asm", fixed.clone()), &loader);
            let errors: Vec<_> = again.diagnostics.iter().filter(|d| d.is_error()).collect();
            assert!(errors.is_empty(), "the fixes leave errors: {errors:#?}\n{fixed}");
            insta::assert_snapshot!("fixed", fixed);
        }
    });
}

include!(concat!(env!("OUT_DIR"), "/cases_check.rs"));
