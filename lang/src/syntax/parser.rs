//! The parser (chumsky 0.14 over the lexer's tokens) and the syntax checks that need only the
//! tree (unclosed `{`, missing `=`, missing value, the version header).
//!
//! Recovery is per line: a line that cannot be read becomes an [`Item::Error`] covering it, and
//! parsing goes on with the next line, so one mistake never hides the others and a half-typed
//! file still gives a tree for everything else. A `{` without its `}` runs to the end of the
//! file (reported at the `{`, with a fix that closes it).

use super::lexer::{lex, Token};
use super::number::parse_number;
use super::tree::*;
use crate::codes::Code;
use crate::diagnostic::{Diagnostic, Edit, Span};
use chumsky::error::{EmptyErr, LabelError, Rich, RichPattern};
use chumsky::input::{Input as _, MappedInput};
use chumsky::prelude::*;

type TokenInput<'src> = MappedInput<'src, Token<'src>, SimpleSpan, &'src [(Token<'src>, SimpleSpan)]>;
type RichError<'src> = Rich<'src, Token<'src>, SimpleSpan>;

/// The items of a block, with the blank lines (`None`) dropped as they are collected.
struct Items(Vec<Item>);

impl FromIterator<Option<Item>> for Items {
    fn from_iter<T: IntoIterator<Item = Option<Item>>>(iter: T) -> Self {
        Items(iter.into_iter().flatten().collect())
    }
}

/// The one language version this checker reads.
pub const LANGUAGE_VERSION: &str = "1";

fn span(s: SimpleSpan) -> Span {
    Span::new(s.start, s.end)
}

/// Parses `text` into a tree; never fails, every problem is a diagnostic.
///
/// The parse runs first with errors that cost nothing (the common case, a file being edited
/// that is mostly right, stays fast); only when it finds a problem does it run again with
/// chumsky's rich errors, for the messages. Both runs build the same tree.
pub fn parse(text: &str) -> (File, Vec<Diagnostic>) {
    let lexed = lex(text);
    let mut diagnostics = lexed.diagnostics;
    let eoi = SimpleSpan::from(text.len()..text.len());
    let input = || lexed.tokens.as_slice().split_token_span(eoi);
    let (fast, fast_errors) = file_parser::<EmptyErr>().parse(input()).into_output_errors();
    let output = if fast_errors.is_empty() {
        fast
    } else {
        let (output, errors) = file_parser::<RichError>().parse(input()).into_output_errors();
        diagnostics.extend(errors.iter().map(|e| syntax_error(e, text.len())));
        output
    };
    let (header, items) = output.unwrap_or((None, Vec::new()));
    let file = File {
        header,
        items,
        comments: lexed.comments,
        span: Span::new(0, text.len()),
    };
    validate(&file, text, &mut diagnostics);
    diagnostics.sort_by_key(|d| d.span);
    (file, diagnostics)
}

fn unescape(raw: &str) -> String {
    let mut out = String::with_capacity(raw.len());
    let mut chars = raw.chars();
    while let Some(c) = chars.next() {
        if c == '\\' {
            match chars.next() {
                Some(e @ ('"' | '\\')) => out.push(e),
                Some(other) => {
                    out.push('\\');
                    out.push(other);
                }
                None => out.push('\\'),
            }
        } else {
            out.push(c);
        }
    }
    out
}

fn file_parser<'src, Err>(
) -> impl Parser<'src, TokenInput<'src>, (Option<Header>, Vec<Item>), extra::Err<Err>>
where
    Err: chumsky::error::Error<'src, TokenInput<'src>>
        + LabelError<'src, TokenInput<'src>, &'static str>
        + 'src,
{
    let newline = just(Token::Newline);
    // A fact ends at the line end, before a `}` on the same line, or at the end of the file.
    let terminator = choice((newline.ignored(), just(Token::RBrace).rewind().ignored(), end()))
        .labelled("the end of the line");

    let ident = select! { Token::Ident(s) = e => Ident { span: span(e.span()), text: s.to_string() } }
        .labelled("a name");
    let path = ident
        .separated_by(just(Token::ColonColon))
        .at_least(1)
        .collect::<Vec<_>>()
        .map_with(|segments, e| Path {
            span: span(e.span()),
            segments,
        })
        .boxed();
    let number = select! { Token::Number(s) = e => NumberLit {
        span: span(e.span()),
        text: s.to_string(),
        value: parse_number(s),
    }}
    .labelled("a number");
    let string = select! { Token::Str(s) = e => StrLit { span: span(e.span()), value: unescape(s) } }
        .labelled("a text in quotes");

    // The one recursive parser: an item holds bodies, a body holds items. `recursive` hands
    // the closure a weak handle to the item; `Recursive::declare` with clones of itself inside
    // its definition makes a cycle of `Rc`s, which leaked the whole parser on every parse
    // (chumsky issue 486; found by the fuzz target `asm`).
    let item = recursive(|item| {
        let items = choice((newline.to(None), item.map(Some)))
            .repeated()
            .collect::<Items>()
            .map(|items| items.0);

        let body = just(Token::LBrace)
            .map_with(|_, e| span(e.span()))
            .then(items)
            .then(just(Token::RBrace).map_with(|_, e| span(e.span())).or_not())
            .map_with(|((open, items), close), e| Body {
                span: span(e.span()),
                open,
                items,
                close,
            })
            .boxed();

        let quantity = number
            .then(ident.or_not())
            .map(|(number, unit)| ValueKind::Quantity { number, unit });
        let reference = path
            .clone()
            .then(just(Token::With).ignore_then(body.clone()).or_not())
            .map(|(base, overrides)| match overrides {
                Some(overrides) => ValueKind::Preset { base, overrides },
                None => ValueKind::Path(base),
            });
        let term = choice((quantity, string.map(ValueKind::Text), reference))
            .map_with(|kind, e| Value {
                span: span(e.span()),
                kind,
            })
            .boxed();
        let value = term
            .clone()
            .then(
                choice((
                    just(Token::Times)
                        .ignore_then(term.clone())
                        .repeated()
                        .at_least(1)
                        .collect::<Vec<_>>()
                        .map(|rest| (true, rest)),
                    just(Token::DotDot)
                        .ignore_then(term.clone())
                        .map(|max| (false, vec![max])),
                ))
                .or_not(),
            )
            .map_with(|(first, rest), e| match rest {
                None => first,
                Some((true, rest)) => Value {
                    span: span(e.span()),
                    kind: ValueKind::Size(std::iter::once(first).chain(rest).collect()),
                },
                Some((false, mut max)) => Value {
                    span: span(e.span()),
                    kind: ValueKind::Range(Box::new(first), Box::new(max.remove(0))),
                },
            })
            .labelled("a value")
            .boxed();
        // A value that cannot be read is skipped to the end of its line, keeping the key.
        let value_or_junk = value
            .clone()
            .then_ignore(terminator.rewind())
            .recover_with(via_parser(
                none_of([Token::Newline, Token::RBrace])
                    .repeated()
                    .at_least(1)
                    .map_with(|_, e| Value {
                        span: span(e.span()),
                        kind: ValueKind::Error,
                    }),
            ));

        enum Rest {
            Assign(Span, Option<Value>),
            Block(Body),
            Bare(Option<Value>),
        }
        let entry = ident
            .then(ident.or_not())
            .then(choice((
                just(Token::Eq)
                    .map_with(|_, e| span(e.span()))
                    .then(value_or_junk.or_not())
                    .map(|(eq, v)| Rest::Assign(eq, v)),
                body.clone().map(Rest::Block),
                value.clone().or_not().map(Rest::Bare),
            )))
            .map_with(|((key, name), rest), e| {
                let entry_span = span(e.span());
                let (eq, value, body) = match rest {
                    Rest::Assign(eq, v) => (Some(eq), v, None),
                    Rest::Block(b) => (None, None, Some(b)),
                    Rest::Bare(v) => (None, v, None),
                };
                // `bond running`: a key and a name with nothing after is a fact without its `=`.
                let (name, value) = match (name, eq, &value, &body) {
                    (Some(name), None, None, None) => {
                        let value = Value {
                            span: name.span,
                            kind: ValueKind::Path(Path {
                                span: name.span,
                                segments: vec![name],
                            }),
                        };
                        (None, Some(value))
                    }
                    (name, ..) => (name, value),
                };
                Box::new(Entry {
                    span: entry_span,
                    key,
                    name,
                    eq,
                    value,
                    body,
                })
            })
            .then_ignore(terminator)
            .boxed();

        let use_item = just(Token::Use)
            .ignore_then(choice((
                string.map(UseTarget::File),
                path.clone().map(UseTarget::Path),
            )))
            .map_with(|target, e| {
                Item::Use(Use {
                    span: span(e.span()),
                    target,
                })
            })
            .then_ignore(terminator);

        let skip_line = choice((
            none_of([Token::Newline, Token::RBrace, Token::LBrace])
                .repeated()
                .at_least(1)
                .ignore_then(body.clone().or_not()),
            body.clone().map(Some),
        ))
        .then_ignore(newline.or_not())
        .map_with(|body, e| Item::Error {
            span: span(e.span()),
            body,
        });

        choice((use_item, entry.map(Item::Entry)))
            .recover_with(via_parser(skip_line))
            .boxed()
    });

    let header = select! { Token::Ident("asmrep") = e => span(e.span()) }
        .then(number.or_not())
        .map_with(|(_, version), e| Header {
            span: span(e.span()),
            version,
        })
        .then_ignore(terminator);
    // Reported by `validate`: a top-level error item that is just `}`.
    let stray_close = just(Token::RBrace).map_with(|_, e| Item::Error {
        span: span(e.span()),
        body: None,
    });
    let top_items = choice((newline.to(None), stray_close.map(Some), item.map(Some)))
        .repeated()
        .collect::<Items>()
        .map(|items| items.0);

    newline
        .repeated()
        .ignore_then(header.or_not())
        .then(top_items)
        .then_ignore(end())
}

fn syntax_error(error: &Rich<'_, Token<'_>, SimpleSpan>, text_len: usize) -> Diagnostic {
    let at = span(*error.span());
    let found = error.found();
    if let Some(Token::Error(s)) = found {
        return Diagnostic::error(Code::E0009, at, format!("`{s}` is not part of the rule language"))
            .with_hint("lines are `name = value`; comments start with `#`");
    }
    let mut expected: Vec<String> = error
        .expected()
        .filter_map(|p| match p {
            RichPattern::Token(t) => Some(t.describe()),
            RichPattern::Label(l) => Some(l.to_string()),
            RichPattern::EndOfInput => Some("the end of the file".into()),
            _ => None,
        })
        .collect();
    expected.sort();
    expected.dedup();
    let expected = match expected.as_slice() {
        [] => String::new(),
        [one] => format!("; expected {one}"),
        [init @ .., last] => format!("; expected {} or {last}", init.join(", ")),
    };
    match found {
        None => Diagnostic::error(
            Code::E0010,
            Span::at(at.start.min(text_len)),
            format!("the file ends too early{expected}"),
        )
        .with_hint("the file looks cut off: finish the last line or remove it"),
        // After a complete value only the line end may follow: one fact per line.
        Some(token) if expected.contains("the end of the line") => Diagnostic::error(
            Code::E0001,
            at,
            format!("unexpected {} after the value", token.describe()),
        )
        .with_fix(
            format!("remove {}", token.describe()),
            vec![Edit {
                span: at,
                text: String::new(),
            }],
        )
        .with_hint("a line holds one fact: `name = value`"),
        Some(token) => Diagnostic::error(
            Code::E0001,
            at,
            format!("unexpected {}{expected}", token.describe()),
        ),
    }
}

/// The syntax checks that need the tree rather than the token stream.
fn validate(file: &File, text: &str, out: &mut Vec<Diagnostic>) {
    match &file.header {
        None => out.push(
            Diagnostic::warning(
                Code::W0001,
                Span::at(0),
                "the file does not start with `asmrep 1`",
            )
            .with_fix(
                "add the version header",
                vec![Edit {
                    span: Span::at(0),
                    text: format!("asmrep {LANGUAGE_VERSION}\n\n"),
                }],
            )
            .with_hint("the header names the language version and tells editors this is a rule file"),
        ),
        Some(Header { version, span }) => match version {
            Some(v) if v.text == LANGUAGE_VERSION => {}
            Some(v) => out.push(
                Diagnostic::error(
                    Code::E0008,
                    v.span,
                    format!("version {} of the rule language does not exist", v.text),
                )
                .with_fix(
                    format!("use version {LANGUAGE_VERSION}"),
                    vec![Edit {
                        span: v.span,
                        text: LANGUAGE_VERSION.into(),
                    }],
                ),
            ),
            None => out.push(
                Diagnostic::error(Code::E0008, *span, "the header needs the language version").with_fix(
                    "add the version",
                    vec![Edit {
                        span: Span::at(span.end),
                        text: format!(" {LANGUAGE_VERSION}"),
                    }],
                ),
            ),
        },
    }
    for item in &file.items {
        if let Item::Error { span, body: None } = item {
            if &text[span.start..span.end] == "}" {
                out.push(
                    Diagnostic::error(Code::E0006, *span, "this `}` closes nothing").with_fix(
                        "remove the `}`",
                        vec![Edit {
                            span: *span,
                            text: String::new(),
                        }],
                    ),
                );
            }
        }
    }
    validate_items(&file.items, text, out);
}

fn validate_items(items: &[Item], text: &str, out: &mut Vec<Diagnostic>) {
    for item in items {
        match item {
            Item::Entry(entry) => {
                if let Some(value) = &entry.value {
                    validate_value(value, text, out);
                    if entry.eq.is_none() {
                        let after = entry.name.as_ref().unwrap_or(&entry.key).span.end;
                        out.push(
                            Diagnostic::error(
                                Code::E0004,
                                entry.key.span,
                                format!("`{}` needs `=` before its value", entry.key.text),
                            )
                            .with_fix(
                                "insert `=`",
                                vec![Edit {
                                    span: Span::at(after),
                                    text: " =".into(),
                                }],
                            ),
                        );
                    }
                } else if let Some(eq) = entry.eq {
                    out.push(
                        Diagnostic::error(
                            Code::E0005,
                            entry.span,
                            format!("`{}` has no value after `=`", entry.key.text),
                        )
                        .with_label(eq, "a value was expected after this")
                        .with_hint("write the value, or remove the line"),
                    );
                } else if entry.body.is_none() {
                    out.push(
                        Diagnostic::error(
                            Code::E0005,
                            entry.span,
                            format!("`{}` has no value", entry.key.text),
                        )
                        .with_hint("write `name = value`, or `name { … }` for a section"),
                    );
                }
                if let Some(body) = &entry.body {
                    validate_body(body, text, out);
                }
            }
            Item::Error { body: Some(body), .. } => validate_body(body, text, out),
            Item::Use(_) | Item::Error { body: None, .. } => {}
        }
    }
}

fn validate_body(body: &Body, text: &str, out: &mut Vec<Diagnostic>) {
    if body.close.is_none() {
        let closing = if text.ends_with(['\n', '\r']) || text.is_empty() {
            "}\n"
        } else {
            "\n}\n"
        };
        out.push(
            Diagnostic::error(Code::E0003, body.open, "this `{` is never closed").with_fix(
                "close it at the end of the file",
                vec![Edit {
                    span: Span::at(text.len()),
                    text: closing.into(),
                }],
            ),
        );
    }
    validate_items(&body.items, text, out);
}

fn validate_value(value: &Value, text: &str, out: &mut Vec<Diagnostic>) {
    match &value.kind {
        ValueKind::Quantity { number, .. } if number.value.is_none() => out.push(
            Diagnostic::error(
                Code::E0007,
                number.span,
                format!("`{}` is not a usable number", number.text),
            )
            .with_hint(if number.text.contains(['e', 'E']) {
                "exponents are not read: write the number as a decimal (`0.0125`) or a fraction (`1/80`); lengths this large or small are not measurements"
            } else {
                "write a decimal (`12.5`) or a fraction with a non-zero denominator (`1/2`)"
            }),
        ),
        ValueKind::Size(parts) => parts.iter().for_each(|p| validate_value(p, text, out)),
        ValueKind::Range(a, b) => {
            validate_value(a, text, out);
            validate_value(b, text, out);
        }
        ValueKind::Preset { overrides, .. } => validate_body(overrides, text, out),
        _ => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn codes(text: &str) -> Vec<Code> {
        parse(text).1.iter().map(|d| d.code).collect()
    }

    #[test]
    fn the_design_sketch_parses_clean() {
        let text = include_str!("../../../examples/design_sketch.asm");
        let (file, diagnostics) = parse(text);
        assert_eq!(diagnostics, vec![]);
        assert_eq!(file.items.len(), 4);
        assert_eq!(file.comments.len(), 11);
    }

    #[test]
    fn one_bad_line_does_not_hide_the_next() {
        let text = "asmrep 1\npattern {\n    bond = @\n    offset 1/2\n    head_joint = \n}\n";
        assert_eq!(codes(text), vec![Code::E0009, Code::E0004, Code::E0005]);
    }

    #[test]
    fn a_half_typed_file_keeps_its_tree() {
        let (file, diagnostics) = parse("asmrep 1\nblock {\n    unit = NF\n    material =");
        assert_eq!(
            diagnostics.iter().map(|d| d.code).collect::<Vec<_>>(),
            vec![Code::E0003, Code::E0005]
        );
        let Item::Entry(block) = &file.items[0] else {
            panic!("{file:?}")
        };
        assert_eq!(block.body.as_ref().unwrap().items.len(), 2);
    }

    #[test]
    fn stray_braces_and_presets() {
        assert_eq!(codes("asmrep 1\n}\n"), vec![Code::E0006]);
        let (file, d) = parse("asmrep 1\npattern = std::bonds::running with { head_joint = 12 mm }\n");
        assert_eq!(d, vec![]);
        let Item::Entry(e) = &file.items[0] else { panic!() };
        assert!(matches!(e.value.as_ref().unwrap().kind, ValueKind::Preset { .. }));
    }
}
