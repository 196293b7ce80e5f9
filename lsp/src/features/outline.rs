//! `textDocument/documentSymbol` (the sections, definitions and imports, with their fields) and
//! `textDocument/foldingRange` (blocks, comment runs, import runs): the file's outline.

use crate::documents::Document;
use crate::position::{Encoding, PositionMap};
use asmrep::check::schema::SectionKind;
use asmrep::syntax::tree::{Body, Item, UseTarget, Value, ValueKind};
use asmrep::Span;
use tower_lsp_server::ls_types::{DocumentSymbol, FoldingRange, FoldingRangeKind, SymbolKind};

pub fn document_symbols(document: &Document, encoding: Encoding) -> Vec<DocumentSymbol> {
    let map = PositionMap::new(document.text(), &document.line_index, encoding);
    symbols_of(&document.analysis.tree.items, document.text(), &map)
}

fn symbols_of(items: &[Item], text: &str, map: &PositionMap) -> Vec<DocumentSymbol> {
    items
        .iter()
        .filter_map(|item| match item {
            Item::Use(u) => {
                let name = match &u.target {
                    UseTarget::Path(p) => p.to_text(),
                    UseTarget::File(f) => format!("\"{}\"", f.value),
                };
                Some(symbol(
                    name,
                    Some("use".into()),
                    SymbolKind::NAMESPACE,
                    u.span,
                    u.span,
                    Vec::new(),
                    map,
                ))
            }
            Item::Entry(e) => {
                let section = SectionKind::from_name(&e.key.text);
                let body = e.body.as_ref().or(match &e.value {
                    Some(Value {
                        kind: ValueKind::Preset { overrides, .. },
                        ..
                    }) => Some(overrides),
                    _ => None,
                });
                let children = body.map_or_else(Vec::new, |b: &Body| symbols_of(&b.items, text, map));
                let (name, detail, kind, selection) = match (&e.name, section) {
                    (Some(name), _) => (
                        name.text.clone(),
                        Some(e.key.text.clone()),
                        SymbolKind::CLASS,
                        name.span,
                    ),
                    (None, Some(_)) => (
                        e.key.text.clone(),
                        value_text(e.value.as_ref(), text),
                        SymbolKind::MODULE,
                        e.key.span,
                    ),
                    (None, None) => (
                        e.key.text.clone(),
                        value_text(e.value.as_ref(), text),
                        SymbolKind::FIELD,
                        e.key.span,
                    ),
                };
                Some(symbol(name, detail, kind, e.span, selection, children, map))
            }
            Item::Error { .. } => None,
        })
        .collect()
}

/// The value as written, shortened to its preset base for `x with { … }`.
fn value_text(value: Option<&Value>, text: &str) -> Option<String> {
    let value = value?;
    let span = match &value.kind {
        ValueKind::Preset { base, .. } => base.span,
        _ => value.span,
    };
    Some(text[span.start..span.end].to_string())
}

#[allow(deprecated)] // `DocumentSymbol::deprecated` must still be given
fn symbol(
    name: String,
    detail: Option<String>,
    kind: SymbolKind,
    span: Span,
    selection: Span,
    children: Vec<DocumentSymbol>,
    map: &PositionMap,
) -> DocumentSymbol {
    DocumentSymbol {
        name: if name.is_empty() { "?".into() } else { name },
        detail,
        kind,
        tags: None,
        deprecated: None,
        range: map.range(span),
        selection_range: map.range(selection),
        children: (!children.is_empty()).then_some(children),
    }
}

/// The one-symbol outline a prepared answer is sent as (see [`crate::prepared`]): its name
/// the marker, at the file's start.
#[allow(deprecated)] // `DocumentSymbol::deprecated` must still be given
pub fn marker(name: String) -> DocumentSymbol {
    DocumentSymbol {
        name,
        detail: None,
        kind: SymbolKind::FILE,
        tags: None,
        deprecated: None,
        range: Default::default(),
        selection_range: Default::default(),
        children: None,
    }
}

pub fn folding_ranges(document: &Document, encoding: Encoding) -> Vec<FoldingRange> {
    let map = PositionMap::new(document.text(), &document.line_index, encoding);
    let line = |offset: usize| map.position(offset).line;
    let mut ranges = Vec::new();
    let mut fold = |start: usize, end: usize, kind: Option<FoldingRangeKind>| {
        let (start_line, end_line) = (line(start), line(end));
        if end_line > start_line {
            ranges.push(FoldingRange {
                start_line,
                end_line,
                kind,
                ..FoldingRange::default()
            });
        }
    };
    let tree = &document.analysis.tree;
    for placed in asmrep::check::query::placed_entries(tree) {
        let e = placed.entry;
        if let Some(body) = &e.body {
            fold(
                body.open.start,
                body.close.map_or(body.span.end, |c| c.start),
                None,
            );
        }
        if let Some(Value {
            kind: ValueKind::Preset { overrides, .. },
            ..
        }) = &e.value
        {
            fold(
                overrides.open.start,
                overrides.close.map_or(overrides.span.end, |c| c.start),
                None,
            );
        }
    }
    for run in runs(tree.comments.iter().map(|c| c.span), &line) {
        fold(run.start, run.end, Some(FoldingRangeKind::Comment));
    }
    for run in runs(tree.uses().map(|u| u.span), &line) {
        fold(run.start, run.end, Some(FoldingRangeKind::Imports));
    }
    ranges.sort_by_key(|r| (r.start_line, r.end_line));
    ranges
}

/// Spans on consecutive lines, merged.
fn runs(spans: impl Iterator<Item = Span>, line: &dyn Fn(usize) -> u32) -> Vec<Span> {
    let mut runs: Vec<Span> = Vec::new();
    for span in spans {
        match runs.last_mut() {
            Some(run) if line(span.start) == line(run.end) + 1 => run.end = span.end,
            _ => runs.push(span),
        }
    }
    runs
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::features::tests::doc;

    const TEXT: &str = "asmrep 1\n# one\n# two\nuse std::formats::NF\nuse std::bonds\npattern p {\n    bond = stack\n}\nblock {\n    unit = NF\n}\npattern = bonds::running with {\n    head_joint = 12 mm\n}\nlayout {\n    align = wall_center\n    anchor = unit_center\n    edge {\n        absorb = 2 mm\n    }\n}\n";

    #[test]
    fn outline_has_sections_definitions_imports_and_fields() {
        let symbols = document_symbols(&doc(TEXT), Encoding::Utf16);
        let outline: Vec<String> = symbols
            .iter()
            .map(|s| {
                let children: Vec<&str> = s.children.iter().flatten().map(|c| c.name.as_str()).collect();
                format!("{} {:?} {:?} [{}]", s.name, s.kind, s.detail, children.join(" "))
            })
            .collect();
        assert_eq!(
            outline,
            [
                "std::formats::NF Namespace Some(\"use\") []",
                "std::bonds Namespace Some(\"use\") []",
                "p Class Some(\"pattern\") [bond]",
                "block Module None [unit]",
                "pattern Module Some(\"bonds::running\") [head_joint]",
                "layout Module None [align anchor edge]",
            ]
        );
        let layout = &symbols[5];
        assert_eq!((layout.range.start.line, layout.range.end.line), (14, 20));
        assert_eq!(
            layout.children.as_ref().unwrap()[2].children.as_ref().unwrap()[0].name,
            "absorb"
        );
    }

    #[test]
    fn folds_blocks_comment_runs_and_import_runs() {
        let folds: Vec<(u32, u32, Option<FoldingRangeKind>)> = folding_ranges(&doc(TEXT), Encoding::Utf16)
            .into_iter()
            .map(|f| (f.start_line, f.end_line, f.kind))
            .collect();
        assert_eq!(
            folds,
            [
                (1, 2, Some(FoldingRangeKind::Comment)),
                (3, 4, Some(FoldingRangeKind::Imports)),
                (5, 7, None),
                (8, 10, None),
                (11, 13, None),
                (14, 20, None),
                (17, 19, None),
            ]
        );
    }
}
