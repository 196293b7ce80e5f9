//! Rendering diagnostics for people (ariadne) and for tools (JSON with 1-based lines and
//! character columns). The LSP has its own conversion, in `lsp/`.

use crate::codes::Code;
use crate::diagnostic::{Diagnostic, Severity, Span};
use crate::source::{LineIndex, SourceFile};
use ariadne::{CharSet, Config, IndexType, Label, Report, ReportKind, Source};
use serde::Serialize;

/// At most this many diagnostics of one file are drawn for people; the rest are counted. A
/// flood (5,000 stray `}` on one long line) would otherwise print each line thousands of times,
/// and nobody reads past the first screens: `--format json` lists them all.
pub const MAX_RENDERED: usize = 100;

/// Renders `diagnostics` of one file: those without a place in it — about another input, such
/// as the geometry the compiler read — as plain `error[CODE]: message` lines (with their hint),
/// then the others as ariadne reports (the first [`MAX_RENDERED`], then how many more there
/// are). `color` only on a terminal.
pub fn render_human(file: &SourceFile, diagnostics: &[Diagnostic], color: bool) -> String {
    let mut out = String::new();
    for d in diagnostics.iter().filter(|d| d.span.is_none()) {
        let severity = match d.severity {
            Severity::Error => "error",
            Severity::Warning => "warning",
            Severity::Info => "info",
        };
        out.push_str(&format!("{severity}[{}]: {}\n", d.code, d.message));
        if let Some(hint) = &d.hint {
            out.push_str(&format!("  = hint: {hint}\n"));
        }
    }
    out.push_str(&render_located(file, diagnostics, color));
    out
}

/// The ariadne reports of the diagnostics that have a place in `file`.
fn render_located(file: &SourceFile, diagnostics: &[Diagnostic], color: bool) -> String {
    let mut out = Vec::new();
    let config = Config::default()
        .with_index_type(IndexType::Byte)
        .with_color(color)
        .with_char_set(if color { CharSet::Unicode } else { CharSet::Ascii });
    let name = file.name.as_str();
    // Indexed once: a file with thousands of diagnostics (a flood of `}`) rendered each
    // against a fresh index took time quadratic in its size.
    let source = Source::from(file.text.as_str());
    // Within the text and on character boundaries, whatever the span: ariadne slices the
    // text with it (a span into a multibyte character, or past the end, would panic).
    let clamp = |s: Span| {
        let boundary = |mut at: usize| {
            at = at.min(file.text.len());
            while !file.text.is_char_boundary(at) {
                at += 1;
            }
            at
        };
        let end = boundary(s.end);
        boundary(s.start).min(end)..end
    };
    let located: Vec<(&Diagnostic, Span)> = diagnostics.iter().filter_map(|d| Some((d, d.span?))).collect();
    for &(diagnostic, span) in located.iter().take(MAX_RENDERED) {
        let kind = match diagnostic.severity {
            Severity::Error => ReportKind::Error,
            Severity::Warning => ReportKind::Warning,
            Severity::Info => ReportKind::Advice,
        };
        let mut report = Report::build(kind, (name, clamp(span)))
            .with_config(config)
            .with_code(diagnostic.code.as_str())
            .with_message(&diagnostic.message)
            .with_label(
                Label::new((name, clamp(span)))
                    .with_message(&diagnostic.message)
                    .with_order(-1),
            );
        for label in &diagnostic.labels {
            report = report.with_label(Label::new((name, clamp(label.span))).with_message(&label.message));
        }
        for fix in &diagnostic.fixes {
            report = report.with_help(&fix.message);
        }
        if let Some(hint) = &diagnostic.hint {
            report = report.with_note(hint);
        }
        // Writing into a Vec cannot fail.
        let _ = report.finish().write((name, &source), &mut out);
    }
    let mut text = String::from_utf8_lossy(&out).into_owned();
    if let Some(more) = located.len().checked_sub(MAX_RENDERED).filter(|&n| n > 0) {
        let errors = located[MAX_RENDERED..]
            .iter()
            .filter(|(d, _)| d.is_error())
            .count();
        text.push_str(&format!(
            "… and {more} more diagnostic(s) in {} ({errors} of them errors), not shown; `asmc check --format json` lists every one\n",
            file.name
        ));
    }
    text
}

/// One diagnostic in the CLI's `--format json` shape.
#[derive(Debug, Serialize)]
pub struct JsonDiagnostic {
    pub code: Code,
    pub severity: Severity,
    pub message: String,
    pub line: usize,
    pub column: usize,
    pub end_line: usize,
    pub end_column: usize,
    pub labels: Vec<JsonLabel>,
    pub fixes: Vec<JsonFix>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub hint: Option<String>,
}

#[derive(Debug, Serialize)]
pub struct JsonLabel {
    pub message: String,
    pub line: usize,
    pub column: usize,
    pub end_line: usize,
    pub end_column: usize,
}

#[derive(Debug, Serialize)]
pub struct JsonFix {
    pub message: String,
    pub edits: Vec<JsonEdit>,
}

#[derive(Debug, Serialize)]
pub struct JsonEdit {
    pub line: usize,
    pub column: usize,
    pub end_line: usize,
    pub end_column: usize,
    pub text: String,
}

/// The `{"file": …, "diagnostics": […]}` entry of one file.
#[derive(Debug, Serialize)]
pub struct JsonFileReport {
    pub file: String,
    pub diagnostics: Vec<JsonDiagnostic>,
}

pub fn to_json(file: &SourceFile, diagnostics: &[Diagnostic]) -> JsonFileReport {
    let index = LineIndex::new(&file.text);
    let text = file.text.as_str();
    let range = |span| {
        let (s, e) = index.span_start_end(text, span);
        (s.line, s.column, e.line, e.column)
    };
    let diagnostics = diagnostics
        .iter()
        .map(|d| {
            // The format has a line for every diagnostic: one about another input is at the
            // start of the file.
            let (line, column, end_line, end_column) = range(d.span.unwrap_or(Span::at(0)));
            JsonDiagnostic {
                code: d.code,
                severity: d.severity,
                message: d.message.clone(),
                line,
                column,
                end_line,
                end_column,
                labels: d
                    .labels
                    .iter()
                    .map(|l| {
                        let (line, column, end_line, end_column) = range(l.span);
                        JsonLabel {
                            message: l.message.clone(),
                            line,
                            column,
                            end_line,
                            end_column,
                        }
                    })
                    .collect(),
                fixes: d
                    .fixes
                    .iter()
                    .map(|f| JsonFix {
                        message: f.message.clone(),
                        edits: f
                            .edits
                            .iter()
                            .map(|e| {
                                let (line, column, end_line, end_column) = range(e.span);
                                JsonEdit {
                                    line,
                                    column,
                                    end_line,
                                    end_column,
                                    text: e.text.clone(),
                                }
                            })
                            .collect(),
                    })
                    .collect(),
                hint: d.hint.clone(),
            }
        })
        .collect();
    JsonFileReport {
        file: file.name.clone(),
        diagnostics,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::diagnostic::Span;

    #[test]
    fn a_flood_of_diagnostics_is_drawn_up_to_the_limit_then_counted() {
        let text = "}".repeat(150);
        let file = SourceFile::new("flood.asm", text);
        let diagnostics: Vec<Diagnostic> = (0..150)
            .map(|i| {
                Diagnostic::error(
                    crate::codes::Code::E0006,
                    Span::new(i, i + 1),
                    "this `}` closes nothing",
                )
            })
            .collect();
        let shown = render_human(&file, &diagnostics, false);
        assert_eq!(shown.matches("[E0006] Error").count(), MAX_RENDERED);
        assert!(
            shown.ends_with("… and 50 more diagnostic(s) in flood.asm (50 of them errors), not shown; `asmc check --format json` lists every one\n"),
            "{}",
            &shown[shown.len() - 200..]
        );
        assert!(!render_human(&file, &diagnostics[..MAX_RENDERED], false).contains("more diagnostic"));
    }
}
