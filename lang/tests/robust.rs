//! No input makes the checker or the formatter panic or hang: random bytes, random token
//! soup, and random edits of the shipped files. For each input the invariants of
//! `invariants::asm` hold (the fuzz target `asm` checks the same);
//! each input runs on its own thread with a deadline, so a hang fails the test.

mod invariants;

use asmrep::check::{analyze, StdlibOnly};
use asmrep::syntax::format;
use asmrep::SourceFile;
use proptest::prelude::*;
use std::time::Duration;

const DEADLINE: Duration = Duration::from_secs(20);

fn within_deadline(text: String) {
    let (done, wait) = std::sync::mpsc::channel();
    let shown = text.clone();
    let worker = std::thread::spawn(move || {
        invariants::asm(&text);
        let _ = done.send(());
    });
    if wait.recv_timeout(DEADLINE).is_err() && !worker.is_finished() {
        panic!("no answer within {DEADLINE:?} for {shown:?}");
    }
    if let Err(panic) = worker.join() {
        std::panic::resume_unwind(panic);
    }
}

const PIECES: &[&str] = &[
    "asmrep",
    " 1",
    "use",
    "std",
    "::",
    "formats",
    "bonds",
    "NF",
    "block",
    "pattern",
    "layout",
    "edge",
    "{",
    "}",
    "=",
    "\n",
    " ",
    "    ",
    "unit",
    "size",
    "bond",
    "running",
    "stack",
    "offset",
    "head_joint",
    "joint_range",
    "min_cut",
    "absorb",
    "align",
    "anchor",
    "wall_center",
    "10",
    "-3",
    "1/2",
    "7-5/8",
    "0.5",
    "mm",
    "in",
    "x",
    "×",
    "..",
    "with",
    "\"",
    "\"clay\"",
    "#",
    "# c\n",
    "\\",
    "é",
    "2DF",
    "10mm",
    "1/0",
    "99999999999999999999999999999999999999999",
];

fn shipped() -> Vec<String> {
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut texts = Vec::new();
    for dir in ["examples", "stdlib"] {
        for entry in std::fs::read_dir(root.join(dir)).unwrap() {
            let path = entry.unwrap().path();
            if path.extension().is_some_and(|e| e == "asm") {
                texts.push(std::fs::read_to_string(path).unwrap());
            }
        }
    }
    texts.sort();
    texts
}

/// Applies `edits` (position as a fraction of the length, bytes to delete, piece to insert).
fn edit(mut text: String, edits: &[(f64, usize, usize)]) -> String {
    for &(at, delete, piece) in edits {
        let mut start = ((text.len() as f64) * at) as usize;
        while !text.is_char_boundary(start) {
            start -= 1;
        }
        let mut end = (start + delete).min(text.len());
        while !text.is_char_boundary(end) {
            end += 1;
        }
        text.replace_range(start..end, PIECES[piece % PIECES.len()]);
    }
    text
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 300, ..ProptestConfig::default() })]

    #[test]
    fn random_bytes(bytes in prop::collection::vec(any::<u8>(), 0..600)) {
        within_deadline(String::from_utf8_lossy(&bytes).into_owned());
    }

    #[test]
    fn random_token_soup(pieces in prop::collection::vec(0..PIECES.len(), 0..300)) {
        within_deadline(pieces.iter().map(|&i| PIECES[i]).collect());
    }

    #[test]
    fn random_edits_of_valid_files(
        file in 0usize..16,
        edits in prop::collection::vec((0.0..1.0f64, 0usize..12, 0usize..64), 1..8),
    ) {
        let texts = shipped();
        within_deadline(edit(texts[file % texts.len()].clone(), &edits));
    }
}

/// The issue's floods: 5,000 `}` or unclosed `{`, on lines of their own or on one line, with a
/// long comment. Rendering their diagnostics took minutes (each against a fresh index of the
/// file, each drawing the long line); the deadline fails a return of that.
#[test]
fn brace_floods_are_answered() {
    let comment = format!("# {}\n", "x".repeat(50_000));
    within_deadline(format!("asmrep 1\n{}", "}\n".repeat(5_000)));
    within_deadline(format!("asmrep 1\n{}{comment}", "}".repeat(5_000)));
    within_deadline(format!("asmrep 1\n{}{comment}", "{\n".repeat(5_000)));
    within_deadline(format!("asmrep 1\n{}{comment}", "{".repeat(5_000)));
}

#[test]
fn deeply_nested_braces_do_not_overflow_the_stack() {
    within_deadline("block {\n".repeat(500));
    within_deadline(format!("pattern = a{}\n", " with { b = c".repeat(500)));
}

/// Every rule file under `tests/` and `examples/`, with its name.
fn every_rule_file() -> Vec<(std::path::PathBuf, String)> {
    fn walk(dir: &std::path::Path, out: &mut Vec<(std::path::PathBuf, String)>) {
        let mut entries: Vec<_> = std::fs::read_dir(dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .collect();
        entries.sort();
        for path in entries {
            if path.is_dir() {
                walk(&path, out);
            } else if path.extension().is_some_and(|e| e == "asm") {
                let text = std::fs::read_to_string(&path).unwrap();
                out.push((path, text));
            }
        }
    }
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut out = Vec::new();
    walk(&root.join("tests"), &mut out);
    walk(&root.join("examples"), &mut out);
    assert!(out.len() > 50, "{} rule files", out.len());
    out
}

/// What a reader of the diagnostics sees: code, severity, message, and where (line, column).
fn seen(file: &SourceFile) -> (Vec<String>, Option<asmrep::AsmRep>) {
    let analysis = analyze(file, &StdlibOnly);
    let index = asmrep::LineIndex::new(&file.text);
    let shown = analysis
        .diagnostics
        .iter()
        .map(|d| {
            let place = d.span.map(|span| index.span_start_end(&file.text, span));
            format!("{} {:?} {place:?} {}", d.code, d.severity, d.message)
        })
        .collect();
    (shown, analysis.asmrep)
}

/// Old Mac files end lines with a lone CR, Windows files with CRLF: each checks as its LF form
/// does (the same diagnostics at the same lines and columns, the same rules) and formats to the
/// LF form's canonical text.
#[test]
fn cr_and_crlf_files_check_and_format_as_their_lf_form() {
    for (path, text) in every_rule_file() {
        let lf = text.replace("\r\n", "\n");
        let expected = seen(&SourceFile::new("rules.asm", lf.clone()));
        let formatted = format(&lf);
        for ending in ["\r", "\r\n"] {
            let other = SourceFile::new("rules.asm", lf.replace('\n', ending));
            assert_eq!(seen(&other), expected, "{} with {ending:?}", path.display());
            assert_eq!(
                format(&other.text).map_err(|d| d.len()),
                formatted.clone().map_err(|d| d.len()),
                "{} with {ending:?}",
                path.display()
            );
        }
    }
}
