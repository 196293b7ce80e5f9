//! Formatter cases: `tests/fmt/<case>/input.asm` → a snapshot of the canonical layout.
//! For each case: formatting twice changes nothing more, every comment survives in order,
//! and the file means the same (same diagnostics codes, same AsmRep) before and after.

use asmrep::check::{analyze, StdlibOnly};
use asmrep::syntax::{format, parse};
use asmrep::SourceFile;
use std::path::Path;

fn run_case(case: &Path) {
    let text = std::fs::read_to_string(case.join("input.asm")).expect("a case has input.asm");
    let formatted = format(&text).expect("a formatter case parses");
    assert_eq!(format(&formatted).as_ref(), Ok(&formatted), "idempotent");

    let comments = |t: &str| -> Vec<String> {
        parse(t)
            .0
            .comments
            .iter()
            .map(|c| c.text.trim_end().to_string())
            .collect()
    };
    assert_eq!(
        comments(&formatted),
        comments(&text),
        "every comment kept, in order"
    );

    let before = analyze(&SourceFile::new("input.asm", text.clone()), &StdlibOnly);
    let after = analyze(&SourceFile::new("input.asm", formatted.clone()), &StdlibOnly);
    let codes = |a: &asmrep::check::Analysis| a.diagnostics.iter().map(|d| d.code).collect::<Vec<_>>();
    assert_eq!(codes(&after), codes(&before));
    assert_eq!(after.asmrep, before.asmrep);

    insta::with_settings!({
        snapshot_path => case,
        prepend_module_to_snapshot => false,
        omit_expression => true,
    }, {
        insta::assert_snapshot!("formatted", formatted);
    });
}

include!(concat!(env!("OUT_DIR"), "/cases_fmt.rs"));
