//! The one place the server calls `asmrep`'s analysis, and which loader resolves a document's
//! imports: relative to its file on disk, or only the standard library for unsaved buffers.

use asmrep::check::{Analysis, FsLoader, StdlibOnly};
use asmrep::SourceFile;

pub fn analyze(source: &SourceFile, on_disk: bool) -> Analysis {
    if on_disk {
        asmrep::check::analyze(source, &FsLoader)
    } else {
        asmrep::check::analyze(source, &StdlibOnly)
    }
}
