//! Generates one `#[test]` function per golden-file case.
//!
//! Test cases are data: `tests/<suite>/<case>/` folders at the workspace root. For each suite
//! this writes `$OUT_DIR/cases_<suite>.rs`, a list of test functions that call the suite's
//! `run_case(&Path)`; the harness `<crate>/tests/<suite>.rs` includes it with
//! `include!(concat!(env!("OUT_DIR"), "/cases_<suite>.rs"))`. A new folder is a new test.

use std::fmt::Write as _;
use std::path::Path;

fn main() {
    let manifest = std::env::var("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR");
    let out_dir = std::env::var("OUT_DIR").expect("cargo sets OUT_DIR");
    let tests = Path::new(&manifest).join("../tests");
    println!("cargo:rerun-if-changed={}", tests.display());
    let Ok(suites) = std::fs::read_dir(&tests) else {
        return;
    };
    for suite in sorted_dirs(suites) {
        let suite_name = suite.file_name().unwrap().to_string_lossy().into_owned();
        let mut code = String::new();
        for case in sorted_dirs(std::fs::read_dir(&suite).expect("a suite folder is readable")) {
            let case_name = case.file_name().unwrap().to_string_lossy().into_owned();
            let path = case.canonicalize().expect("a case folder has a path");
            writeln!(
                code,
                "#[test]\nfn {}() {{ run_case(::std::path::Path::new({:?})); }}",
                identifier(&case_name),
                path.display().to_string()
            )
            .unwrap();
        }
        let target = Path::new(&out_dir).join(format!("cases_{}.rs", identifier(&suite_name)));
        std::fs::write(target, code).expect("OUT_DIR is writable");
    }
}

fn sorted_dirs(entries: std::fs::ReadDir) -> Vec<std::path::PathBuf> {
    let mut dirs: Vec<_> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.is_dir())
        .collect();
    dirs.sort();
    dirs
}

fn identifier(name: &str) -> String {
    let mut id: String = name
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() {
                c.to_ascii_lowercase()
            } else {
                '_'
            }
        })
        .collect();
    if id.starts_with(|c: char| c.is_ascii_digit()) {
        id.insert(0, '_');
    }
    id
}
