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

/// The VS Code grammar colours every section and enum value the checker's table has.
#[test]
fn the_textmate_grammar_knows_every_section_and_enum_value() {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../editors/vscode/syntaxes/asmrep.tmLanguage.json"
    );
    let grammar: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let words = |rule: &str| -> Vec<String> {
        let pattern = grammar["repository"][rule]["match"].as_str().unwrap();
        let inner = &pattern[pattern.find("\\b(").unwrap() + 3..];
        inner[..inner.find(")\\b").unwrap()]
            .split('|')
            .map(String::from)
            .collect()
    };
    let (sections, enums) = (words("definition"), words("enum"));
    for section in asmrep::check::schema::SECTIONS {
        assert!(
            sections.contains(&section.name.to_string()),
            "section {}",
            section.name
        );
    }
    for spec in asmrep::check::schema::ENUMS {
        for value in spec.values {
            assert!(
                enums.contains(&value.name.to_string()),
                "{} value {}",
                spec.name,
                value.name
            );
        }
    }
}
