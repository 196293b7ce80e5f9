//! The one place the server calls `asmrep`'s analysis, and which loader resolves a document's
//! imports: relative to its file on disk, preferring the text of open documents (which may be
//! unsaved), or only the standard library for unsaved buffers.

use asmrep::check::{Analysis, FileLoader, FileSystem, StdlibOnly};
use asmrep::SourceFile;
use std::cell::RefCell;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The texts of the open documents, by canonical path.
pub type OpenTexts = HashMap<String, String>;

/// The analysis, and the files it read (canonical paths, imports of imports included): an
/// edit of one of them makes it stale.
pub fn analyze(source: &SourceFile, on_disk: bool, open: &OpenTexts) -> (Analysis, Vec<String>) {
    if on_disk {
        let loader = FileLoader(OpenFirst {
            open,
            read: RefCell::default(),
        });
        let analysis = asmrep::check::analyze(source, &loader);
        (analysis, loader.0.read.into_inner())
    } else {
        (asmrep::check::analyze(source, &StdlibOnly), Vec::new())
    }
}

/// The disk as the editor sees it: the text of an open document (which may be unsaved) is
/// read from its buffer, any other file from disk.
struct OpenFirst<'a> {
    open: &'a OpenTexts,
    read: RefCell<Vec<String>>,
}

impl FileSystem for OpenFirst<'_> {
    fn read_to_string(&self, path: &Path) -> std::io::Result<String> {
        let name = path.display().to_string();
        let text = match self.open.get(&name) {
            Some(text) => Ok(text.clone()),
            None => std::fs::read_to_string(path),
        };
        self.read.borrow_mut().push(name);
        text
    }

    fn canonicalize(&self, path: &Path) -> std::io::Result<PathBuf> {
        std::fs::canonicalize(path)
    }
}
