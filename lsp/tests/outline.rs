//! The outline over stdio is the outline: the real binary writes a document's symbols as JSON
//! itself and the transport puts them in place of tower-lsp-server's answer (`prepared`); what
//! the client reads must be exactly what the feature computes, for a large file and a small
//! one, asked again after an edit.

mod support;

#[path = "../benches/common/mod.rs"]
mod common;

use asm_lsp::documents::{Document, OpenTexts};
use asm_lsp::position::Encoding;
use serde_json::{json, Value};
use std::str::FromStr;
use support::{scratch, Client};
use tower_lsp_server::ls_types::Uri;

fn expected(text: &str) -> Value {
    let uri = Uri::from_str("untitled:outline.asm").unwrap();
    let document = Document::new(uri, 1, text.to_string(), &OpenTexts::default());
    serde_json::to_value(asm_lsp::features::outline::document_symbols(
        &document,
        Encoding::Utf16,
    ))
    .unwrap()
}

/// The symbols of an outline, nested ones too.
fn count(symbols: &Value) -> usize {
    symbols
        .as_array()
        .map_or(0, |s| s.iter().map(|s| 1 + count(&s["children"])).sum())
}

#[test]
fn the_outline_read_over_stdio_is_the_features_outline() {
    let dir = scratch("outline");
    let mut client = Client::start(&dir.join(".cache"));
    client.initialize(&dir, Value::Null);
    let uri = "untitled:outline.asm";
    let large = common::generated(2000);
    let small = "asmrep 1\nblock {\n    unit = NF\n}\n";
    client.notify(
        "textDocument/didOpen",
        json!({"textDocument": {"uri": uri, "languageId": "asmrep", "version": 1, "text": large}}),
    );
    let ask = |client: &mut Client| {
        client.request(
            "textDocument/documentSymbol",
            json!({"textDocument": {"uri": uri}}),
        )
    };
    let want = expected(&large);
    assert!(count(&want) > 1000, "{} symbols", count(&want));
    assert_eq!(ask(&mut client), want);
    // Asked again: a new answer, not the one already sent.
    assert_eq!(ask(&mut client), want);
    client.notify(
        "textDocument/didChange",
        json!({"textDocument": {"uri": uri, "version": 2}, "contentChanges": [{"text": small}]}),
    );
    assert_eq!(ask(&mut client), expected(small));
    assert_eq!(client.shutdown(), Some(0));
    let _ = std::fs::remove_dir_all(dir);
}
