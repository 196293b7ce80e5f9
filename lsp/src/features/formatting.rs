//! `textDocument/formatting`: the same canonical layout as `asmc fmt`.

use crate::documents::Document;
use crate::position::{Encoding, PositionMap};
use tower_lsp_server::ls_types::TextEdit;

/// One edit replacing the changed middle of the document (not the whole text, so that the
/// editor keeps the cursor and folds where nothing changed); `None` when the document has
/// syntax errors, as `asmc fmt` refuses those too; empty when it is already formatted.
pub fn formatting(document: &Document, encoding: Encoding) -> Option<Vec<TextEdit>> {
    let text = document.text();
    let formatted = asmrep::syntax::format(text).ok()?;
    if formatted == text {
        return Some(Vec::new());
    }
    let prefix = common_prefix(text, &formatted);
    let suffix = common_suffix(&text[prefix..], &formatted[prefix..]);
    let map = PositionMap::new(text, &document.line_index, encoding);
    let span = asmrep::Span::new(prefix, text.len() - suffix);
    Some(vec![TextEdit {
        range: map.range(span),
        new_text: formatted[prefix..formatted.len() - suffix].to_string(),
    }])
}

fn common_prefix(a: &str, b: &str) -> usize {
    let mut n = a.bytes().zip(b.bytes()).take_while(|(x, y)| x == y).count();
    while !a.is_char_boundary(n) {
        n -= 1;
    }
    n
}

fn common_suffix(a: &str, b: &str) -> usize {
    let mut n = a
        .bytes()
        .rev()
        .zip(b.bytes().rev())
        .take_while(|(x, y)| x == y)
        .count();
    while !a.is_char_boundary(a.len() - n) || !b.is_char_boundary(b.len() - n) {
        n -= 1;
    }
    n
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::features::tests::doc;

    #[test]
    fn prefix_and_suffix_stop_at_character_boundaries() {
        assert_eq!(common_prefix("aßc", "aßd"), 3);
        assert_eq!(common_prefix("aß", "a\u{e0}"), 1);
        assert_eq!(common_suffix("xßa", "yßa"), 3);
        assert_eq!(common_suffix("\u{e0}", "ß"), 0);
    }

    fn applied(text: &str, edits: &[TextEdit]) -> String {
        let document = doc(text);
        let map = PositionMap::new(text, &document.line_index, Encoding::Utf16);
        let mut out = text.to_string();
        for edit in edits.iter().rev() {
            let span = map.span(edit.range);
            out.replace_range(span.start..span.end, &edit.new_text);
        }
        out
    }

    #[test]
    fn the_edit_gives_the_formatters_text_and_touches_only_the_changed_middle() {
        let text = "asmrep 1\n\n# ü keeps its place\npattern {\n  bond=stack\n    head_joint   = 10 mm\n}\n";
        let edits = formatting(&doc(text), Encoding::Utf16).expect("it parses");
        assert_eq!(edits.len(), 1);
        assert_eq!(edits[0].range.start.line, 4, "the lines before are kept");
        let formatted = asmrep::syntax::format(text).unwrap();
        assert_eq!(applied(text, &edits), formatted);
        assert_eq!(formatting(&doc(&formatted), Encoding::Utf16), Some(Vec::new()));
        assert_eq!(
            formatting(&doc("pattern {\n  bond = = \n"), Encoding::Utf16),
            None
        );
    }
}
