//! The disk, for the core: every input `asmc` reads goes through here. Inputs are read only
//! when they are regular files (or standard input): `/dev/zero` or a FIFO would never end.
//! Each kind has a size limit ([`Kind`]; `ASMREP_MAX_INPUT_MB` raises them all), a text's
//! byte-order mark is skipped, and every file read is noted, so that no output replaces it
//! ([`crate::output::note_input`]).

use crate::output::note_input;
use asmrep::check::{analyze, Analysis, FileLoader, FileSystem};
use asmrep::elem::{self, ExtractOptions, LoadError, Loaded};
use asmrep::SourceFile;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// The real file system, for imports.
pub struct Disk;

impl FileSystem for Disk {
    fn read_to_string(&self, path: &Path) -> std::io::Result<String> {
        read_text(path, Kind::Rules)
    }

    fn canonicalize(&self, path: &Path) -> std::io::Result<PathBuf> {
        std::fs::canonicalize(path)
    }
}

/// Imports relative to the importing file, on disk.
pub const DISK_LOADER: FileLoader<Disk> = FileLoader(Disk);

/// Reads and checks the rule file at `path`, with imports relative to it.
pub fn analyze_path(path: &Path) -> std::io::Result<(SourceFile, Analysis)> {
    let text = read_text(path, Kind::Rules)?;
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

impl std::ops::Deref for FileBytes {
    type Target = [u8];
    fn deref(&self) -> &[u8] {
        match &*self.0 {
            Contents::Mapped(m) => m,
            Contents::Read(v) => v,
        }
    }
}

impl AsRef<[u8]> for FileBytes {
    fn as_ref(&self) -> &[u8] {
        self
    }
}

/// Files from this size on are memory-mapped rather than read.
const MAP_THRESHOLD: u64 = 1 << 20;

/// What an input is, for its size limit: far above any real file of its kind, low enough that
/// a mistaken path (a disk image, a log) is refused at once rather than read.
#[derive(Clone, Copy)]
pub enum Kind {
    /// `.asm` files and the AsmRep JSON form.
    Rules,
    /// IFC models and ElemRep JSON. The STEP index takes files up to 4 GiB.
    Model,
    /// Task specs (a 1,000-wall model's is about 250 MB).
    Spec,
    /// Shop drawings, and the benchmark's case files.
    Drawing,
}

impl Kind {
    fn default_limit_mb(self) -> u64 {
        match self {
            Kind::Rules => 64,
            Kind::Model => 4096,
            Kind::Spec => 4096,
            Kind::Drawing => 256,
        }
    }

    fn name(self) -> &'static str {
        match self {
            Kind::Rules => "rule file",
            Kind::Model => "model",
            Kind::Spec => "task spec",
            Kind::Drawing => "drawing",
        }
    }

    /// The limit in bytes: `ASMREP_MAX_INPUT_MB` when set (for every kind), else the default.
    fn limit(self) -> u64 {
        max_input_mb()
            .unwrap_or(self.default_limit_mb())
            .saturating_mul(1 << 20)
    }
}

/// `ASMREP_MAX_INPUT_MB`, read once per run; a value that is not a whole number of MB is
/// said so once and ignored.
fn max_input_mb() -> Option<u64> {
    static SETTING: std::sync::OnceLock<Option<u64>> = std::sync::OnceLock::new();
    *SETTING.get_or_init(|| {
        let value = std::env::var("ASMREP_MAX_INPUT_MB").ok()?;
        let mb = value.trim().parse::<u64>().ok();
        if mb.is_none() {
            eprintln!("warning: ASMREP_MAX_INPUT_MB={value:?} is not a whole number of MB; the default limits apply");
        }
        mb
    })
}

/// Opens an input: a regular file within its kind's limit. Returns the file and its length.
fn open_input(path: &Path, kind: Kind) -> std::io::Result<(std::fs::File, u64)> {
    let file = std::fs::File::open(path)?;
    let metadata = file.metadata()?;
    if !metadata.is_file() {
        let what = if metadata.is_dir() {
            "a directory"
        } else {
            "not a regular file (a device, FIFO or socket)"
        };
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            format!("{what}; inputs are read from regular files or standard input (`-`)"),
        ));
    }
    too_large(metadata.len(), kind)?;
    note_input(&file);
    Ok((file, metadata.len()))
}

fn too_large(len: u64, kind: Kind) -> std::io::Result<()> {
    let limit = kind.limit();
    if len > limit {
        return Err(std::io::Error::new(
            std::io::ErrorKind::InvalidInput,
            format!(
                "{len} bytes is more than a {} may have here ({} MB; set ASMREP_MAX_INPUT_MB to raise it)",
                kind.name(),
                limit >> 20
            ),
        ));
    }
    Ok(())
}

/// A text input (the file at `path`, or standard input for `-`), its byte-order mark skipped.
/// A file that is not UTF-8 is an `InvalidData` error.
pub fn read_text(path: &Path, kind: Kind) -> std::io::Result<String> {
    let mut bytes = Vec::new();
    if path == Path::new("-") {
        std::io::Read::read_to_end(
            &mut std::io::Read::take(std::io::stdin().lock(), kind.limit() + 1),
            &mut bytes,
        )?;
        too_large(bytes.len() as u64, kind)?;
    } else {
        let (file, len) = open_input(path, kind)?;
        bytes.reserve_exact(len as usize);
        std::io::Read::read_to_end(&mut std::io::Read::take(&file, kind.limit() + 1), &mut bytes)?;
        // A file that grew while being read.
        too_large(bytes.len() as u64, kind)?;
    }
    let text = String::from_utf8(bytes).map_err(|_| {
        std::io::Error::new(
            std::io::ErrorKind::InvalidData,
            "stream did not contain valid UTF-8",
        )
    })?;
    Ok(match text.strip_prefix('\u{feff}') {
        Some(rest) => rest.to_string(),
        None => text,
    })
}

/// A whole input's bytes (mapped when large). Byte-order marks are the reader's business: the
/// STEP reader skips one, and [`asmrep::elem::read`] too before JSON.
pub fn read_bytes(path: &Path, kind: Kind) -> std::io::Result<FileBytes> {
    let (file, len) = open_input(path, kind)?;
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
    let bytes = read_bytes(path, Kind::Model).map_err(ModelError::Io)?;
    let loaded = elem::read(&path.display().to_string(), bytes.clone(), options).map_err(ModelError::Load)?;
    Ok((loaded, bytes))
}
