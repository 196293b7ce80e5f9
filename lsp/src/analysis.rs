//! The one place the server calls `asmrep`'s analysis, and which loader resolves a document's
//! imports: relative to its file on disk, preferring the text of open documents (which may be
//! unsaved), or only the standard library for unsaved buffers.

use asmrep::check::{Analysis, FsLoader, Loader, StdlibOnly};
use asmrep::SourceFile;
use std::collections::HashMap;
use std::path::Path;

/// The texts of the open documents, by canonical path.
pub type OpenTexts = HashMap<String, String>;

pub fn analyze(source: &SourceFile, on_disk: bool, open: &OpenTexts) -> Analysis {
    if on_disk {
        asmrep::check::analyze(source, &OpenFirst { open })
    } else {
        asmrep::check::analyze(source, &StdlibOnly)
    }
}

/// Imports as [`FsLoader`] finds them, read from the editor's buffer when the file is open.
struct OpenFirst<'a> {
    open: &'a OpenTexts,
}

impl Loader for OpenFirst<'_> {
    fn load(&self, from: &str, import: &str) -> Result<SourceFile, String> {
        let base = Path::new(from).parent().unwrap_or(Path::new(""));
        if let Ok(path) = base.join(import).canonicalize() {
            let name = path.display().to_string();
            if let Some(text) = self.open.get(&name) {
                return Ok(SourceFile::new(name, text.clone()));
            }
        }
        FsLoader.load(from, import)
    }

    fn canonical(&self, name: &str) -> String {
        FsLoader.canonical(name)
    }
}
