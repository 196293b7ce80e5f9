//! The protocol layer: capabilities, document synchronisation, and the dispatch of each
//! request to its pure feature function under a panic guard.

use crate::config::{self, PreviewSettings};
use crate::documents::{path_of, Document, Documents, Kind};
use crate::features;
use crate::features::navigation::Place;
use crate::features::preview::{Model, PreviewParams, PreviewResult};
use crate::features::Files;
use crate::position::{Encoding, PositionMap};
use crate::prepared::Prepared;
use asmrep::LineIndex;
use std::collections::HashMap;
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, Mutex, OnceLock};
use std::time::SystemTime;
use tower_lsp_server::jsonrpc::{Error, Result};
use tower_lsp_server::ls_types::*;
use tower_lsp_server::{Client, LanguageServer};

/// The server's state, shared by the handlers and the analysis tasks (each field is shared,
/// so a clone is a handle).
#[derive(Clone)]
pub struct Backend {
    client: Client,
    documents: Arc<Documents>,
    encoding: Arc<OnceLock<Encoding>>,
    /// The workspace root, for the client's relative `preview.model` path.
    root: Arc<OnceLock<Option<PathBuf>>>,
    settings: Arc<Mutex<PreviewSettings>>,
    models: Arc<Models>,
    /// Set by `shutdown`: the process's exit code depends on it.
    shut_down: Arc<AtomicBool>,
    /// Large answers written as JSON here, put in place by the transport.
    prepared: Arc<Prepared>,
}

/// Runs `run`, turning a panic into the message that reports it.
fn caught<T>(feature: &str, run: impl FnOnce() -> T) -> std::result::Result<T, String> {
    catch_unwind(AssertUnwindSafe(run)).map_err(|panic| {
        let what = panic
            .downcast_ref::<&str>()
            .map(|s| s.to_string())
            .or_else(|| panic.downcast_ref::<String>().cloned())
            .unwrap_or_else(|| "unknown panic".into());
        format!("asm-lsp: internal error in {feature}: {what}")
    })
}

/// What analysing one text gave: the document and its diagnostics (or why there are none),
/// or the checker's failure.
enum Analysed {
    Checked(Box<Document>, std::result::Result<Vec<Diagnostic>, String>),
    Failed(String),
}

impl Backend {
    pub fn new(client: Client, shut_down: Arc<AtomicBool>) -> Backend {
        Backend {
            client,
            documents: Arc::default(),
            encoding: Arc::default(),
            root: Arc::default(),
            settings: Arc::default(),
            models: Arc::default(),
            shut_down,
            prepared: Arc::default(),
        }
    }

    /// Where the transport finds the answers the handlers wrote themselves.
    pub fn prepared(&self) -> &Arc<Prepared> {
        &self.prepared
    }

    fn encoding(&self) -> Encoding {
        self.encoding.get().copied().unwrap_or_default()
    }

    /// Runs a feature; a panic inside it is logged and answered as an internal error, and the
    /// server goes on serving.
    pub async fn guarded<T>(&self, feature: &str, run: impl FnOnce() -> T) -> Result<T> {
        match caught(feature, run) {
            Ok(value) => Ok(value),
            Err(message) => {
                self.client.log_message(MessageType::ERROR, &message).await;
                Err(Error {
                    message: message.into(),
                    ..Error::internal_error()
                })
            }
        }
    }

    /// Takes a new text of a document, and starts its analysis unless one is running (that
    /// one takes this text next). Returns at once: edits apply in the order they arrive.
    fn update(&self, uri: Uri, version: i32, text: String) {
        if self.documents.edit(&uri, version, text) {
            self.start(uri);
        }
    }

    /// Starts a document's analysis loop ([`Backend::analyse_loop`]).
    fn start(&self, uri: Uri) {
        let this = self.clone();
        tokio::spawn(async move { this.analyse_loop(uri).await });
    }

    /// Analyses a document while an analysis is due, one at a time and each of its latest
    /// text, so a burst of edits is analysed once more, not once per edit. When its text
    /// changed, the open documents that import it are analysed again, and no others.
    async fn analyse_loop(self, uri: Uri) {
        while let Some(next) = self.documents.next(&uri) {
            let Some(document) = self.analyse(&uri, next.version, next.text).await else {
                continue;
            };
            if next.edited {
                for importer in self.documents.imports_changed(&document.canonical) {
                    self.start(importer);
                }
            }
        }
    }

    /// Analyses one text of a document on the blocking pool (the checker, then the compiler
    /// on the associated wall: milliseconds that would hold up every request on the
    /// executor), then stores it and publishes its diagnostics unless a newer edit overtook
    /// it. The document stored, if it was.
    async fn analyse(&self, uri: &Uri, version: i32, text: Arc<str>) -> Option<Arc<Document>> {
        let this = self.clone();
        let job = (uri.clone(), Arc::clone(&text));
        let analysed = tokio::task::spawn_blocking(move || {
            let (uri, text) = job;
            if !this.documents.is_current(&uri, version) {
                return None;
            }
            let open = this.documents.texts();
            let document = match caught("analysis", || {
                Document::new(uri, version, text.to_string(), &open)
            }) {
                Ok(document) => document,
                Err(message) => return Some(Analysed::Failed(message)),
            };
            // The project file has its own diagnostics and no wall of its own.
            let model = (document.kind == Kind::Rules).then(|| this.model_of(&document));
            let encoding = this.encoding();
            let diagnostics = caught("diagnostics", || {
                let mut all = features::diagnostics::diagnostics(&document, encoding);
                if let Some(model) = &model {
                    let association = model.as_deref().map_err(Clone::clone);
                    let wall = features::preview::wall_diagnostics(&document, association);
                    all.extend(features::diagnostics::to_lsp(
                        &document,
                        &wall,
                        features::diagnostics::COMPILER,
                        encoding,
                    ));
                }
                all
            });
            Some(Analysed::Checked(Box::new(document), diagnostics))
        })
        .await
        .ok()??;
        let (document, diagnostics) = match analysed {
            Analysed::Checked(document, diagnostics) => (self.documents.store(*document)?, diagnostics),
            Analysed::Failed(message) => {
                self.client.log_message(MessageType::ERROR, &message).await;
                // Keep the text, so that the next edits apply to it, and say what happened.
                let document =
                    self.documents
                        .store(Document::unchecked(uri.clone(), version, text.to_string()))?;
                let failed = tower_lsp_server::ls_types::Diagnostic {
                    severity: Some(DiagnosticSeverity::ERROR),
                    source: Some("asm-lsp".into()),
                    message: format!("{message}; this text is not checked (please report it)"),
                    ..Default::default()
                };
                (document, Ok(vec![failed]))
            }
        };
        match diagnostics {
            Ok(diagnostics) if self.documents.is_current(uri, version) => {
                self.client
                    .publish_diagnostics(uri.clone(), diagnostics, Some(version))
                    .await;
            }
            Ok(_) => {}
            Err(message) => self.client.log_message(MessageType::ERROR, &message).await,
        }
        Some(document)
    }

    /// Analyses every open document again (settings, models or files on disk changed).
    fn refresh_all(&self) {
        for uri in self.documents.all_changed() {
            self.start(uri);
        }
    }

    /// The analysis of a document's latest text, once it is there.
    async fn document(&self, uri: &Uri) -> Result<Arc<Document>> {
        self.documents
            .current(uri)
            .await
            .ok_or_else(|| Error::invalid_params(format!("{} is not open", uri.as_str())))
    }

    /// A document and the byte offset of a position in it.
    async fn at(&self, at: &TextDocumentPositionParams) -> Result<(Arc<Document>, usize)> {
        let document = self.document(&at.text_document.uri).await?;
        let offset =
            PositionMap::new(document.text(), &document.line_index, self.encoding()).offset(at.position);
        Ok((document, offset))
    }

    /// The model associated with a document, read (and cached until the file changes).
    fn model_of(&self, document: &Document) -> std::result::Result<Arc<Model>, String> {
        let settings = self.settings.lock().unwrap_or_else(|e| e.into_inner()).clone();
        let root = self.root.get().cloned().flatten();
        let path = path_of(&document.uri);
        let association = config::associate(path.as_deref(), &settings, root.as_deref())?;
        self.models.load(&association.model, association.wall.as_deref())
    }

    /// A place as a location: in an open document, a file on disk, or the read-only copy of a
    /// stdlib module.
    fn location(&self, place: &Place) -> Option<Location> {
        let open = self
            .documents
            .all()
            .into_iter()
            .find(|d| d.canonical == place.file);
        let (uri, text) = match (&open, place.is_stdlib()) {
            (Some(document), _) => (document.uri.clone(), document.text().to_string()),
            (None, true) => {
                let module = asmrep::stdlib::module(place.file.trim_start_matches("std::"))?;
                (
                    Uri::from_file_path(stdlib_file(module)?)?,
                    module.text.to_string(),
                )
            }
            (None, false) => (
                Uri::from_file_path(&place.file)?,
                std::fs::read_to_string(&place.file).ok()?,
            ),
        };
        let index = LineIndex::new(&text);
        let range = PositionMap::new(&text, &index, self.encoding()).range(place.span);
        Some(Location { uri, range })
    }

    /// `asmrep/preview`: the document's wall as SVG (or its task spec), with the counts.
    pub async fn preview(&self, params: PreviewParams) -> Result<PreviewResult> {
        let document = self.document(&params.text_document.uri).await?;
        if document.kind == Kind::Project {
            return Ok(PreviewResult::message(
                "the project file lays no wall itself: open one of its rule files to see it",
            ));
        }
        let model = self.model_of(&document);
        self.guarded("preview", || {
            let association = model.as_deref().map_err(Clone::clone);
            features::preview::preview(&document, association, params.spec)
        })
        .await
    }
}

/// The geometry files read so far (by path and wall), kept while their size and modification
/// time stay the same.
#[derive(Default)]
struct Models {
    read: Mutex<HashMap<ModelKey, (Stamp, Arc<Model>)>>,
}

/// A model file and the wall chosen in it.
type ModelKey = (PathBuf, Option<String>);

/// A file's modification time and size.
type Stamp = (Option<SystemTime>, u64);

impl Models {
    fn load(&self, path: &Path, wall: Option<&str>) -> std::result::Result<Arc<Model>, String> {
        let meta = std::fs::metadata(path).map_err(|e| format!("the model {}: {e}", path.display()))?;
        let stamp = (meta.modified().ok(), meta.len());
        let mut read = self.read.lock().unwrap_or_else(|e| e.into_inner());
        let key = (path.to_path_buf(), wall.map(String::from));
        if let Some((read_at, model)) = read.get(&key) {
            if *read_at == stamp {
                return Ok(Arc::clone(model));
            }
        }
        let model = Arc::new(Model::read(path, wall)?);
        read.insert(key, (stamp, Arc::clone(&model)));
        Ok(model)
    }
}

/// The texts of other files, for hover: open documents first (they may be unsaved), then disk.
struct OpenFiles<'a>(&'a Documents);

impl Files for OpenFiles<'_> {
    fn text(&self, name: &str) -> Option<String> {
        if let Some(text) = features::std_text(name) {
            return Some(text.to_string());
        }
        match self.0.latest_of(name) {
            Some(text) => Some(text.to_string()),
            None => std::fs::read_to_string(name).ok(),
        }
    }
}

/// The stdlib module as a read-only file, for editors to open on "go to definition": written
/// once per stdlib content into the user's cache (`$XDG_CACHE_HOME/asmrep/std-HASH/`).
fn stdlib_file(module: &asmrep::stdlib::StdModule) -> Option<PathBuf> {
    let cache = std::env::var_os("XDG_CACHE_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|h| PathBuf::from(h).join(".cache")))
        .unwrap_or_else(std::env::temp_dir);
    let all: String = asmrep::stdlib::MODULES.iter().map(|m| m.text).collect();
    let dir = cache
        .join("asmrep")
        .join(format!("std-{}", &asmrep::spec::sha256_hex(all.as_bytes())[..16]));
    let path = dir.join(format!("{}.asm", module.name));
    if std::fs::read_to_string(&path).ok().as_deref() != Some(module.text) {
        std::fs::create_dir_all(&dir).ok()?;
        // Written whole under a name of its own, then renamed: another server starting at the
        // same time never opens half a file.
        let tmp = dir.join(format!(".{}.{}.tmp", module.name, std::process::id()));
        std::fs::write(&tmp, module.text).ok()?;
        std::fs::rename(&tmp, &path).ok()?;
        let mut permissions = std::fs::metadata(&path).ok()?.permissions();
        permissions.set_readonly(true);
        std::fs::set_permissions(&path, permissions).ok()?;
    }
    Some(path)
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
        #[allow(deprecated)] // `root_uri` is still what many clients send
        let root = params
            .workspace_folders
            .as_ref()
            .and_then(|f| f.first())
            .map(|f| &f.uri)
            .or(params.root_uri.as_ref())
            .and_then(path_of);
        let _ = self.root.set(root);
        if let Some(options) = &params.initialization_options {
            *self.settings.lock().unwrap_or_else(|e| e.into_inner()) = PreviewSettings::from_json(options);
        }
        Ok(InitializeResult {
            server_info: Some(ServerInfo {
                name: "asm-lsp".into(),
                version: Some(env!("CARGO_PKG_VERSION").into()),
            }),
            capabilities: capabilities(encoding),
            ..InitializeResult::default()
        })
    }

    async fn shutdown(&self) -> Result<()> {
        self.shut_down.store(true, Ordering::SeqCst);
        Ok(())
    }

    async fn did_open(&self, params: DidOpenTextDocumentParams) {
        let doc = params.text_document;
        self.update(doc.uri, doc.version, doc.text);
    }

    async fn did_change(&self, params: DidChangeTextDocumentParams) {
        let uri = params.text_document.uri;
        let Some((_, latest)) = self.documents.latest(&uri) else {
            return;
        };
        let encoding = self.encoding();
        let changes = params.content_changes;
        let Ok(text) = self
            .guarded("didChange", || apply_changes(&latest, changes, encoding))
            .await
        else {
            return;
        };
        self.update(uri, params.text_document.version, text);
    }

    async fn did_close(&self, params: DidCloseTextDocumentParams) {
        self.documents.close(&params.text_document.uri);
        self.client
            .publish_diagnostics(params.text_document.uri, Vec::new(), None)
            .await;
    }

    async fn formatting(&self, params: DocumentFormattingParams) -> Result<Option<Vec<TextEdit>>> {
        let document = self.document(&params.text_document.uri).await?;
        // The rules' layout is not TOML's.
        if document.kind == Kind::Project {
            return Ok(None);
        }
        let encoding = self.encoding();
        self.guarded("formatting", || {
            features::formatting::formatting(&document, encoding)
        })
        .await
    }

    async fn code_action(&self, params: CodeActionParams) -> Result<Option<CodeActionResponse>> {
        let document = self.document(&params.text_document.uri).await?;
        let encoding = self.encoding();
        let actions = self
            .guarded("codeAction", || {
                features::code_action::code_actions(&document, params.range, encoding)
            })
            .await?;
        Ok(Some(actions))
    }

    async fn did_change_configuration(&self, params: DidChangeConfigurationParams) {
        *self.settings.lock().unwrap_or_else(|e| e.into_inner()) =
            PreviewSettings::from_json(&params.settings);
        self.refresh_all();
    }

    async fn did_change_watched_files(&self, _: DidChangeWatchedFilesParams) {
        self.refresh_all();
    }

    async fn hover(&self, params: HoverParams) -> Result<Option<Hover>> {
        let (document, offset) = self.at(&params.text_document_position_params).await?;
        let files = OpenFiles(&self.documents);
        let encoding = self.encoding();
        self.guarded("hover", || {
            features::hover::hover(&document, offset, &files, encoding)
        })
        .await
    }

    async fn completion(&self, params: CompletionParams) -> Result<Option<CompletionResponse>> {
        let (document, offset) = self.at(&params.text_document_position).await?;
        let items = self
            .guarded("completion", || match document.kind {
                Kind::Rules => features::completion::completion(&document, offset),
                Kind::Project => features::project::completion(&document, offset),
            })
            .await?;
        Ok(Some(CompletionResponse::Array(items)))
    }

    async fn goto_definition(&self, params: GotoDefinitionParams) -> Result<Option<GotoDefinitionResponse>> {
        let (document, offset) = self.at(&params.text_document_position_params).await?;
        let place = self
            .guarded("definition", || {
                features::navigation::definition(&document, offset)
            })
            .await?;
        Ok(place
            .and_then(|p| self.location(&p))
            .map(GotoDefinitionResponse::Scalar))
    }

    async fn references(&self, params: ReferenceParams) -> Result<Option<Vec<Location>>> {
        let (document, offset) = self.at(&params.text_document_position).await?;
        let documents = self.documents.all();
        let with_declaration = params.context.include_declaration;
        let places = self
            .guarded("references", || {
                features::navigation::definition(&document, offset)
                    .map(|target| features::navigation::references(&documents, &target, with_declaration))
            })
            .await?;
        Ok(places.map(|places| places.iter().filter_map(|p| self.location(p)).collect()))
    }

    async fn prepare_rename(
        &self,
        params: TextDocumentPositionParams,
    ) -> Result<Option<PrepareRenameResponse>> {
        let (document, offset) = self.at(&params).await?;
        let encoding = self.encoding();
        self.guarded("prepareRename", || {
            let map = PositionMap::new(document.text(), &document.line_index, encoding);
            features::navigation::prepare_rename(&document, offset)
                .map(|span| PrepareRenameResponse::Range(map.range(span)))
        })
        .await
    }

    async fn rename(&self, params: RenameParams) -> Result<Option<WorkspaceEdit>> {
        let (document, offset) = self.at(&params.text_document_position).await?;
        let documents = self.documents.all();
        let new_name = params.new_name;
        let places = self
            .guarded("rename", || {
                let target = features::navigation::definition(&document, offset)
                    .ok_or_else(|| "there is no named definition here".to_string())?;
                features::navigation::rename(&documents, &target, &new_name)
            })
            .await?
            .map_err(Error::invalid_params)?;
        let mut changes: HashMap<Uri, Vec<TextEdit>> = HashMap::new();
        for place in &places {
            let location = self
                .location(place)
                .ok_or_else(|| Error::invalid_params(format!("{} cannot be read", place.file)))?;
            changes.entry(location.uri).or_default().push(TextEdit {
                range: location.range,
                new_text: new_name.clone(),
            });
        }
        Ok(Some(WorkspaceEdit {
            changes: Some(changes),
            ..WorkspaceEdit::default()
        }))
    }

    async fn document_symbol(&self, params: DocumentSymbolParams) -> Result<Option<DocumentSymbolResponse>> {
        let document = self.document(&params.text_document.uri).await?;
        let encoding = self.encoding();
        let symbols = self
            .guarded("documentSymbol", || {
                features::outline::document_symbols(&document, encoding)
            })
            .await?;
        if !self.prepared.enabled() {
            return Ok(Some(DocumentSymbolResponse::Nested(symbols)));
        }
        // The outline as JSON, once (see `prepared`), answered by a marker the transport
        // replaces with it.
        let json = serde_json::to_vec(&symbols).map_err(|e| Error {
            message: format!("asm-lsp: the outline does not serialise: {e}").into(),
            ..Error::internal_error()
        })?;
        Ok(Some(DocumentSymbolResponse::Nested(vec![
            features::outline::marker(self.prepared.stash(json)),
        ])))
    }

    async fn folding_range(&self, params: FoldingRangeParams) -> Result<Option<Vec<FoldingRange>>> {
        let document = self.document(&params.text_document.uri).await?;
        let encoding = self.encoding();
        let ranges = self
            .guarded("foldingRange", || {
                features::outline::folding_ranges(&document, encoding)
            })
            .await?;
        Ok(Some(ranges))
    }

    async fn semantic_tokens_full(
        &self,
        params: SemanticTokensParams,
    ) -> Result<Option<SemanticTokensResult>> {
        let document = self.document(&params.text_document.uri).await?;
        let encoding = self.encoding();
        // The rules' tokens would colour TOML wrongly: the client's TOML grammar does it.
        let data = match document.kind {
            Kind::Rules => {
                self.guarded("semanticTokens", || {
                    features::semantic_tokens::semantic_tokens(&document, encoding)
                })
                .await?
            }
            Kind::Project => Vec::new(),
        };
        Ok(Some(SemanticTokensResult::Tokens(SemanticTokens {
            result_id: None,
            data,
        })))
    }

    async fn inlay_hint(&self, params: InlayHintParams) -> Result<Option<Vec<InlayHint>>> {
        let document = self.document(&params.text_document.uri).await?;
        let encoding = self.encoding();
        let hints = self
            .guarded("inlayHint", || {
                features::inlay_hints::inlay_hints(&document, params.range, encoding)
            })
            .await?;
        Ok(Some(hints))
    }
}

/// What the server can do.
fn capabilities(encoding: Encoding) -> ServerCapabilities {
    ServerCapabilities {
        position_encoding: Some(encoding.kind()),
        text_document_sync: Some(TextDocumentSyncCapability::Kind(
            TextDocumentSyncKind::INCREMENTAL,
        )),
        hover_provider: Some(HoverProviderCapability::Simple(true)),
        completion_provider: Some(CompletionOptions {
            trigger_characters: Some(vec!["=".into(), ":".into(), " ".into()]),
            ..CompletionOptions::default()
        }),
        definition_provider: Some(OneOf::Left(true)),
        references_provider: Some(OneOf::Left(true)),
        rename_provider: Some(OneOf::Right(RenameOptions {
            prepare_provider: Some(true),
            work_done_progress_options: WorkDoneProgressOptions::default(),
        })),
        document_symbol_provider: Some(OneOf::Left(true)),
        folding_range_provider: Some(FoldingRangeProviderCapability::Simple(true)),
        semantic_tokens_provider: Some(
            SemanticTokensOptions {
                legend: features::semantic_tokens::legend(),
                full: Some(SemanticTokensFullOptions::Bool(true)),
                ..SemanticTokensOptions::default()
            }
            .into(),
        ),
        inlay_hint_provider: Some(OneOf::Left(true)),
        document_formatting_provider: Some(OneOf::Left(true)),
        code_action_provider: Some(CodeActionProviderCapability::Options(CodeActionOptions {
            code_action_kinds: Some(vec![CodeActionKind::QUICKFIX]),
            ..CodeActionOptions::default()
        })),
        ..ServerCapabilities::default()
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
