//! `asmrep::grammar`: the Lark and GBNF prints of the grammar are snapshots (review them as
//! grammars: a field or value of the table missing from them is a bug), and the two corpora
//! the grammar is tested against are checked here against the checker itself:
//! `tests/grammar/valid/*.asm` must check clean and every `tests/grammar/invalid/*.asm` must
//! get a diagnostic, for the reason its first line gives. `tests/python/test_grammar.py` then
//! runs real grammar engines (Lark, a GBNF engine) over both corpora and the shipped files.

mod support;

use std::path::Path;
use support::analyze_file;

#[test]
fn lark() {
    insta::assert_snapshot!(asmrep::grammar::grammar().to_lark());
}

#[test]
fn gbnf() {
    insta::assert_snapshot!(asmrep::grammar::grammar().to_gbnf());
}

fn run_case(case: &Path) {
    let mut files: Vec<_> = std::fs::read_dir(case)
        .unwrap()
        .map(|entry| entry.unwrap().path())
        .filter(|path| path.extension().is_some_and(|e| e == "asm"))
        .collect();
    files.sort();
    assert!(files.len() >= 3, "{files:?}");
    let invalid = case.ends_with("invalid");
    let mut report = String::new();
    for path in &files {
        let name = path.file_name().unwrap().to_string_lossy();
        let (file, analysis) = analyze_file(path);
        if !invalid {
            assert_eq!(analysis.diagnostics, vec![], "{name}");
            continue;
        }
        assert!(
            file.text.starts_with("# Invalid: "),
            "{name} starts with a comment saying why it is invalid"
        );
        assert!(!analysis.diagnostics.is_empty(), "{name} checks clean");
        report.push_str(&format!("{name}\n"));
        for d in &analysis.diagnostics {
            report.push_str(&format!("    {} {}\n", d.code, d.message));
        }
    }
    if invalid {
        insta::with_settings!({
            snapshot_path => case,
            prepend_module_to_snapshot => false,
            omit_expression => true,
        }, {
            insta::assert_snapshot!("diagnostics", report);
        });
    }
}

include!(concat!(env!("OUT_DIR"), "/cases_grammar.rs"));
