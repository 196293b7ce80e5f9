//! `textDocument/publishDiagnostics`: the checker's diagnostics as LSP diagnostics.

use crate::documents::Document;
use crate::position::{Encoding, PositionMap};
use asmrep::Severity;
use tower_lsp_server::ls_types::{
    Diagnostic, DiagnosticRelatedInformation, DiagnosticSeverity, Location, NumberOrString,
};

pub fn diagnostics(document: &Document, encoding: Encoding) -> Vec<Diagnostic> {
    let map = PositionMap::new(document.text(), &document.line_index, encoding);
    document
        .analysis
        .diagnostics
        .iter()
        .map(|d| Diagnostic {
            range: map.range(d.span),
            severity: Some(match d.severity {
                Severity::Error => DiagnosticSeverity::ERROR,
                Severity::Warning => DiagnosticSeverity::WARNING,
                Severity::Info => DiagnosticSeverity::INFORMATION,
            }),
            code: Some(NumberOrString::String(d.code.to_string())),
            source: Some("asmrep".into()),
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
