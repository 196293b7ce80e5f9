//! The geometric input: the ElemRep, read from IFC (STEP Part 21) or from its own JSON form.
//!
//! [`step`] reads and indexes the Part 21 text, [`ifc`] reads the IFC subset we need out of
//! it and extracts one [`ElemRep`] per wall; [`rep`] is the ElemRep itself.

// Errors are the cold path here (at most one per unreadable wall or file); returning the
// Diagnostic by value keeps `?` plain across the whole reader, at the price of a wider Result.
#![allow(clippy::result_large_err)]

pub mod ifc;
pub mod json;
pub mod rep;
pub mod step;
pub mod table;

pub use ifc::{ExtractError, ExtractOptions, Extraction};
pub use json::{from_json, to_json};
pub use rep::{
    ClipPlane, Connection, ConnectionEnd, ElemFile, ElemRep, ElemWarning, Opening, Reference, Wall,
};
pub use table::to_table;

use crate::diagnostic::Diagnostic;
use crate::source::SourceFile;

/// A model read by [`load`].
#[derive(Debug)]
pub struct Loaded {
    pub elem: ElemFile,
    /// Warnings, and errors for walls that could not be read (the others are in `elem`).
    pub diagnostics: Vec<Diagnostic>,
    /// The input as text, for rendering `diagnostics`; only kept when there are any.
    pub source: Option<SourceFile>,
}

impl Loaded {
    pub fn has_errors(&self) -> bool {
        self.diagnostics.iter().any(Diagnostic::is_error)
    }
}

/// Why [`read`] produced no walls.
#[derive(Debug)]
pub enum LoadError {
    /// The input is broken as a whole (exit code 1).
    Input {
        source: SourceFile,
        diagnostics: Vec<Diagnostic>,
    },
    /// `--wall` matched no wall (a usage error, exit code 2); `available` lists them.
    NoSuchWall { query: String, available: Vec<String> },
    /// `--reference` matched no element (a usage error, exit code 2).
    NoSuchReference { query: String },
}

impl std::fmt::Display for LoadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LoadError::Input { source, diagnostics } => {
                write!(
                    f,
                    "{}: {} error(s)",
                    source.name,
                    diagnostics.iter().filter(|d| d.is_error()).count()
                )
            }
            LoadError::NoSuchWall { query, available } => {
                write!(f, "no wall has the id, name or STEP id `{query}`")?;
                if available.is_empty() {
                    write!(f, "; the model has no walls")
                } else {
                    const SHOWN: usize = 20;
                    write!(
                        f,
                        "; the walls are: {}",
                        available
                            .iter()
                            .take(SHOWN)
                            .cloned()
                            .collect::<Vec<_>>()
                            .join(", ")
                    )?;
                    if available.len() > SHOWN {
                        write!(f, " and {} more", available.len() - SHOWN)?;
                    }
                    Ok(())
                }
            }
            LoadError::NoSuchReference { query } => write!(
                f,
                "no column, wall, slab or member has the id, name or STEP id `{query}` (or it has no body)"
            ),
        }
    }
}

/// Reads the walls of the file `name` whose bytes are `bytes`: an IFC model (STEP text), or an
/// ElemRep JSON file (an [`ElemFile`] or a single [`ElemRep`], recognised by its first
/// non-blank byte `{`), so that geometry that did not come from IFC can be used too.
/// `options.wall` selects walls in both; `options.reference` and the tolerance only apply to
/// IFC. `bytes` may be a memory map: it is indexed where it lies.
pub fn read(
    name: &str,
    bytes: impl AsRef<[u8]> + Send + Sync + 'static,
    options: &ExtractOptions,
) -> Result<Loaded, LoadError> {
    let name = name.to_string();
    let without_bom = bytes
        .as_ref()
        .strip_prefix(b"\xef\xbb\xbf")
        .unwrap_or(bytes.as_ref());
    if looks_like_json(without_bom) {
        let text = String::from_utf8_lossy(without_bom);
        let elem = from_json(&text).map_err(|d| LoadError::Input {
            source: SourceFile::new(name.clone(), text.to_string()),
            diagnostics: vec![d],
        })?;
        let elem = match &options.wall {
            Some(query) => select_walls(elem, query)?,
            None => elem,
        };
        return Ok(Loaded {
            elem,
            diagnostics: Vec::new(),
            source: None,
        });
    }
    let step = step::StepFile::index(bytes).map_err(|(bytes, diagnostic)| {
        let (source, diagnostics) = with_source(name.clone(), bytes.as_ref(), vec![*diagnostic]);
        LoadError::Input { source, diagnostics }
    })?;
    match ifc::extract(&step, options) {
        Ok(Extraction { elem, diagnostics }) if diagnostics.is_empty() => Ok(Loaded {
            elem,
            source: None,
            diagnostics,
        }),
        Ok(Extraction { elem, diagnostics }) => {
            let (source, diagnostics) = with_source(name, step.bytes(), diagnostics);
            Ok(Loaded {
                elem,
                source: Some(source),
                diagnostics,
            })
        }
        Err(ExtractError::Input(d)) => {
            let (source, diagnostics) = with_source(name, step.bytes(), vec![*d]);
            Err(LoadError::Input { source, diagnostics })
        }
        Err(ExtractError::NoSuchWall { query, available }) => Err(LoadError::NoSuchWall { query, available }),
        Err(ExtractError::NoSuchReference { query }) => Err(LoadError::NoSuchReference { query }),
    }
}

/// An ElemRep JSON file starts with `{` (after blanks); a STEP file never does.
fn looks_like_json(bytes: &[u8]) -> bool {
    bytes.iter().find(|b| !b.is_ascii_whitespace()) == Some(&b'{')
}

/// Keeps the walls whose id or name is `query`.
pub fn select_walls(mut elem: ElemFile, query: &str) -> Result<ElemFile, LoadError> {
    let available = elem
        .walls
        .iter()
        .map(|w| match &w.wall.name {
            Some(n) => format!("{} ({n})", w.wall.id),
            None => w.wall.id.clone(),
        })
        .collect();
    elem.walls
        .retain(|w| w.wall.id == query || w.wall.name.as_deref() == Some(query));
    if elem.walls.is_empty() {
        return Err(LoadError::NoSuchWall {
            query: query.to_string(),
            available,
        });
    }
    Ok(elem)
}

/// The file as text, with `diagnostics` widened to whole characters of it: the STEP reader
/// points at bytes, and in a UTF-8 file a byte may be inside a character, where no renderer
/// can cut the text (found by the fuzz target `ifc`).
pub fn with_source(
    name: String,
    bytes: &[u8],
    mut diagnostics: Vec<Diagnostic>,
) -> (SourceFile, Vec<Diagnostic>) {
    let source = source_file(name, bytes);
    let text = &source.text;
    let widen = |span: &mut crate::diagnostic::Span| {
        span.start = span.start.min(text.len());
        span.end = span.end.clamp(span.start, text.len());
        while !text.is_char_boundary(span.start) {
            span.start -= 1;
        }
        while !text.is_char_boundary(span.end) {
            span.end += 1;
        }
    };
    for d in &mut diagnostics {
        d.span.iter_mut().for_each(widen);
        d.labels.iter_mut().for_each(|l| widen(&mut l.span));
    }
    (source, diagnostics)
}

/// The file as text for rendering diagnostics, byte offsets preserved: a file that is not
/// UTF-8 (STEP is 8-bit) has its non-ASCII bytes shown as `?`.
pub fn source_file(name: String, bytes: &[u8]) -> SourceFile {
    let text = match std::str::from_utf8(bytes) {
        Ok(s) => s.to_string(),
        Err(_) => bytes
            .iter()
            .map(|&b| if b.is_ascii() { char::from(b) } else { '?' })
            .collect(),
    };
    SourceFile::new(name, text)
}

/// The stable diagnostic codes of reading IFC: errors `E04…`, warnings `W04…` (the other
/// stages' ranges, and every code's title, are in [`crate::codes`]).
pub mod codes {
    use crate::codes::Code;

    /// The file is not STEP text at all.
    pub const NOT_STEP: Code = Code::E0401;
    /// The file ends inside a comment, string, instance or section.
    pub const TRUNCATED: Code = Code::E0402;
    /// Malformed STEP syntax (in the structure or in an instance's parameters).
    pub const SYNTAX: Code = Code::E0403;
    /// FILE_SCHEMA is missing or names a schema that is not IFC2X3, IFC4 or IFC4X3.
    pub const UNKNOWN_SCHEMA: Code = Code::E0404;
    /// A reference to an entity number that is not in the file.
    pub const DANGLING_REFERENCE: Code = Code::E0405;
    /// An attribute holds the wrong kind of value or refers to the wrong entity type.
    pub const BAD_ATTRIBUTE: Code = Code::E0406;
    /// A cycle in the PlacementRelTo chain.
    pub const PLACEMENT_CYCLE: Code = Code::E0407;
    /// A wall without a usable body representation.
    pub const NO_BODY: Code = Code::E0408;
    /// Geometry we cannot read (an unsupported placement, curve or solid where one is needed).
    pub const UNSUPPORTED_GEOMETRY: Code = Code::E0409;
    /// An ElemRep JSON file that does not parse or describes an impossible wall.
    pub const BAD_ELEM_JSON: Code = Code::E0410;
    /// A wall read from the model that no layout can be made for: left out, so that what
    /// `elem` writes is what `compile --elem` reads.
    pub const UNLAYABLE_WALL: Code = Code::E0411;
    /// A shape's items in a cycle (a boolean operand or mapped representation leading back to
    /// itself), or nested deeper than the reader follows.
    pub const SHAPE_CYCLE: Code = Code::E0412;
    /// Complex instances `#n=(A()B())` were skipped.
    pub const COMPLEX_SKIPPED: Code = Code::W0401;
    /// The wall's footprint is not a rectangle along its axis (mitred or irregular ends):
    /// axis, body and quantities disagree on the length.
    pub const NOT_A_BOX: Code = Code::W0402;
    /// The wall's body is clipped (half-space, boolean difference): its top or ends are not flat.
    pub const CLIPPED_BODY: Code = Code::W0403;
    /// The wall's axis is curved or a polyline.
    pub const CURVED_AXIS: Code = Code::W0404;
    /// The material layers and the body disagree on the thickness.
    pub const THICKNESS_MISMATCH: Code = Code::W0405;
    /// An opening does not pass through the wall, or lies outside it.
    pub const PARTIAL_OPENING: Code = Code::W0406;
    /// The project has no length unit; metres assumed.
    pub const NO_LENGTH_UNIT: Code = Code::W0407;
    /// The reference chosen with `--reference` does not touch an end of the wall.
    pub const REFERENCE_NOT_TOUCHING: Code = Code::W0408;
    /// The wall has no axis representation; the frame comes from the body.
    pub const NO_AXIS: Code = Code::W0409;
    /// A representation item we do not read was ignored.
    pub const IGNORED_ITEM: Code = Code::W0410;
}
