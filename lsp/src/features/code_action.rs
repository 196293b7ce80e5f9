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
        .filter(|(d, _)| {
            d.span
                .is_some_and(|span| span.start <= wanted.end && wanted.start <= span.end)
        })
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::features::tests::doc;
    use tower_lsp_server::ls_types::Position;

    fn range(l0: u32, c0: u32, l1: u32, c1: u32) -> Range {
        Range {
            start: Position::new(l0, c0),
            end: Position::new(l1, c1),
        }
    }

    fn titles(actions: &[CodeActionOrCommand]) -> Vec<(String, Option<bool>)> {
        actions
            .iter()
            .map(|a| match a {
                CodeActionOrCommand::CodeAction(a) => (a.title.clone(), a.is_preferred),
                CodeActionOrCommand::Command(c) => (c.title.clone(), None),
            })
            .collect()
    }

    #[test]
    fn only_the_fixes_of_diagnostics_in_the_range() {
        let text = "asmrep 1\npattern {\n    bond = runing\n}\nlayot {\n}\n";
        let document = doc(text);
        let on_bond = code_actions(&document, range(2, 12, 2, 12), Encoding::Utf16);
        assert_eq!(
            titles(&on_bond),
            [("replace with `running`".to_string(), Some(true))]
        );
        let CodeActionOrCommand::CodeAction(action) = &on_bond[0] else {
            panic!("a code action")
        };
        let edits = &action.edit.as_ref().unwrap().changes.as_ref().unwrap()[&document.uri];
        assert_eq!(edits[0].range, range(2, 11, 2, 17));
        assert_eq!(edits[0].new_text, "running");
        assert_eq!(
            action.diagnostics.as_ref().unwrap()[0].code,
            Some(tower_lsp_server::ls_types::NumberOrString::String(
                asmrep::Code::E0103.to_string()
            ))
        );
        let on_layout = code_actions(&document, range(4, 0, 4, 0), Encoding::Utf16);
        assert_eq!(
            titles(&on_layout),
            [("replace with `layout`".to_string(), Some(true))]
        );
        assert!(code_actions(&document, range(0, 0, 0, 3), Encoding::Utf16).is_empty());
        let everything = code_actions(&document, range(0, 0, 9, 0), Encoding::Utf16);
        assert_eq!(everything.len(), 2);
    }
}
