//! `textDocument/publishDiagnostics`: the checker's diagnostics as LSP diagnostics.

use crate::documents::Document;
use crate::position::{Encoding, PositionMap};
use asmrep::Severity;
use tower_lsp_server::ls_types::{
    Diagnostic, DiagnosticRelatedInformation, DiagnosticSeverity, Location, NumberOrString,
};

/// The checker's diagnostics of the document.
pub fn diagnostics(document: &Document, encoding: Encoding) -> Vec<Diagnostic> {
    to_lsp(document, &document.analysis.diagnostics, CHECKER, encoding)
}

/// The `source` of the checker's diagnostics, and of the compiler's on the associated wall.
pub const CHECKER: &str = "asmrep";
pub const COMPILER: &str = "asmrep compile";

/// Diagnostics over the document's text (the checker's, the compiler's) in LSP form. The
/// compiler's diagnostics about the geometry alone have no place: they show on the first line.
pub fn to_lsp(
    document: &Document,
    diagnostics: &[asmrep::Diagnostic],
    source: &str,
    encoding: Encoding,
) -> Vec<Diagnostic> {
    let map = PositionMap::new(document.text(), &document.line_index, encoding);
    diagnostics
        .iter()
        .map(|d| Diagnostic {
            range: map.range(d.span.unwrap_or(asmrep::Span::at(0))),
            severity: Some(match d.severity {
                Severity::Error => DiagnosticSeverity::ERROR,
                Severity::Warning => DiagnosticSeverity::WARNING,
                Severity::Info => DiagnosticSeverity::INFORMATION,
            }),
            code: Some(NumberOrString::String(d.code.to_string())),
            source: Some(source.into()),
            message: match &d.hint {
                Some(hint) => format!("{}\n{hint}", d.message),
                None => d.message.clone(),
            },
            related_information: (!d.labels.is_empty()).then(|| {
                d.labels
                    .iter()
                    .map(|l| DiagnosticRelatedInformation {
                        location: Location {
                            uri: document.uri.clone(),
                            range: map.range(l.span),
                        },
                        message: l.message.clone(),
                    })
                    .collect()
            }),
            ..Diagnostic::default()
        })
        .collect()
}
