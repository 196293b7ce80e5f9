//! Tree → AsmRep: name resolution (`use`, definitions, presets with `with { … }`, imports of
//! the user's own files with cycles reported), types and units, the rule checks, and the
//! lowering to the [`AsmRep`] with every default made explicit.
//!
//! [`analyze`] reports every problem of a file in one run. Files are either *rule files*
//! (with top-level `block`, `pattern` and `layout` sections: they lower to an AsmRep) or
//! *libraries* (named definitions only, like the stdlib): a library checks clean without an
//! AsmRep. Definitions are checked field by field wherever they are; the checks that relate
//! fields to each other (head joint inside the joint range, …) run on the lowered rules.

mod eval;
pub mod query;
mod resolve;
pub mod rule_file;
mod rules;
pub mod schema;
mod suggest;

pub use eval::{unit_mm, Evaluated, Set, Typed, UNITS};
pub use suggest::{edit_distance, nearest, replacement};

use crate::asmrep::{AsmRep, RuleSpans};
use crate::diagnostic::{Diagnostic, Span};
use crate::source::SourceFile;
use crate::syntax::tree::File;
use schema::{EnumValue, FieldSpec, SectionKind};
use std::path::{Path, PathBuf};

/// Finds the files that `use "…"` names. Stdlib modules (`std::…`) never go through a loader.
pub trait Loader {
    /// Reads `import` as written in the file named `from`. The returned file's name must be
    /// canonical: two imports of the same file give the same name (that is how cycles and
    /// repeated imports are recognised).
    fn load(&self, from: &str, import: &str) -> Result<SourceFile, String>;

    /// The canonical name of the file being analysed (for cycle detection).
    fn canonical(&self, name: &str) -> String {
        name.to_string()
    }
}

/// What following `use "…"` needs of a file system: reading a file and naming it canonically.
/// The core never touches the disk itself: `asmc` implements this on the disk, the language
/// server over its open documents, tests in memory (Gleam's `FileSystemReader`).
pub trait FileSystem {
    fn read_to_string(&self, path: &Path) -> std::io::Result<String>;
    /// The one name of `path`, resolving `..` and links, so that two imports of the same file
    /// are recognised (for cycles); an error when there is no such file.
    fn canonicalize(&self, path: &Path) -> std::io::Result<PathBuf>;
}

/// Imports relative to the importing file's directory, through a [`FileSystem`].
pub struct FileLoader<F>(pub F);

impl<F: FileSystem> Loader for FileLoader<F> {
    fn load(&self, from: &str, import: &str) -> Result<SourceFile, String> {
        let base = Path::new(from).parent().unwrap_or(Path::new(""));
        let path = base.join(import);
        let canonical = self
            .0
            .canonicalize(&path)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        let text = self
            .0
            .read_to_string(&canonical)
            .map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(SourceFile::new(canonical.display().to_string(), text))
    }

    fn canonical(&self, name: &str) -> String {
        self.0
            .canonicalize(Path::new(name))
            .map_or_else(|_| name.to_string(), |p| p.display().to_string())
    }
}

/// Knows only the stdlib: for standard input and in-memory texts, where a relative path has
/// nothing to be relative to.
pub struct StdlibOnly;

impl Loader for StdlibOnly {
    fn load(&self, _from: &str, import: &str) -> Result<SourceFile, String> {
        Err(format!(
            "`{import}` cannot be imported here: only files on disk can import other files"
        ))
    }
}

/// Files held in memory, by name; names are joined to the importing file's directory like
/// paths (`a/b.asm` importing `c.asm` reads `a/c.asm`). For tests and editors' unsaved buffers.
#[derive(Default)]
pub struct MemoryLoader {
    pub files: std::collections::BTreeMap<String, String>,
}

impl Loader for MemoryLoader {
    fn load(&self, from: &str, import: &str) -> Result<SourceFile, String> {
        let dir = from.rfind('/').map_or("", |i| &from[..=i]);
        let name = format!("{dir}{import}");
        self.files
            .get(&name)
            .map(|text| SourceFile::new(name.clone(), text.clone()))
            .ok_or_else(|| format!("{name}: no such file"))
    }
}

/// Everything the checker learnt about one file.
#[derive(Debug, Clone)]
pub struct Analysis {
    pub tree: File,
    /// Every problem, sorted by position.
    pub diagnostics: Vec<Diagnostic>,
    /// The lowered rules: `Some` exactly when there is no error and the file is a rule file.
    pub asmrep: Option<AsmRep>,
    /// Where each AsmRep value was set (dotted JSON path → span).
    pub spans: RuleSpans,
    pub symbols: Symbols,
}

impl Analysis {
    pub fn has_errors(&self) -> bool {
        self.diagnostics.iter().any(Diagnostic::is_error)
    }
}

/// Resolved names, for hover, completion and go-to-definition.
#[derive(Debug, Clone, Default)]
pub struct Symbols {
    /// The named definitions of this file.
    pub definitions: Vec<Definition>,
    /// Every name that refers to a definition, with where that definition is.
    pub references: Vec<Reference>,
    /// Every field name, with its entry in the schema.
    pub fields: Vec<(Span, &'static FieldSpec)>,
    /// Every enum value, with its entry in the schema.
    pub values: Vec<(Span, &'static EnumValue)>,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Definition {
    pub name: String,
    pub kind: SectionKind,
    /// The span of its name.
    pub span: Span,
    /// The span of the whole definition.
    pub entry_span: Span,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Reference {
    pub span: Span,
    /// The file the definition is in: this file's name, a path, or `std::formats`.
    pub file: String,
    pub name: String,
    pub kind: SectionKind,
    /// The span of the definition's name in that file.
    pub target: Span,
    /// The span of the whole definition in that file.
    pub entry: Span,
}

/// Parses and checks `file`; imports are read through `loader`.
pub fn analyze(file: &SourceFile, loader: &dyn Loader) -> Analysis {
    resolve::Checker::new(loader).run(file)
}
