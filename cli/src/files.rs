//! The disk, for the core: rule files and their imports, and models read (or mapped) as bytes.

use asmrep::check::{analyze, Analysis, FileLoader, FileSystem};
use asmrep::elem::{self, ExtractOptions, LoadError, Loaded};
use asmrep::SourceFile;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The real file system, for imports.
pub struct Disk;

impl FileSystem for Disk {
    fn read_to_string(&self, path: &Path) -> std::io::Result<String> {
        std::fs::read_to_string(path)
    }

    fn canonicalize(&self, path: &Path) -> std::io::Result<PathBuf> {
        std::fs::canonicalize(path)
    }
}

/// Imports relative to the importing file, on disk.
pub const DISK_LOADER: FileLoader<Disk> = FileLoader(Disk);

/// Reads and checks the rule file at `path`, with imports relative to it.
pub fn analyze_path(path: &Path) -> std::io::Result<(SourceFile, Analysis)> {
    let text = std::fs::read_to_string(path)?;
    let file = SourceFile::new(path.display().to_string(), text);
    let analysis = analyze(&file, &DISK_LOADER);
    Ok((file, analysis))
}

/// A whole file's bytes, shared: mapped for large files (no copy, paged in as the STEP index is
/// built), read for small ones.
#[derive(Clone)]
pub struct FileBytes(Arc<Contents>);

enum Contents {
    Mapped(memmap2::Mmap),
    Read(Vec<u8>),
}

impl AsRef<[u8]> for FileBytes {
    fn as_ref(&self) -> &[u8] {
        match &*self.0 {
            Contents::Mapped(m) => m,
            Contents::Read(v) => v,
        }
    }
}

/// Files from this size on are memory-mapped rather than read.
const MAP_THRESHOLD: u64 = 1 << 20;

pub fn read_bytes(path: &Path) -> std::io::Result<FileBytes> {
    let file = std::fs::File::open(path)?;
    let len = file.metadata()?.len();
    let contents = if len >= MAP_THRESHOLD {
        // SAFETY: the map is read-only and private to this process; a file truncated by
        // another process while we read it could fault, which is the accepted trade-off
        // of every memory-mapping reader (the alternative costs a full copy).
        // Populated: the whole file is read anyway, and one call faults it in faster than
        // a page fault every 4 KiB.
        Contents::Mapped(unsafe { memmap2::MmapOptions::new().populate().map(&file) }?)
    } else {
        let mut v = Vec::with_capacity(len as usize);
        std::io::Read::read_to_end(&mut &file, &mut v)?;
        Contents::Read(v)
    };
    Ok(FileBytes(Arc::new(contents)))
}

/// Why a model gave no walls: it cannot be read (exit 2), or the core's reasons.
pub enum ModelError {
    Io(std::io::Error),
    Load(LoadError),
}

/// Reads the model at `path` (IFC or ElemRep JSON, see [`elem::read`]); its bytes are kept for
/// the spec's provenance.
pub fn load_model(path: &Path, options: &ExtractOptions) -> Result<(Loaded, FileBytes), ModelError> {
    let bytes = read_bytes(path).map_err(ModelError::Io)?;
    let loaded = elem::read(&path.display().to_string(), bytes.clone(), options).map_err(ModelError::Load)?;
    Ok((loaded, bytes))
}
