//! The protocol layer: capabilities, document synchronisation, and the dispatch of each
//! request to its pure feature function under a panic guard.

use crate::documents::{Document, Documents};
use crate::features;
use crate::position::{Encoding, PositionMap};
use asmrep::LineIndex;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::OnceLock;
use tower_lsp_server::jsonrpc::{Error, Result};
use tower_lsp_server::ls_types::*;
use tower_lsp_server::{Client, LanguageServer};

pub struct Backend {
    client: Client,
    documents: Documents,
    encoding: OnceLock<Encoding>,
}

impl Backend {
    pub fn new(client: Client) -> Backend {
        Backend {
            client,
            documents: Documents::default(),
            encoding: OnceLock::new(),
        }
    }

    fn encoding(&self) -> Encoding {
        self.encoding.get().copied().unwrap_or_default()
    }

    /// Runs a feature; a panic inside it is logged and answered as an internal error, and the
    /// server goes on serving.
    async fn guarded<T>(&self, feature: &str, run: impl FnOnce() -> T) -> Result<T> {
        match catch_unwind(AssertUnwindSafe(run)) {
            Ok(value) => Ok(value),
            Err(panic) => {
                let what = panic
                    .downcast_ref::<&str>()
                    .map(|s| s.to_string())
                    .or_else(|| panic.downcast_ref::<String>().cloned())
                    .unwrap_or_else(|| "unknown panic".into());
                let message = format!("asm-lsp: internal error in {feature}: {what}");
                self.client.log_message(MessageType::ERROR, &message).await;
                Err(Error {
                    message: message.into(),
                    ..Error::internal_error()
                })
            }
        }
    }

    /// Analyses a new text of a document and publishes its diagnostics, unless a newer version
    /// arrived meanwhile.
    async fn update(&self, uri: Uri, version: i32, text: String) {
        let encoding = self.encoding();
        let analysed = self
            .guarded("analysis", || Document::new(uri.clone(), version, text))
            .await;
        let Ok(document) = analysed else { return };
        let Some(document) = self.documents.store(document) else {
            return;
        };
        let Ok(diagnostics) = self
            .guarded("diagnostics", || {
                features::diagnostics::diagnostics(&document, encoding)
            })
            .await
        else {
            return;
        };
        if self.documents.is_current(&uri, version) {
            self.client
                .publish_diagnostics(uri, diagnostics, Some(version))
                .await;
        }
    }

    fn document(&self, uri: &Uri) -> Result<std::sync::Arc<Document>> {
        self.documents
            .get(uri)
            .ok_or_else(|| Error::invalid_params(format!("{} is not open", uri.as_str())))
    }
}

/// Applies `changes` (incremental or whole-text) to `text`.
pub fn apply_changes(text: &str, changes: Vec<TextDocumentContentChangeEvent>, encoding: Encoding) -> String {
    let mut text = text.to_string();
    for change in changes {
        match change.range {
            Some(range) => {
                let index = LineIndex::new(&text);
                let span = PositionMap::new(&text, &index, encoding).span(range);
                text.replace_range(span.start..span.end, &change.text);
            }
            None => text = change.text,
        }
    }
    text
}

impl LanguageServer for Backend {
    async fn initialize(&self, params: InitializeParams) -> Result<InitializeResult> {
        let offered = params
            .capabilities
            .general
            .as_ref()
            .and_then(|g| g.position_encodings.as_deref());
        let encoding = Encoding::negotiate(offered);
        let _ = self.encoding.set(encoding);
        Ok(InitializeResult {
            server_info: Some(ServerInfo {
                name: "asm-lsp".into(),
                version: Some(env!("CARGO_PKG_VERSION").into()),
            }),
            capabilities: ServerCapabilities {
                position_encoding: Some(encoding.kind()),
                text_document_sync: Some(TextDocumentSyncCapability::Kind(
                    TextDocumentSyncKind::INCREMENTAL,
                )),
                document_formatting_provider: Some(OneOf::Left(true)),
                code_action_provider: Some(CodeActionProviderCapability::Options(CodeActionOptions {
                    code_action_kinds: Some(vec![CodeActionKind::QUICKFIX]),
                    ..CodeActionOptions::default()
                })),
                ..ServerCapabilities::default()
            },
            ..InitializeResult::default()
        })
    }

    async fn shutdown(&self) -> Result<()> {
        Ok(())
    }

    async fn did_open(&self, params: DidOpenTextDocumentParams) {
        let doc = params.text_document;
        self.update(doc.uri, doc.version, doc.text).await;
    }

    async fn did_change(&self, params: DidChangeTextDocumentParams) {
        let uri = params.text_document.uri;
        let Some(current) = self.documents.get(&uri) else {
            return;
        };
        let encoding = self.encoding();
        let changes = params.content_changes;
        let Ok(text) = self
            .guarded("didChange", || apply_changes(current.text(), changes, encoding))
            .await
        else {
            return;
        };
        self.update(uri, params.text_document.version, text).await;
    }

    async fn did_close(&self, params: DidCloseTextDocumentParams) {
        self.documents.close(&params.text_document.uri);
        self.client
            .publish_diagnostics(params.text_document.uri, Vec::new(), None)
            .await;
    }

    async fn formatting(&self, params: DocumentFormattingParams) -> Result<Option<Vec<TextEdit>>> {
        let document = self.document(&params.text_document.uri)?;
        let encoding = self.encoding();
        self.guarded("formatting", || {
            features::formatting::formatting(&document, encoding)
        })
        .await
    }

    async fn code_action(&self, params: CodeActionParams) -> Result<Option<CodeActionResponse>> {
        let document = self.document(&params.text_document.uri)?;
        let encoding = self.encoding();
        let actions = self
            .guarded("codeAction", || {
                features::code_action::code_actions(&document, params.range, encoding)
            })
            .await?;
        Ok(Some(actions))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn change(range: Option<((u32, u32), (u32, u32))>, text: &str) -> TextDocumentContentChangeEvent {
        TextDocumentContentChangeEvent {
            range: range.map(|((a, b), (c, d))| Range {
                start: Position {
                    line: a,
                    character: b,
                },
                end: Position {
                    line: c,
                    character: d,
                },
            }),
            range_length: None,
            text: text.into(),
        }
    }

    #[test]
    fn incremental_changes_apply_in_order() {
        let text = "bond = runing\n";
        let changes = vec![
            change(Some(((0, 10), (0, 10))), "n"),
            change(Some(((1, 0), (1, 0))), "x = 1\n"),
        ];
        assert_eq!(
            apply_changes(text, changes, Encoding::Utf16),
            "bond = running\nx = 1\n"
        );
        assert_eq!(
            apply_changes(text, vec![change(None, "new")], Encoding::Utf16),
            "new"
        );
    }
}
