//! The open documents: their text, version and the analysis of exactly that text.
//!
//! A document and its analysis are replaced together, under one lock, so a request always sees
//! an analysis of the text it asks about, and diagnostics are published only for the version
//! they were computed from (a newer edit makes the older result stale, and it is dropped).

pub use crate::analysis::OpenTexts;
use asmrep::check::Analysis;
use asmrep::{LineIndex, SourceFile};
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use tower_lsp_server::ls_types::Uri;

/// One open document, analysed.
pub struct Document {
    pub uri: Uri,
    pub version: i32,
    pub source: SourceFile,
    /// The name imports of this file are known by (its canonical path), to match references
    /// from other documents.
    pub canonical: String,
    pub line_index: LineIndex,
    pub analysis: Analysis,
}

impl Document {
    /// Analyses `text`; imports that are open in `open` are read from there.
    pub fn new(uri: Uri, version: i32, text: String, open: &OpenTexts) -> Document {
        let name = path_of(&uri).map_or_else(|| uri.to_string(), |p| p.display().to_string());
        let source = SourceFile::new(name, text);
        let analysis = crate::analysis::analyze(&source, path_of(&uri).is_some(), open);
        let line_index = LineIndex::new(&source.text);
        let canonical = canonical_name(&source.name);
        Document {
            uri,
            version,
            source,
            canonical,
            line_index,
            analysis,
        }
    }

    /// The text without an analysis, for when the checker failed on it: later incremental
    /// changes still apply to the right text.
    pub fn unchecked(uri: Uri, version: i32, text: String) -> Document {
        let name = path_of(&uri).map_or_else(|| uri.to_string(), |p| p.display().to_string());
        let source = SourceFile::new(name, text);
        let tree = asmrep::syntax::tree::File {
            header: None,
            items: Vec::new(),
            comments: Vec::new(),
            span: asmrep::Span::default(),
        };
        let analysis = Analysis {
            tree,
            diagnostics: Vec::new(),
            asmrep: None,
            spans: Default::default(),
            symbols: Default::default(),
        };
        Document {
            line_index: LineIndex::new(&source.text),
            canonical: canonical_name(&source.name),
            uri,
            version,
            source,
            analysis,
        }
    }

    pub fn text(&self) -> &str {
        &self.source.text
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

#[derive(Default)]
pub struct Documents {
    open: Mutex<HashMap<Uri, Arc<Document>>>,
}

impl Documents {
    pub fn get(&self, uri: &Uri) -> Option<Arc<Document>> {
        self.open
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .get(uri)
            .cloned()
    }

    /// Stores `document` unless a newer version is already there; the stored document, or `None`
    /// when it was stale.
    pub fn store(&self, document: Document) -> Option<Arc<Document>> {
        let mut open = self.open.lock().unwrap_or_else(|e| e.into_inner());
        if open
            .get(&document.uri)
            .is_some_and(|d| d.version > document.version)
        {
            return None;
        }
        let document = Arc::new(document);
        open.insert(document.uri.clone(), Arc::clone(&document));
        Some(document)
    }

    /// Whether `version` is still the current one of `uri` (for dropping stale results).
    pub fn is_current(&self, uri: &Uri, version: i32) -> bool {
        self.get(uri).is_some_and(|d| d.version == version)
    }

    pub fn close(&self, uri: &Uri) {
        self.open.lock().unwrap_or_else(|e| e.into_inner()).remove(uri);
    }

    /// The texts of the open documents, by canonical path, for reading imports.
    pub fn texts(&self) -> OpenTexts {
        let open = self.open.lock().unwrap_or_else(|e| e.into_inner());
        open.values()
            .map(|d| (d.canonical.clone(), d.text().to_string()))
            .collect()
    }

    pub fn all(&self) -> Vec<Arc<Document>> {
        let open = self.open.lock().unwrap_or_else(|e| e.into_inner());
        let mut all: Vec<_> = open.values().cloned().collect();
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
        assert!(documents
            .store(Document::new(uri.clone(), 2, "pattern {\n}\n".into(), &open))
            .is_some());
        assert!(documents
            .store(Document::new(uri.clone(), 1, "old".into(), &open))
            .is_none());
        assert_eq!(documents.get(&uri).unwrap().text(), "pattern {\n}\n");
        assert!(documents.is_current(&uri, 2) && !documents.is_current(&uri, 1));
        assert!(documents
            .store(Document::new(uri.clone(), 3, "new".into(), &open))
            .is_some());
    }
}
