//! The lexer: a hand-written scanner (one pass, no allocation per token) producing the tokens
//! the chumsky parser consumes, and, on the side, the comments the formatter puts back.
//!
//! Newlines are tokens, because the language is one fact per line and a broken line must not
//! swallow the next. `x` (and `×`) standing alone is the size separator, not a name. A number
//! written against a unit (`10mm`) is a number and a unit; against other letters (`2DF`, the
//! DIN format) it is a name.

use crate::codes::Code;
use crate::diagnostic::{Diagnostic, Span};
use crate::source::is_line_end;
use chumsky::span::SimpleSpan;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Token<'src> {
    Ident(&'src str),
    /// The literal as written; its value is computed by the parser.
    Number(&'src str),
    /// The text between the quotes, escapes still in (`\"`, `\\`).
    Str(&'src str),
    Use,
    With,
    LBrace,
    RBrace,
    Eq,
    DotDot,
    ColonColon,
    Times,
    Newline,
    /// Anything else, reported by the parser as unexpected.
    Error(&'src str),
}

impl Token<'_> {
    /// How a message names the token.
    pub fn describe(&self) -> String {
        match self {
            Token::Ident(s) => format!("`{s}`"),
            Token::Number(s) => format!("the number `{s}`"),
            Token::Str(_) => "a text in quotes".into(),
            Token::Use => "`use`".into(),
            Token::With => "`with`".into(),
            Token::LBrace => "`{`".into(),
            Token::RBrace => "`}`".into(),
            Token::Eq => "`=`".into(),
            Token::DotDot => "`..`".into(),
            Token::ColonColon => "`::`".into(),
            Token::Times => "`x`".into(),
            Token::Newline => "the end of the line".into(),
            Token::Error(s) => format!("`{s}`"),
        }
    }
}

/// A `#` comment: its span covers `#` up to (not including) the line end.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Comment {
    pub span: Span,
    pub text: String,
}

pub struct Lexed<'src> {
    pub tokens: Vec<(Token<'src>, SimpleSpan)>,
    pub comments: Vec<Comment>,
    pub diagnostics: Vec<Diagnostic>,
}

const UNITS: [&str; 5] = ["mm", "cm", "m", "in", "ft"];

/// Sections nest two or three deep (`layout { edge { … } }`, `with { … }`); braces beyond this
/// depth are turned into error tokens, so that no input can make the recursive parser, the
/// checker or the formatter run out of stack.
pub const MAX_DEPTH: usize = 16;

fn is_ident_start(b: u8) -> bool {
    b.is_ascii_alphabetic() || b == b'_'
}

fn is_ident_continue(b: u8) -> bool {
    b.is_ascii_alphanumeric() || b == b'_'
}

pub fn lex(text: &str) -> Lexed<'_> {
    let bytes = text.as_bytes();
    let mut tokens = Vec::with_capacity(text.len() / 4);
    let mut comments = Vec::new();
    let mut diagnostics = Vec::new();
    // A byte-order mark (as Windows editors write) is not part of the text.
    let mut i = if text.starts_with('\u{feff}') { 3 } else { 0 };
    let mut depth = 0usize;
    while i < bytes.len() {
        let start = i;
        let b = bytes[i];
        let token = match b {
            b'\n' => {
                i += 1;
                Token::Newline
            }
            b'\r' if is_line_end(bytes, i) => {
                i += 1;
                Token::Newline
            }
            // The `\r` of a `\r\n`.
            b' ' | b'\t' | b'\r' => {
                i += 1;
                continue;
            }
            b'#' => {
                i = memchr::memchr2(b'\n', b'\r', &bytes[i..]).map_or(bytes.len(), |n| i + n);
                comments.push(Comment {
                    span: Span::new(start, i),
                    text: text[start..i].to_string(),
                });
                continue;
            }
            b'{' => {
                i += 1;
                depth += 1;
                if depth > MAX_DEPTH {
                    if depth == MAX_DEPTH + 1 {
                        diagnostics.push(Diagnostic::error(
                            Code::E0011,
                            Span::new(start, i),
                            format!("sections are nested more than {MAX_DEPTH} deep here"),
                        ));
                    }
                    Token::Error("{")
                } else {
                    Token::LBrace
                }
            }
            b'}' => {
                i += 1;
                depth = depth.saturating_sub(1);
                if depth >= MAX_DEPTH {
                    Token::Error("}")
                } else {
                    Token::RBrace
                }
            }
            b'=' => {
                i += 1;
                Token::Eq
            }
            b'.' if bytes.get(i + 1) == Some(&b'.') => {
                i += 2;
                Token::DotDot
            }
            b':' if bytes.get(i + 1) == Some(&b':') => {
                i += 2;
                Token::ColonColon
            }
            b'"' => {
                i += 1;
                let content_start = i;
                let mut closed = false;
                while i < bytes.len() && !matches!(bytes[i], b'\n' | b'\r') {
                    match bytes[i] {
                        b'\\' if i + 1 < bytes.len() && !matches!(bytes[i + 1], b'\n' | b'\r') => i += 2,
                        b'"' => {
                            closed = true;
                            break;
                        }
                        _ => i += 1,
                    }
                }
                let content = &text[content_start..i.min(bytes.len())];
                if closed {
                    i += 1;
                } else {
                    let end = i;
                    diagnostics.push(
                        Diagnostic::error(
                            Code::E0002,
                            Span::new(start, end),
                            "this text has no closing quote",
                        )
                        .with_fix(
                            "add the closing `\"`",
                            vec![crate::diagnostic::Edit {
                                span: Span::at(end),
                                text: "\"".into(),
                            }],
                        ),
                    );
                }
                Token::Str(content)
            }
            b'-' | b'0'..=b'9' if b != b'-' || bytes.get(i + 1).is_some_and(u8::is_ascii_digit) => {
                i = scan_number(bytes, i);
                // Letters straight after the digits: a unit (`10mm`) or part of a name (`2DF`).
                if i < bytes.len() && is_ident_start(bytes[i]) {
                    let mut j = i;
                    while j < bytes.len() && is_ident_continue(bytes[j]) {
                        j += 1;
                    }
                    if !UNITS.contains(&&text[i..j]) && b != b'-' && !text[start..i].contains(['.', '/']) {
                        tokens.push((Token::Ident(&text[start..j]), SimpleSpan::from(start..j)));
                        i = j;
                        continue;
                    }
                }
                Token::Number(&text[start..i])
            }
            b if is_ident_start(b) => {
                while i < bytes.len() && is_ident_continue(bytes[i]) {
                    i += 1;
                }
                match &text[start..i] {
                    "use" => Token::Use,
                    "with" => Token::With,
                    "x" => Token::Times,
                    word => Token::Ident(word),
                }
            }
            _ => {
                let ch = text[i..].chars().next().map_or(1, char::len_utf8);
                i += ch;
                if &text[start..i] == "×" {
                    Token::Times
                } else {
                    Token::Error(&text[start..i])
                }
            }
        };
        tokens.push((token, SimpleSpan::from(start..i)));
    }
    Lexed {
        tokens,
        comments,
        diagnostics,
    }
}

/// `-`? digits, then `.digits`, `/digits` or `-digits/digits` (a mixed number). An exponent
/// (`1e308`, `2.5E-3`) is scanned as part of the number, which rule files do not take, so that
/// the checker says so instead of reading the unit after it as a second value.
fn scan_number(bytes: &[u8], i: usize) -> usize {
    let end = scan_plain_number(bytes, i);
    let digit_at = |j: usize| bytes.get(j).is_some_and(u8::is_ascii_digit);
    if !matches!(bytes.get(end), Some(b'e' | b'E')) {
        return end;
    }
    let sign = usize::from(matches!(bytes.get(end + 1), Some(b'+' | b'-')));
    if !digit_at(end + 1 + sign) {
        return end;
    }
    let mut j = end + 1 + sign;
    while digit_at(j) {
        j += 1;
    }
    j
}

fn scan_plain_number(bytes: &[u8], mut i: usize) -> usize {
    let digits = |mut j: usize| {
        while j < bytes.len() && bytes[j].is_ascii_digit() {
            j += 1;
        }
        j
    };
    if bytes[i] == b'-' {
        i += 1;
    }
    i = digits(i);
    let digit_at = |j: usize| bytes.get(j).is_some_and(u8::is_ascii_digit);
    match bytes.get(i) {
        Some(b'.') if digit_at(i + 1) => digits(i + 1),
        Some(b'/') if digit_at(i + 1) => digits(i + 1),
        Some(b'-') if digit_at(i + 1) => {
            let j = digits(i + 1);
            if bytes.get(j) == Some(&b'/') && digit_at(j + 1) {
                digits(j + 1)
            } else {
                i
            }
        }
        _ => i,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn kinds(text: &str) -> Vec<Token<'_>> {
        lex(text).tokens.into_iter().map(|(t, _)| t).collect()
    }

    #[test]
    fn numbers_units_and_names() {
        use Token::*;
        assert_eq!(
            kinds("size = 240 mm x 7-5/8 in × 10mm"),
            vec![
                Ident("size"),
                Eq,
                Number("240"),
                Ident("mm"),
                Times,
                Number("7-5/8"),
                Ident("in"),
                Times,
                Number("10"),
                Ident("mm")
            ]
        );
        assert_eq!(
            kinds("2DF 8..14 -3"),
            vec![Ident("2DF"), Number("8"), DotDot, Number("14"), Number("-3")]
        );
    }

    #[test]
    fn a_byte_order_mark_is_skipped() {
        assert_eq!(
            kinds("\u{feff}asmrep 1"),
            vec![Token::Ident("asmrep"), Token::Number("1")]
        );
    }

    #[test]
    fn comments_are_kept_aside() {
        let lexed = lex("a = 1 # one\n# two\n");
        assert_eq!(lexed.comments.len(), 2);
        assert_eq!(lexed.comments[0].text, "# one");
        assert_eq!(kinds("a # x\n"), vec![Token::Ident("a"), Token::Newline]);
    }

    #[test]
    fn braces_beyond_the_depth_limit_become_error_tokens() {
        let text = "{".repeat(MAX_DEPTH + 2) + &"}".repeat(MAX_DEPTH + 2);
        let lexed = lex(&text);
        assert_eq!(
            lexed.diagnostics.iter().map(|d| d.code).collect::<Vec<_>>(),
            [Code::E0011]
        );
        let errors = lexed
            .tokens
            .iter()
            .filter(|(t, _)| matches!(t, Token::Error(_)))
            .count();
        assert_eq!(errors, 4, "two `{{` and their two `}}`");
    }

    #[test]
    fn an_unclosed_string_is_reported_with_a_fix() {
        let lexed = lex("material = \"clay\n");
        assert_eq!(lexed.diagnostics[0].code, Code::E0002);
        assert_eq!(lexed.tokens[2].0, Token::Str("clay"));
    }
}
