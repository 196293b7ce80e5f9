//! What must hold for any input of the core, one function per fuzz target: the cargo-fuzz
//! targets (`fuzz/fuzz_targets/`) include this file, and `tests/robust.rs` and
//! `tests/fuzz_regressions.rs` call it too, so a crash the fuzzer finds replays here through
//! the same code path. Each function panics when an invariant fails.
#![allow(dead_code)] // each includer uses a different part

use asmrep::check::{analyze, StdlibOnly};
use asmrep::diagnostic::apply_edits;
use asmrep::elem::{self, ElemFile, ExtractOptions, LoadError};
use asmrep::report::{render_human, to_json};
use asmrep::spec::TaskSpec;
use asmrep::syntax::format;
use asmrep::{Diagnostic, SourceFile, Span};

/// Applying every fix is one more analysis each; past this many the input is slow to run for
/// little more coverage (the spans of every fix are still checked).
const FIXES_APPLIED: usize = 8;

/// [`asm`] on the text of `bytes` (invalid UTF-8 replaced, as a lossy reader would).
pub fn asm_bytes(bytes: &[u8]) {
    asm(&String::from_utf8_lossy(bytes));
}

/// The `.asm` parser, checker and formatter: no panic; every place a diagnostic names (its
/// span, labels and fix edits) lies in the text on character boundaries, a fix's edits do not
/// overlap, and an applied fix gives a text the checker reads; the diagnostics are sorted and
/// render; a file lowers only without errors; `fmt` is idempotent and keeps the meaning.
pub fn asm(text: &str) {
    let file = SourceFile::new("fuzz.asm", text);
    let analysis = analyze(&file, &StdlibOnly);
    for d in &analysis.diagnostics {
        let place = d.span.expect("the checker places every diagnostic in the file");
        for span in std::iter::once(place).chain(d.labels.iter().map(|l| l.span)) {
            assert_in(text, span);
        }
        for fix in &d.fixes {
            let mut spans: Vec<Span> = fix.edits.iter().map(|e| e.span).collect();
            spans.iter().for_each(|&span| assert_in(text, span));
            spans.sort_by_key(|s| (s.start, s.end));
            assert!(
                spans.windows(2).all(|w| w[0].end <= w[1].start),
                "the edits of the fix {:?} overlap",
                fix.message
            );
        }
    }
    let positions: Vec<usize> = analysis
        .diagnostics
        .iter()
        .filter_map(|d| d.span)
        .map(|s| s.start)
        .collect();
    assert!(
        positions.windows(2).all(|w| w[0] <= w[1]),
        "diagnostics are sorted"
    );
    if analysis.asmrep.is_some() {
        assert!(!analysis.has_errors());
    }
    render_human(&file, &analysis.diagnostics, false);
    to_json(&file, &analysis.diagnostics);
    for fix in analysis
        .diagnostics
        .iter()
        .flat_map(|d| &d.fixes)
        .take(FIXES_APPLIED)
    {
        let fixed = apply_edits(text, &fix.edits);
        analyze(&SourceFile::new("fuzz.asm", fixed), &StdlibOnly);
    }
    if let Ok(once) = format(text) {
        assert_eq!(format(&once).as_ref(), Ok(&once), "fmt is idempotent");
        if let Some(rep) = &analysis.asmrep {
            let again = analyze(&SourceFile::new("fuzz.asm", once), &StdlibOnly);
            assert_eq!(again.asmrep.as_ref(), Some(rep), "fmt keeps the meaning");
        }
    }
}

/// What `asmc elem` does with a model's bytes (IFC, or ElemRep JSON): no panic; every
/// diagnostic lies in the text it is rendered against, and renders; every number of every wall
/// it returns is finite; both outputs print.
pub fn ifc(bytes: &[u8]) {
    match elem::read("fuzz.ifc", bytes.to_vec(), &ExtractOptions::default()) {
        Ok(loaded) => {
            for rep in &loaded.elem.walls {
                assert_finite(rep);
            }
            if let Some(source) = &loaded.source {
                render(source, &loaded.diagnostics);
            }
            elem::to_json(&loaded.elem);
            elem::to_table(&loaded.elem);
        }
        Err(LoadError::Input { source, diagnostics }) => render(&source, &diagnostics),
        Err(LoadError::NoSuchWall { .. } | LoadError::NoSuchReference { .. }) => {}
    }
}

/// The JSON readers on any bytes: the ElemRep (which reads back what it writes), the rules
/// (`--rules x.json`), and the task spec with `verify` run on it: no panic.
pub fn json_verify(bytes: &[u8]) {
    let text = String::from_utf8_lossy(bytes);
    if let Ok(file) = elem::from_json(&text) {
        let written = elem::to_json(&file);
        let read: ElemFile = elem::from_json(&written).expect("the ElemRep reads back");
        assert_eq!(read, file, "the ElemRep JSON round-trips");
    }
    let _ = asmrep::compile::input::rules_from_json(&SourceFile::new("fuzz.json", text.clone()));
    if let Ok(spec) = serde_json::from_str::<TaskSpec>(&text) {
        asmrep::verify::verify(&spec);
    }
}

fn assert_in(text: &str, span: Span) {
    assert!(
        span.start <= span.end && span.end <= text.len(),
        "{span:?} in {} bytes",
        text.len()
    );
    assert!(
        text.is_char_boundary(span.start) && text.is_char_boundary(span.end),
        "{span:?} is not on character boundaries"
    );
}

/// Renders `diagnostics` against `source`, after checking that each lies in it.
fn render(source: &SourceFile, diagnostics: &[Diagnostic]) {
    for d in diagnostics {
        for span in d.span.into_iter().chain(d.labels.iter().map(|l| l.span)) {
            assert_in(&source.text, span);
        }
    }
    render_human(source, diagnostics, false);
}

fn assert_finite(rep: &elem::ElemRep) {
    let w = &rep.wall;
    let mut numbers: Vec<f64> = [w.origin, w.x_axis, w.y_axis, w.z_axis].concat();
    numbers.extend([w.length, w.height, w.thickness]);
    for o in &rep.openings {
        numbers.extend([o.x_min, o.x_max, o.z_min, o.z_max]);
    }
    if let Some(r) = &rep.reference {
        numbers.extend(r.centroid.iter().chain(&r.axis).copied());
        numbers.extend([r.offset, r.face_x]);
    }
    assert!(
        numbers.iter().all(|x| x.is_finite()),
        "the wall {} has a number that is not finite: {rep:?}",
        w.id
    );
}
