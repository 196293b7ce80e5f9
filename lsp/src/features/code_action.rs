//! `textDocument/codeAction`: the checker's fixes as quick fixes.

use crate::documents::Document;
use crate::position::{Encoding, PositionMap};
use std::collections::HashMap;
use tower_lsp_server::ls_types::{
    CodeAction, CodeActionKind, CodeActionOrCommand, Range, TextEdit, WorkspaceEdit,
};

/// Quick fixes of every diagnostic that touches `range`, in the checker's order.
pub fn code_actions(document: &Document, range: Range, encoding: Encoding) -> Vec<CodeActionOrCommand> {
    let map = PositionMap::new(document.text(), &document.line_index, encoding);
    let wanted = map.span(range);
    let lsp_diagnostics = crate::features::diagnostics::diagnostics(document, encoding);
    document
        .analysis
        .diagnostics
        .iter()
        .zip(lsp_diagnostics)
        .filter(|(d, _)| d.span.start <= wanted.end && wanted.start <= d.span.end)
        .flat_map(|(d, lsp)| {
            let map = &map;
            d.fixes.iter().enumerate().map(move |(i, fix)| {
                let edits = fix
                    .edits
                    .iter()
                    .map(|e| TextEdit {
                        range: map.range(e.span),
                        new_text: e.text.clone(),
                    })
                    .collect();
                CodeActionOrCommand::CodeAction(CodeAction {
                    title: fix.message.clone(),
                    kind: Some(CodeActionKind::QUICKFIX),
                    diagnostics: Some(vec![lsp.clone()]),
                    edit: Some(WorkspaceEdit {
                        changes: Some(HashMap::from([(document.uri.clone(), edits)])),
                        ..WorkspaceEdit::default()
                    }),
                    is_preferred: Some(i == 0 && d.fixes.len() == 1),
                    ..CodeAction::default()
                })
            })
        })
        .collect()
}
