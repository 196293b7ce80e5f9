//! `textDocument/semanticTokens/full`: every token of the lexer classified with what the
//! checker resolved (a field, an enum value, a definition or a reference to one, a unit).

use crate::documents::Document;
use crate::position::{Encoding, PositionMap};
use asmrep::check::schema::SectionKind;
use asmrep::syntax::lexer::{lex, Token};
use std::collections::HashSet;
use tower_lsp_server::ls_types::{
    SemanticToken, SemanticTokenModifier, SemanticTokenType, SemanticTokensLegend,
};

/// The token classes, in legend order. `unit` is ours (a length unit after a number); the rest
/// are the protocol's standard types.
const TYPES: [&str; 11] = [
    "keyword",
    "namespace",
    "type",
    "property",
    "enumMember",
    "number",
    "string",
    "comment",
    "operator",
    "variable",
    "unit",
];

#[derive(Clone, Copy)]
enum Class {
    Keyword,
    Namespace,
    Type,
    Property,
    EnumMember,
    Number,
    String,
    Comment,
    Operator,
    Variable,
    Unit,
}

const DECLARATION: u32 = 1;

pub fn legend() -> SemanticTokensLegend {
    SemanticTokensLegend {
        token_types: TYPES.iter().map(|t| SemanticTokenType::new(t)).collect(),
        token_modifiers: vec![SemanticTokenModifier::DECLARATION],
    }
}

pub fn semantic_tokens(document: &Document, encoding: Encoding) -> Vec<SemanticToken> {
    let text = document.text();
    let analysis = &document.analysis;
    let symbols = &analysis.symbols;
    let starts = |spans: &mut dyn Iterator<Item = usize>| spans.collect::<HashSet<usize>>();
    let fields = starts(&mut symbols.fields.iter().map(|(s, _)| s.start));
    let values = starts(&mut symbols.values.iter().map(|(s, _)| s.start));
    let references = starts(&mut symbols.references.iter().map(|r| r.span.start));
    let definitions = starts(&mut symbols.definitions.iter().map(|d| d.span.start));
    let sections = starts(
        &mut asmrep::check::query::placed_entries(&analysis.tree)
            .into_iter()
            .filter(|p| SectionKind::from_name(&p.entry.key.text).is_some())
            .map(|p| p.entry.key.span.start),
    );
    let header = analysis.tree.header.as_ref().map(|h| h.span.start);

    let lexed = lex(text);
    let mut classified: Vec<(usize, usize, Class, u32)> = Vec::with_capacity(lexed.tokens.len());
    let mut previous = None;
    for (i, (token, span)) in lexed.tokens.iter().enumerate() {
        let (start, end) = (span.start, span.end);
        let next = lexed.tokens.get(i + 1).map(|(t, _)| *t);
        let class = match token {
            Token::Ident(word) => Some(
                if matches!(previous, Some(Token::Number(_))) && asmrep::check::unit_mm(word).is_some() {
                    (Class::Unit, 0)
                } else if sections.contains(&start) || header == Some(start) {
                    (Class::Keyword, 0)
                } else if fields.contains(&start) {
                    (Class::Property, 0)
                } else if values.contains(&start) {
                    (Class::EnumMember, 0)
                } else if definitions.contains(&start) {
                    (Class::Type, DECLARATION)
                } else if references.contains(&start) {
                    (Class::Type, 0)
                } else if next == Some(Token::ColonColon) {
                    (Class::Namespace, 0)
                } else {
                    (Class::Variable, 0)
                },
            ),
            Token::Number(_) => Some((Class::Number, 0)),
            Token::Str(_) => Some((Class::String, 0)),
            Token::Use | Token::With => Some((Class::Keyword, 0)),
            Token::Eq | Token::DotDot | Token::ColonColon | Token::Times => Some((Class::Operator, 0)),
            Token::LBrace | Token::RBrace | Token::Newline | Token::Error(_) => None,
        };
        if let Some((class, modifiers)) = class {
            classified.push((start, end, class, modifiers));
        }
        previous = Some(*token);
    }
    classified.extend(
        lexed
            .comments
            .iter()
            .map(|c| (c.span.start, c.span.end, Class::Comment, 0)),
    );
    classified.sort_by_key(|t| t.0);

    let map = PositionMap::new(text, &document.line_index, encoding);
    // The tokens come in order: positions counted on from the last (linear on a long line).
    let mut positions = map.forward();
    let mut tokens = Vec::with_capacity(classified.len());
    let (mut line, mut character) = (0, 0);
    for (start, end, class, modifiers) in classified {
        let (from, to) = (positions.position(start), positions.position(end));
        if to.line != from.line || to.character <= from.character {
            continue;
        }
        let delta_start = if from.line == line {
            from.character - character
        } else {
            from.character
        };
        tokens.push(SemanticToken {
            delta_line: from.line - line,
            delta_start,
            length: to.character - from.character,
            token_type: class as u32,
            token_modifiers_bitset: modifiers,
        });
        (line, character) = (from.line, from.character);
    }
    tokens
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::features::tests::doc;

    /// The tokens back as `(line, column, text, type)`.
    fn decoded(text: &str) -> Vec<(u32, u32, String, &'static str)> {
        let tokens = semantic_tokens(&doc(text), Encoding::Utf16);
        let lines: Vec<Vec<u16>> = text.lines().map(|l| l.encode_utf16().collect()).collect();
        let (mut line, mut column) = (0, 0);
        tokens
            .iter()
            .map(|t| {
                if t.delta_line > 0 {
                    column = 0;
                }
                line += t.delta_line;
                column += t.delta_start;
                let units = &lines[line as usize][column as usize..(column + t.length) as usize];
                let kind = TYPES[t.token_type as usize];
                let kind = if t.token_modifiers_bitset == DECLARATION {
                    "declaration"
                } else {
                    kind
                };
                (line, column, String::from_utf16(units).unwrap(), kind)
            })
            .collect()
    }

    #[test]
    fn every_token_class_is_recognised() {
        let text = "asmrep 1 # ü\nuse std::formats::NF\npattern p {\n    bond = stack\n}\nblock {\n    unit = NF\n    material = \"ß\"\n}\npattern = p with { head_joint = 10 mm }\nlayout {\n    align = wall_center\n    anchor = unit_center\n    edge {\n        joint_range = 8 mm .. 14 mm\n        wat = 1\n    }\n}\n";
        let tokens = decoded(text);
        let kind_of = |word: &str, nth: usize| {
            tokens
                .iter()
                .filter(|t| t.2 == word)
                .nth(nth)
                .map(|t| t.3)
                .unwrap_or_else(|| panic!("no token {word}"))
        };
        assert_eq!(kind_of("asmrep", 0), "keyword");
        assert_eq!(kind_of("1", 0), "number");
        assert_eq!(kind_of("# ü", 0), "comment");
        assert_eq!(kind_of("use", 0), "keyword");
        assert_eq!(kind_of("std", 0), "namespace");
        assert_eq!(kind_of("::", 0), "operator");
        assert_eq!(kind_of("NF", 0), "type");
        assert_eq!(kind_of("p", 0), "declaration");
        assert_eq!(kind_of("p", 1), "type");
        assert_eq!(kind_of("pattern", 0), "keyword");
        assert_eq!(kind_of("bond", 0), "property");
        assert_eq!(kind_of("stack", 0), "enumMember");
        assert_eq!(kind_of("\"ß\"", 0), "string");
        assert_eq!(kind_of("with", 0), "keyword");
        assert_eq!(kind_of("mm", 0), "unit");
        assert_eq!(kind_of("..", 0), "operator");
        assert_eq!(kind_of("edge", 0), "keyword");
        assert_eq!(kind_of("wat", 0), "variable");
        assert_eq!(
            tokens.len(),
            47,
            "one token per word, number, operator and comment"
        );
        let used: HashSet<&str> = tokens.iter().map(|t| t.3).collect();
        for kind in TYPES {
            assert!(
                used.contains(kind) || kind == "type" && used.contains("declaration"),
                "{kind} unused"
            );
        }
        assert_eq!(legend().token_types.len(), TYPES.len());
    }
}
