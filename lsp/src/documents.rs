//! The open documents: the latest text of each, as the client sent it, and the analysis of
//! the latest text analysed.
//!
//! Edits apply to the latest text at once; analyses run one at a time per document, each on
//! the latest text when it starts (a burst of edits is analysed once, for its last version).
//! A document and its analysis are replaced together, under one lock, and only when they are
//! of the latest version: a request always sees an analysis of the text it asks about, and
//! an analysis a newer edit overtook is dropped, its diagnostics never published.

pub use crate::analysis::OpenTexts;
use asmrep::check::Analysis;
use asmrep::{LineIndex, SourceFile};
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use tokio::sync::watch;
use tower_lsp_server::ls_types::Uri;

/// What an open document is, by its file name: the project file `asmrep.toml` (whatever
/// language the client says it is in), or rules.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    Rules,
    Project,
}

impl Kind {
    pub fn of(uri: &Uri) -> Kind {
        if uri.as_str().rsplit(['/', ':']).next() == Some(asmrep::project::FILE_NAME) {
            Kind::Project
        } else {
            Kind::Rules
        }
    }
}

/// One open document, analysed.
pub struct Document {
    pub uri: Uri,
    pub version: i32,
    pub kind: Kind,
    pub source: SourceFile,
    /// The name imports of this file are known by (its canonical path), to match references
    /// from other documents.
    pub canonical: String,
    pub line_index: LineIndex,
    /// The checker's analysis; for the project file, one with no tree and the project file's
    /// diagnostics, so that diagnostics and quick fixes serve both kinds alike.
    pub analysis: Analysis,
    /// The files the analysis read (canonical paths, imports of imports included).
    pub imports: Vec<String>,
}

impl Document {
    /// Analyses `text`; imports that are open in `open` are read from there.
    pub fn new(uri: Uri, version: i32, text: String, open: &OpenTexts) -> Document {
        let name = path_of(&uri).map_or_else(|| uri.to_string(), |p| p.display().to_string());
        let source = SourceFile::new(name, text);
        let kind = Kind::of(&uri);
        let (analysis, imports) = match kind {
            Kind::Rules => crate::analysis::analyze(&source, path_of(&uri).is_some(), open),
            Kind::Project => (no_rules(asmrep::project::parse(&source).1), Vec::new()),
        };
        let line_index = LineIndex::new(&source.text);
        let canonical = canonical_name(&source.name);
        Document {
            uri,
            version,
            kind,
            source,
            canonical,
            line_index,
            analysis,
            imports,
        }
    }

    /// The text without an analysis, for when the checker failed on it: later incremental
    /// changes still apply to the right text.
    pub fn unchecked(uri: Uri, version: i32, text: String) -> Document {
        let name = path_of(&uri).map_or_else(|| uri.to_string(), |p| p.display().to_string());
        let source = SourceFile::new(name, text);
        Document {
            line_index: LineIndex::new(&source.text),
            canonical: canonical_name(&source.name),
            kind: Kind::of(&uri),
            uri,
            version,
            source,
            analysis: no_rules(Vec::new()),
            imports: Vec::new(),
        }
    }

    pub fn text(&self) -> &str {
        &self.source.text
    }
}

/// An analysis of no rules (an empty tree) with `diagnostics`.
fn no_rules(diagnostics: Vec<asmrep::Diagnostic>) -> Analysis {
    let tree = asmrep::syntax::tree::File {
        header: None,
        items: Vec::new(),
        comments: Vec::new(),
        span: asmrep::Span::default(),
    };
    Analysis {
        tree,
        diagnostics,
        asmrep: None,
        spans: Default::default(),
        symbols: Default::default(),
    }
}

/// A file's name as the checker's loader reports imports: canonical when it exists on disk.
pub fn canonical_name(name: &str) -> String {
    std::fs::canonicalize(name).map_or_else(|_| name.to_string(), |p| p.display().to_string())
}

/// The file path behind a `file:` URI.
pub fn path_of(uri: &Uri) -> Option<PathBuf> {
    uri.to_file_path().map(|p| p.into_owned())
}

/// An open document: what the client sent last, and what was analysed.
struct Open {
    version: i32,
    text: Arc<str>,
    /// Its canonical path, for finding the documents that import it.
    canonical: String,
    analysed: Option<Arc<Document>>,
    /// Why the next analysis is due: the text changed, or a file it imports did.
    edited: bool,
    imports_changed: bool,
    /// Whether an analysis of it is running (the one that will take the latest text next).
    running: bool,
}

/// What a document's analysis loop does next.
pub struct Next {
    pub version: i32,
    pub text: Arc<str>,
    /// The text changed (so the documents importing it are due too), rather than an import.
    pub edited: bool,
}

pub struct Documents {
    open: Mutex<HashMap<Uri, Open>>,
    /// Bumped whenever an analysis is stored or a document closes, for requests waiting for
    /// the analysis of the latest text.
    stored: watch::Sender<u64>,
}

impl Default for Documents {
    fn default() -> Documents {
        Documents {
            open: Mutex::default(),
            stored: watch::Sender::new(0),
        }
    }
}

impl Documents {
    fn lock(&self) -> std::sync::MutexGuard<'_, HashMap<Uri, Open>> {
        self.open.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The latest analysed document (maybe of an older text than the latest).
    pub fn get(&self, uri: &Uri) -> Option<Arc<Document>> {
        self.lock().get(uri).and_then(|o| o.analysed.clone())
    }

    /// The analysis of the latest text, once there is one; `None` when the document is not
    /// (or no longer) open.
    pub async fn current(&self, uri: &Uri) -> Option<Arc<Document>> {
        let mut stored = self.stored.subscribe();
        loop {
            {
                let open = self.lock();
                let o = open.get(uri)?;
                if let Some(document) = o.analysed.as_ref().filter(|d| d.version == o.version) {
                    return Some(Arc::clone(document));
                }
            }
            stored.changed().await.ok()?;
        }
    }

    /// The latest text of `uri` and its version, for applying incremental changes.
    pub fn latest(&self, uri: &Uri) -> Option<(i32, Arc<str>)> {
        self.lock().get(uri).map(|o| (o.version, Arc::clone(&o.text)))
    }

    /// The latest text of the open document whose canonical path is `canonical`.
    pub fn latest_of(&self, canonical: &str) -> Option<Arc<str>> {
        let open = self.lock();
        open.values()
            .find(|o| o.canonical == canonical)
            .map(|o| Arc::clone(&o.text))
    }

    /// Takes a new text of `uri` (ignored when older than the latest); whether the caller is
    /// to start the document's analysis loop (none is running).
    pub fn edit(&self, uri: &Uri, version: i32, text: String) -> bool {
        let mut open = self.lock();
        let o = open.entry(uri.clone()).or_insert_with(|| Open {
            version,
            text: Arc::from(""),
            canonical: canonical_name(
                &path_of(uri).map_or_else(|| uri.to_string(), |p| p.display().to_string()),
            ),
            analysed: None,
            edited: false,
            imports_changed: false,
            running: false,
        });
        if version < o.version {
            return false;
        }
        o.version = version;
        o.text = Arc::from(text);
        o.edited = true;
        !std::mem::replace(&mut o.running, true)
    }

    /// Marks the open documents that read `canonical` (the documents importing it) as due; the
    /// ones whose analysis loop the caller is to start.
    pub fn imports_changed(&self, canonical: &str) -> Vec<Uri> {
        let mut open = self.lock();
        let mut start = Vec::new();
        for (uri, o) in open.iter_mut() {
            let imports = o
                .analysed
                .as_ref()
                .is_some_and(|d| d.imports.iter().any(|i| i == canonical));
            if imports && o.canonical != canonical {
                o.imports_changed = true;
                if !std::mem::replace(&mut o.running, true) {
                    start.push(uri.clone());
                }
            }
        }
        start.sort_by(|a, b| a.as_str().cmp(b.as_str()));
        start
    }

    /// Marks every open document as due (settings, models or files on disk changed); the ones
    /// whose analysis loop the caller is to start.
    pub fn all_changed(&self) -> Vec<Uri> {
        let mut open = self.lock();
        let mut start = Vec::new();
        for (uri, o) in open.iter_mut() {
            o.imports_changed = true;
            if !std::mem::replace(&mut o.running, true) {
                start.push(uri.clone());
            }
        }
        start.sort_by(|a, b| a.as_str().cmp(b.as_str()));
        start
    }

    /// The text a document's analysis loop analyses next, or `None` (and the loop ends) when
    /// nothing is due.
    pub fn next(&self, uri: &Uri) -> Option<Next> {
        let mut open = self.lock();
        let o = open.get_mut(uri)?;
        if !(o.edited || o.imports_changed) {
            o.running = false;
            return None;
        }
        let edited = std::mem::take(&mut o.edited);
        o.imports_changed = false;
        Some(Next {
            version: o.version,
            text: Arc::clone(&o.text),
            edited,
        })
    }

    /// Stores `document` if it is of the latest version; the stored document, or `None` when a
    /// newer edit overtook it (it is dropped).
    pub fn store(&self, document: Document) -> Option<Arc<Document>> {
        let mut open = self.lock();
        // The text too: a document closed and opened again may repeat a version.
        let o = open
            .get_mut(&document.uri)
            .filter(|o| o.version == document.version && *o.text == *document.text())?;
        let document = Arc::new(document);
        o.analysed = Some(Arc::clone(&document));
        drop(open);
        self.stored.send_modify(|n| *n += 1);
        Some(document)
    }

    /// Whether `version` is still the latest of `uri` (for dropping stale results).
    pub fn is_current(&self, uri: &Uri, version: i32) -> bool {
        self.lock().get(uri).is_some_and(|o| o.version == version)
    }

    pub fn close(&self, uri: &Uri) {
        self.lock().remove(uri);
        self.stored.send_modify(|n| *n += 1);
    }

    /// The latest texts of the open documents, by canonical path, for reading imports.
    pub fn texts(&self) -> OpenTexts {
        self.lock()
            .values()
            .map(|o| (o.canonical.clone(), o.text.to_string()))
            .collect()
    }

    /// The analysed documents, by URI.
    pub fn all(&self) -> Vec<Arc<Document>> {
        let mut all: Vec<_> = self.lock().values().filter_map(|o| o.analysed.clone()).collect();
        all.sort_by(|a, b| a.uri.as_str().cmp(b.uri.as_str()));
        all
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::str::FromStr;

    #[test]
    fn a_stale_analysis_is_dropped() {
        let uri = Uri::from_str("untitled:a.asm").unwrap();
        let documents = Documents::default();
        let open = OpenTexts::default();
        documents.edit(&uri, 1, "old".into());
        documents.edit(&uri, 2, "pattern {\n}\n".into());
        assert!(documents
            .store(Document::new(uri.clone(), 1, "old".into(), &open))
            .is_none());
        assert!(documents.get(&uri).is_none(), "nothing analysed yet");
        assert!(documents
            .store(Document::new(uri.clone(), 2, "pattern {\n}\n".into(), &open))
            .is_some());
        assert_eq!(documents.get(&uri).unwrap().text(), "pattern {\n}\n");
        assert!(documents.is_current(&uri, 2) && !documents.is_current(&uri, 1));
        assert!(
            !documents.edit(&uri, 1, "older".into()),
            "an older version is ignored"
        );
        assert_eq!(&*documents.latest(&uri).unwrap().1, "pattern {\n}\n");
    }

    #[test]
    fn a_burst_of_edits_is_analysed_once_at_its_last_version() {
        let uri = Uri::from_str("untitled:a.asm").unwrap();
        let documents = Documents::default();
        assert!(
            documents.edit(&uri, 1, "a".into()),
            "the first edit starts the loop"
        );
        assert!(!documents.edit(&uri, 2, "ab".into()), "the loop is running");
        assert!(!documents.edit(&uri, 3, "abc".into()));
        let next = documents.next(&uri).expect("due");
        assert_eq!((next.version, &*next.text, next.edited), (3, "abc", true));
        assert!(
            documents.next(&uri).is_none(),
            "nothing more is due: the loop ends"
        );
        assert!(
            documents.edit(&uri, 4, "abcd".into()),
            "and the next edit starts it again"
        );
    }

    #[test]
    fn only_the_documents_importing_a_file_are_due_when_it_changes() {
        let dir = std::env::temp_dir().join(format!("asm-lsp-importers-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let files = [
            ("common.asm", "pattern p {\n    bond = stack\n}\n"),
            ("main.asm", "use \"common.asm\"\npattern = p\n"),
            ("other.asm", "pattern q {\n    bond = stack\n}\n"),
        ];
        let documents = Documents::default();
        let mut uris = Vec::new();
        for (name, text) in files {
            let path = dir.join(name);
            std::fs::write(&path, text).unwrap();
            let uri = Uri::from_file_path(&path).unwrap();
            documents.edit(&uri, 1, text.into());
            let document = Document::new(uri.clone(), 1, text.into(), &documents.texts());
            documents.store(document).expect("current");
            assert!(documents.next(&uri).is_some() && documents.next(&uri).is_none());
            uris.push(uri);
        }
        let common = canonical_name(&dir.join("common.asm").display().to_string());
        assert_eq!(documents.imports_changed(&common), [uris[1].clone()]);
        let next = documents.next(&uris[1]).expect("main.asm is due");
        assert!(!next.edited, "for its import, not an edit of its own");
        assert!(documents.next(&uris[2]).is_none(), "other.asm is not due");
        let _ = std::fs::remove_dir_all(dir);
    }
}
