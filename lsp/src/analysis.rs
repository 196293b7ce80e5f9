//! The one place the server calls `asmrep`'s analysis, and which loader resolves a document's
//! imports: relative to its file on disk, preferring the text of open documents (which may be
//! unsaved), or only the standard library for unsaved buffers.

use asmrep::check::{Analysis, FileLoader, FileSystem, StdlibOnly};
use asmrep::SourceFile;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// The texts of the open documents, by canonical path.
pub type OpenTexts = HashMap<String, String>;

pub fn analyze(source: &SourceFile, on_disk: bool, open: &OpenTexts) -> Analysis {
    if on_disk {
        asmrep::check::analyze(source, &FileLoader(OpenFirst { open }))
    } else {
        asmrep::check::analyze(source, &StdlibOnly)
    }
}

/// The disk as the editor sees it: the text of an open document (which may be unsaved) is
/// read from its buffer, any other file from disk.
struct OpenFirst<'a> {
    open: &'a OpenTexts,
}

impl FileSystem for OpenFirst<'_> {
    fn read_to_string(&self, path: &Path) -> std::io::Result<String> {
        match self.open.get(&path.display().to_string()) {
            Some(text) => Ok(text.clone()),
            None => std::fs::read_to_string(path),
        }
    }

    fn canonicalize(&self, path: &Path) -> std::io::Result<PathBuf> {
        std::fs::canonicalize(path)
    }
}
