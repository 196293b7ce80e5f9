//! The rules in their JSON form, the AsmRep JSON (what structured-output models and `asmc check
//! --emit asmrep` produce), for the compiler; and the names of spec files. (Geometry JSON is
//! read by [`crate::elem::from_json`].)
//!
//! JSON rules get [`RuleSpans`] too, so the compiler's diagnostics point at the rule in the
//! JSON file just as they do in a `.asm` file.

use crate::asmrep::{AsmRep, RulePath, RuleSpans};
use crate::check::rule_file::{recheck, rule_file};
use crate::codes::Code;
use crate::diagnostic::{Diagnostic, Span};
use crate::source::{LineCol, LineIndex, SourceFile};

/// Reads AsmRep JSON. A malformed file is one error at the place serde stopped; rules a rule
/// file could not give (the checker's contradictions) are one error at the field.
pub fn rules_from_json(file: &SourceFile) -> Result<(AsmRep, RuleSpans), Box<Diagnostic>> {
    match serde_json::from_str::<AsmRep>(&file.text) {
        Ok(rules) => {
            // Held to what a rule file could say: the first contradiction, at its field.
            if let Some(error) = recheck(&rules).into_iter().next() {
                return Err(Box::new(at_json_field(error, &rules, &file.text)));
            }
            let mut spans = RuleSpans::default();
            index_object_paths(&file.text, &mut spans);
            Ok((rules, spans))
        }
        Err(e) => {
            let index = LineIndex::new(&file.text);
            let at = index.offset(
                &file.text,
                LineCol {
                    line: e.line(),
                    column: e.column(),
                },
            );
            let end = (at + 1).min(file.text.len());
            Err(Box::new(
                Diagnostic::error(
                    Code::E0530,
                    Span::new(at.min(end), end),
                    format!("not an AsmRep JSON document: {e}"),
                )
                .with_hint("`asmc schema asmrep` prints the JSON Schema of this format"),
            ))
        }
    }
}

/// `error`, found in [`rule_file`]'s text of `rules`, placed at the same field's key in the
/// JSON `text` (the whole document when the key is not there).
fn at_json_field(mut error: Diagnostic, rules: &AsmRep, text: &str) -> Diagnostic {
    let written = rule_file(rules);
    let line_start = error.span.map_or(0, |s| {
        written[..s.start.min(written.len())]
            .rfind('\n')
            .map_or(0, |i| i + 1)
    });
    let field = written[line_start..]
        .split_whitespace()
        .next()
        .unwrap_or_default();
    let key = format!("\"{field}\"");
    error.span = Some(match text.find(&key) {
        Some(at) => Span::new(at, at + key.len()),
        None => Span::new(0, text.len().min(1)),
    });
    error.labels.clear();
    error.fixes.clear();
    error
}

/// A file name for a wall's spec: its id with every character that is awkward in a file name
/// replaced by `_` (IFC GlobalIds may contain `$`).
pub fn spec_file_name(wall_id: &str) -> String {
    let safe: String = wall_id
        .chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || c == '-' || c == '_' {
                c
            } else {
                '_'
            }
        })
        .collect();
    format!("{safe}.json")
}

/// File names for the specs of walls `ids` (with `extension`), unique even when two sanitised
/// ids collide: `-2`, `-3`, … in the order given.
pub fn spec_file_names<'a>(ids: impl Iterator<Item = &'a str>, extension: &str) -> Vec<String> {
    let mut seen = std::collections::HashMap::new();
    ids.map(|id| {
        let stem = spec_file_name(id).trim_end_matches(".json").to_string();
        let count = seen.entry(stem.clone()).or_insert(0);
        *count += 1;
        match *count {
            1 => format!("{stem}.{extension}"),
            n => format!("{stem}-{n}.{extension}"),
        }
    })
    .collect()
}

/// Records, for every object member of a (valid) JSON text that is a [`RulePath`], the span of
/// `"key": value`.
fn index_object_paths(text: &str, spans: &mut RuleSpans) {
    let mut scanner = Scanner {
        bytes: text.as_bytes(),
        at: 0,
    };
    scanner.value("", spans);
}

struct Scanner<'a> {
    bytes: &'a [u8],
    at: usize,
}

impl Scanner<'_> {
    fn skip_ws(&mut self) {
        while self.at < self.bytes.len() && self.bytes[self.at].is_ascii_whitespace() {
            self.at += 1;
        }
    }

    fn peek(&self) -> Option<u8> {
        self.bytes.get(self.at).copied()
    }

    /// Skips a string starting at its quote; returns its raw contents.
    fn string(&mut self) -> &str {
        let start = self.at + 1;
        self.at += 1;
        while let Some(b) = self.peek() {
            self.at += 1;
            match b {
                b'\\' => self.at += 1,
                b'"' => break,
                _ => {}
            }
        }
        std::str::from_utf8(&self.bytes[start..self.at.saturating_sub(1).max(start)]).unwrap_or("")
    }

    fn value(&mut self, path: &str, spans: &mut RuleSpans) {
        self.skip_ws();
        match self.peek() {
            Some(b'{') => {
                self.at += 1;
                loop {
                    self.skip_ws();
                    match self.peek() {
                        Some(b'"') => {
                            let key_start = self.at;
                            let key = self.string().to_string();
                            self.skip_ws();
                            self.at += 1; // ':'
                            let child = if path.is_empty() {
                                key
                            } else {
                                format!("{path}.{key}")
                            };
                            self.value(&child, spans);
                            // Members no rule is blamed for (`length_unit`, a range's `min`)
                            // have no path.
                            if let Some(path) = RulePath::parse(&child) {
                                spans.insert(path, Span::new(key_start, self.at));
                            }
                        }
                        Some(b',') => self.at += 1,
                        Some(b'}') => {
                            self.at += 1;
                            return;
                        }
                        _ => return,
                    }
                }
            }
            Some(b'[') => {
                self.at += 1;
                loop {
                    self.skip_ws();
                    match self.peek() {
                        Some(b']') => {
                            self.at += 1;
                            return;
                        }
                        Some(b',') => self.at += 1,
                        None => return,
                        _ => self.value(path, spans),
                    }
                }
            }
            Some(b'"') => {
                self.string();
            }
            Some(_) => {
                while let Some(b) = self.peek() {
                    if matches!(b, b',' | b'}' | b']') || b.is_ascii_whitespace() {
                        break;
                    }
                    self.at += 1;
                }
            }
            None => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_rules_get_spans_for_every_member() {
        let text = super::super::tests::RULES_B;
        let (rules, spans) = rules_from_json(&SourceFile::new("rules.json", text)).unwrap();
        assert_eq!(rules.block.length, 240.0);
        let span = spans.get(RulePath::LayoutEdgeMinCut).unwrap();
        assert_eq!(&text[span.start..span.end], "\"min_cut\": 60");
        let span = spans.get(RulePath::LayoutAlign).unwrap();
        assert_eq!(&text[span.start..span.end], "\"align\": \"wall_center\"");
    }

    #[test]
    fn a_malformed_rules_file_is_one_located_error() {
        let file = SourceFile::new("rules.json", "{\n  \"format\": \"asmrep/1\",\n  \"block\": 3\n}");
        let d = rules_from_json(&file).unwrap_err();
        assert_eq!(d.code, Code::E0530);
        assert!(d.span.is_some_and(|s| s.start > 20), "{:?}", d.span);
    }
}
