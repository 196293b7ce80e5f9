//! Every feature function on a generated 2,000-line rule file (named definitions of every kind,
//! then the rules using them): the budget is well under 50 ms per request. A keystroke costs
//! `analysis` (the checker over the whole file) + `diagnostics` + `wall_diagnostics` (the
//! compiler on the associated wall); the others run on an analysed document, as the server
//! answers requests.

mod common;

use asm_lsp::documents::{Document, OpenTexts};
use asm_lsp::features::{self, Files};
use asm_lsp::position::{Encoding, PositionMap};
use common::generated;
use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::str::FromStr;
use tower_lsp_server::ls_types::{Position, Range, Uri};

struct StdOnly;

impl Files for StdOnly {
    fn text(&self, name: &str) -> Option<String> {
        features::std_text(name).map(String::from)
    }
}

fn bench(c: &mut Criterion) {
    let text = generated(2000);
    assert!(text.lines().count() >= 2000, "{} lines", text.lines().count());
    let uri = Uri::from_str("untitled:bench.asm").unwrap();
    let open = OpenTexts::default();
    let document = Document::new(uri.clone(), 1, text.clone(), &open);
    assert!(
        !document.analysis.has_errors(),
        "{:?}",
        document.analysis.diagnostics.first()
    );
    let encoding = Encoding::Utf16;
    let map = PositionMap::new(document.text(), &document.line_index, encoding);
    let last_use = text.rfind("= p").unwrap() + 3;
    let whole = Range {
        start: Position::new(0, 0),
        end: map.position(text.len()),
    };
    let in_pattern = text.find("    head_joint").unwrap();
    let documents = vec![std::sync::Arc::new(Document::new(
        uri.clone(),
        1,
        text.clone(),
        &open,
    ))];

    let mut group = c.benchmark_group("features_2000_lines");
    group.bench_function("analysis", |b| {
        b.iter(|| Document::new(uri.clone(), 2, black_box(text.clone()), &open))
    });
    group.bench_function("diagnostics", |b| {
        b.iter(|| features::diagnostics::diagnostics(black_box(&document), encoding))
    });
    group.bench_function("hover", |b| {
        b.iter(|| features::hover::hover(&document, black_box(in_pattern + 6), &StdOnly, encoding))
    });
    group.bench_function("completion", |b| {
        b.iter(|| features::completion::completion(&document, black_box(in_pattern)))
    });
    group.bench_function("definition", |b| {
        b.iter(|| features::navigation::definition(&document, black_box(last_use)))
    });
    let target = features::navigation::definition(&document, last_use).unwrap();
    group.bench_function("references", |b| {
        b.iter(|| features::navigation::references(&documents, black_box(&target), true))
    });
    group.bench_function("document_symbols", |b| {
        b.iter(|| features::outline::document_symbols(black_box(&document), encoding))
    });
    group.bench_function("folding_ranges", |b| {
        b.iter(|| features::outline::folding_ranges(black_box(&document), encoding))
    });
    group.bench_function("semantic_tokens", |b| {
        b.iter(|| features::semantic_tokens::semantic_tokens(black_box(&document), encoding))
    });
    // Issue 17's file: one line of 90 KB (each token's position was counted from the line's
    // start: 13.7 s).
    let long_line = format!(
        "asmrep 1\nblock {{ {} }}\n",
        "size = 240 mm x 115 mm x 71 mm ".repeat(3000)
    );
    let long = Document::new(Uri::from_str("untitled:long.asm").unwrap(), 1, long_line, &open);
    group.bench_function("semantic_tokens, one 90 KB line", |b| {
        b.iter(|| features::semantic_tokens::semantic_tokens(black_box(&long), encoding))
    });
    group.bench_function("inlay_hints", |b| {
        b.iter(|| features::inlay_hints::inlay_hints(black_box(&document), whole, encoding))
    });
    group.bench_function("formatting", |b| {
        b.iter(|| features::formatting::formatting(black_box(&document), encoding))
    });
    group.bench_function("code_actions", |b| {
        b.iter(|| features::code_action::code_actions(black_box(&document), whole, encoding))
    });
    // The wall-dependent part of each keystroke's diagnostics, and the preview, on the paper's
    // configuration (c) wall: 6 m x 3 m with a window, about 800 units.
    let model_path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../tests/compile/paper_c_running_opening_center/elem.json"
    );
    let model = features::preview::Model::read(std::path::Path::new(model_path), None).unwrap();
    group.bench_function("wall_diagnostics", |b| {
        b.iter(|| features::preview::wall_diagnostics(black_box(&document), Ok(&model)))
    });
    group.bench_function("preview", |b| {
        b.iter(|| features::preview::preview(black_box(&document), Ok(&model), false))
    });
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
