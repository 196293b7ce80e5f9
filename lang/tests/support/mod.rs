//! The disk, for tests of the core (which reads none itself): rule files with their imports,
//! and models.
#![allow(dead_code)] // each test file uses a different part

use asmrep::check::{analyze, Analysis, FileLoader, FileSystem};
use asmrep::elem::{self, ExtractOptions, Loaded};
use asmrep::SourceFile;
use std::path::{Path, PathBuf};

pub mod summary;

struct TestDisk;

impl FileSystem for TestDisk {
    fn read_to_string(&self, path: &Path) -> std::io::Result<String> {
        std::fs::read_to_string(path)
    }

    fn canonicalize(&self, path: &Path) -> std::io::Result<PathBuf> {
        path.canonicalize()
    }
}

/// Checks the rule file at `path`, imports relative to it.
pub fn analyze_file(path: &Path) -> (SourceFile, Analysis) {
    let text = std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let file = SourceFile::new(path.display().to_string(), text);
    let analysis = analyze(&file, &FileLoader(TestDisk));
    (file, analysis)
}

/// Reads the model at `path` as `asmc` does.
pub fn load_model(path: &Path, options: &ExtractOptions) -> Loaded {
    let bytes = std::fs::read(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    elem::read(&path.display().to_string(), bytes, options)
        .unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}
