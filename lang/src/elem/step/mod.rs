//! An ISO 10303-21 ("STEP Part 21") reader for IFC files.
//!
//! Reading is split so that a large model costs one pass over its bytes: [`StepFile::parse`]
//! checks the header and builds an index from entity id to the bytes of its instance (and its
//! type), without decoding any parameter; [`StepFile::get`] and [`Instance::args`] then decode
//! only the instances the extractor asks for, lazily and without allocating (see [`value`]).
//! The bytes can be a memory map the caller made ([`StepFile::index`] takes any byte owner).
//!
//! It accepts what real files contain: comments anywhere whitespace may be, `''` and `\X2\…\X0\`
//! escapes, typed parameters, `$`, `*`, enumerations, reals like `0.` and `1.E-05`, forward
//! references, gaps in the numbering, several DATA sections, and complex instances
//! `#n=(A(…)B(…))`, which are indexed but not decoded (the IFC subset we read has none).

pub mod lex;
pub mod plain;
pub mod value;

use crate::diagnostic::{Diagnostic, Span};
use crate::elem::codes;
use lex::{ScanError, ScanErrorKind};
use std::collections::HashMap;
use std::hash::{BuildHasherDefault, Hasher};
use std::sync::OnceLock;
pub use value::{parameter_at, split_parameters, Items, List, StepStr, SyntaxError, Value};

/// The bytes of a whole file, as the caller holds them: a `Vec`, or a memory map made by the
/// caller (no copy; the core maps nothing itself).
type Bytes = Box<dyn AsRef<[u8]> + Send + Sync>;

const UTF8_BOM: &[u8] = b"\xef\xbb\xbf";

/// Type id of a complex instance in the index.
const COMPLEX: u16 = u16::MAX;

/// Where one instance's text is: 12 bytes an instance, so that the index of a large model
/// stays small next to its text (files over 4 GiB are refused with a clear error).
#[derive(Debug, Clone, Copy, Default)]
struct Slot {
    /// Offset of the `#`.
    start: u32,
    /// From the `#` to the final `;`; 0 for an empty slot of the dense table.
    len: u32,
    ty: u16,
    /// From the `#` to the parameter list's `(`.
    args: u16,
}

impl Slot {
    fn is_empty(&self) -> bool {
        self.len == 0
    }
}

/// Id → slot. Dense (indexed by id, O(1)) while the numbering ascends with few gaps, the usual
/// case, built as the file is read; sparse (sorted by id, binary search) otherwise.
enum Table {
    Dense { slots: Vec<Slot>, count: usize },
    Sparse(Vec<(u32, Slot)>),
}

impl Table {
    fn push(&mut self, id: u32, slot: Slot) {
        if let Table::Dense { slots, count } = self {
            let at = id as usize;
            if at >= slots.len() && at <= 2 * *count + 1024 {
                if at > slots.len() {
                    slots.resize(at, Slot::default());
                }
                slots.push(slot);
                *count += 1;
                return;
            }
            // Descending, repeated or far-flung ids: switch to the general form.
            let pairs = slots
                .iter()
                .enumerate()
                .filter(|(_, s)| !s.is_empty())
                .map(|(i, s)| (i as u32, *s))
                .collect();
            *self = Table::Sparse(pairs);
        }
        if let Table::Sparse(pairs) = self {
            pairs.push((id, slot));
        }
    }

    /// Sorts a sparse table; a repeated id is an error naming both instances.
    fn finish(&mut self) -> Result<(), Diagnostic> {
        let Table::Sparse(pairs) = self else {
            return Ok(());
        };
        pairs.sort_by_key(|(id, s)| (*id, s.start));
        if let Some(w) = pairs.windows(2).find(|w| w[0].0 == w[1].0) {
            let span = |s: &Slot| Span::new(s.start as usize, s.start as usize + s.args as usize);
            return Err(Diagnostic::error(
                codes::SYNTAX,
                span(&w[1].1),
                format!("#{} is defined twice", w[1].0),
            )
            .with_label(span(&w[0].1), "first defined here")
            .with_hint("every entity number must be unique; the exporting tool wrote a broken file"));
        }
        Ok(())
    }

    fn get(&self, id: u32) -> Option<Slot> {
        match self {
            Table::Dense { slots, .. } => slots.get(id as usize).copied().filter(|s| !s.is_empty()),
            Table::Sparse(pairs) => pairs.binary_search_by_key(&id, |p| p.0).ok().map(|i| pairs[i].1),
        }
    }

    fn max_id(&self) -> u32 {
        match self {
            Table::Dense { slots, .. } => slots.len().saturating_sub(1) as u32,
            Table::Sparse(pairs) => pairs.last().map_or(0, |p| p.0),
        }
    }

    fn len(&self) -> usize {
        match self {
            Table::Dense { count, .. } => *count,
            Table::Sparse(pairs) => pairs.len(),
        }
    }

    /// The instances whose slot passes `keep`, in id order.
    fn iter_where<F: FnMut(&Slot) -> bool>(&self, keep: F) -> TableIter<'_, F> {
        match self {
            Table::Dense { slots, .. } => TableIter::Dense(slots.iter().enumerate(), keep),
            Table::Sparse(pairs) => TableIter::Sparse(pairs.iter(), keep),
        }
    }
}

/// [`Table::iter_where`]: a plain enum rather than a boxed iterator, with the filter inside
/// the search, so that a scan for some types is one tight loop over the slots.
enum TableIter<'a, F> {
    Dense(std::iter::Enumerate<std::slice::Iter<'a, Slot>>, F),
    Sparse(std::slice::Iter<'a, (u32, Slot)>, F),
}

impl<F: FnMut(&Slot) -> bool> Iterator for TableIter<'_, F> {
    type Item = (u32, Slot);

    fn next(&mut self) -> Option<(u32, Slot)> {
        match self {
            TableIter::Dense(slots, keep) => slots
                .find(|(_, s)| !s.is_empty() && keep(s))
                .map(|(i, s)| (i as u32, *s)),
            TableIter::Sparse(pairs, keep) => pairs.find(|(_, s)| keep(s)).copied(),
        }
    }
}

/// A parsed and indexed STEP file.
pub struct StepFile {
    bytes: Bytes,
    schema: String,
    schema_span: Span,
    table: Table,
    /// Upper-case type names, by type id.
    types: Vec<String>,
    layout: Layout,
    line_starts: OnceLock<Vec<u32>>,
}

/// Where the parts of the file are that a writer which keeps the file and adds to it needs
/// (the IFC export): the header entities it rewrites and the end of the data.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    /// `FILE_NAME(…);`, from its name to its `;` inclusive, if the header has one.
    pub file_name: Option<Span>,
    /// `FILE_SCHEMA(…);`, likewise.
    pub file_schema: Span,
    /// The offset of the `ENDSEC` that closes the last DATA section, if there is one.
    pub data_end: Option<usize>,
}

/// One instance of the DATA section.
#[derive(Debug, Clone, Copy)]
pub struct Instance<'a> {
    pub id: u32,
    /// Upper-case entity name (`IFCWALL`); empty for a complex instance.
    pub type_name: &'a str,
    /// From `#` to `;` inclusive.
    pub span: Span,
    bytes: &'a [u8],
    args: usize,
}

impl<'a> Instance<'a> {
    pub fn is_complex(&self) -> bool {
        self.type_name.is_empty()
    }

    /// The instance's parameter list (for a complex instance, the list of its partial
    /// instances).
    pub fn args(&self) -> Result<List<'a>, SyntaxError> {
        List::at(self.bytes, self.args)
    }

    /// The whole file's bytes (offsets in values and spans are into them).
    pub fn bytes(&self) -> &'a [u8] {
        self.bytes
    }

    /// Offset of the parameter list's `(`.
    pub fn args_offset(&self) -> usize {
        self.args
    }

    /// The span of `#id=TYPE`, for messages that point at the instance as a whole.
    pub fn head_span(&self) -> Span {
        Span::new(self.span.start, self.args)
    }
}

impl StepFile {
    /// Indexes `bytes` (a whole file).
    pub fn parse(bytes: impl AsRef<[u8]> + Send + Sync + 'static) -> Result<StepFile, Box<Diagnostic>> {
        Self::index(bytes).map_err(|(_, d)| d)
    }

    /// Indexes `bytes` (a whole file), giving them back with the diagnostic when they are not
    /// STEP, so that the caller can show where.
    pub fn index<B: AsRef<[u8]> + Send + Sync + 'static>(bytes: B) -> Result<StepFile, (B, Box<Diagnostic>)> {
        match Indexer::run(bytes.as_ref()) {
            Ok(indexed) => Ok(StepFile {
                bytes: Box::new(bytes),
                schema: indexed.schema,
                schema_span: indexed.schema_span,
                table: indexed.table,
                types: indexed.types,
                layout: indexed.layout,
                line_starts: OnceLock::new(),
            }),
            Err(d) => Err((bytes, Box::new(d))),
        }
    }

    pub fn bytes(&self) -> &[u8] {
        (*self.bytes).as_ref()
    }

    /// The first name of FILE_SCHEMA, as written (`IFC4`, `IFC2X3`, `IFC4X3_ADD2`).
    pub fn schema(&self) -> &str {
        &self.schema
    }

    pub fn schema_span(&self) -> Span {
        self.schema_span
    }

    pub fn layout(&self) -> Layout {
        self.layout
    }

    /// The largest entity id of the DATA section(s) (0 for none): new instances are numbered
    /// after it.
    pub fn max_id(&self) -> u32 {
        self.table.max_id()
    }

    /// Number of instances in the DATA section(s).
    pub fn len(&self) -> usize {
        self.table.len()
    }

    pub fn is_empty(&self) -> bool {
        self.table.len() == 0
    }

    pub fn get(&self, id: u32) -> Option<Instance<'_>> {
        self.table.get(id).map(|slot| self.instance(id, slot))
    }

    fn instance(&self, id: u32, s: Slot) -> Instance<'_> {
        let start = s.start as usize;
        Instance {
            id,
            type_name: if s.ty == COMPLEX {
                ""
            } else {
                &self.types[s.ty as usize]
            },
            span: Span::new(start, start + s.len as usize + 1),
            bytes: self.bytes(),
            args: start + s.args as usize,
        }
    }

    /// Every instance whose type is one of `names` (upper case), in id order.
    pub fn instances_of<'s>(&'s self, names: &[&str]) -> impl Iterator<Item = Instance<'s>> + 's {
        let wanted: Vec<bool> = self.types.iter().map(|t| names.contains(&t.as_str())).collect();
        self.table
            .iter_where(move |s| s.ty != COMPLEX && wanted[s.ty as usize])
            .map(|(id, s)| self.instance(id, s))
    }

    /// The complex instances, in id order.
    pub fn complex_instances(&self) -> impl Iterator<Item = Instance<'_>> + '_ {
        self.table
            .iter_where(|s| s.ty == COMPLEX)
            .map(|(id, s)| self.instance(id, s))
    }

    /// The 1-based line of a byte offset. The line table is built on first use, so files
    /// read without any message never pay for it.
    pub fn line_of(&self, offset: usize) -> usize {
        let starts = self.line_starts.get_or_init(|| {
            std::iter::once(0)
                .chain(memchr::memchr_iter(b'\n', self.bytes()).map(|i| i as u32 + 1))
                .collect()
        });
        starts.partition_point(|&s| s as usize <= offset)
    }
}

/// What [`Indexer::header`] found.
struct Header {
    schema: String,
    schema_span: Span,
    file_name: Option<Span>,
    file_schema: Span,
    /// The offset after the header's `ENDSEC;`.
    end: usize,
}

/// Builds the index in one pass.
struct Indexer<'a> {
    bytes: &'a [u8],
    table: Table,
    types: Vec<String>,
    type_ids: TypeNames,
}

struct Indexed {
    schema: String,
    schema_span: Span,
    table: Table,
    types: Vec<String>,
    layout: Layout,
}

fn scan_error(e: ScanError, bytes_len: usize) -> Diagnostic {
    let truncated = matches!(
        e.kind,
        ScanErrorKind::UnterminatedEntity
            | ScanErrorKind::UnterminatedString
            | ScanErrorKind::UnterminatedComment
    );
    let d = Diagnostic::error(
        codes::TRUNCATED,
        Span::new(e.offset, (e.offset + 1).min(bytes_len)),
        e.kind.describe(),
    );
    if truncated {
        d.with_hint(
            "the file ends before this is closed: it was probably cut off while being written or copied; \
             export it again",
        )
    } else {
        d
    }
}

impl<'a> Indexer<'a> {
    fn run(bytes: &'a [u8]) -> Result<Indexed, Diagnostic> {
        if bytes.len() > u32::MAX as usize {
            return Err(Diagnostic::error(
                codes::NOT_STEP,
                Span::at(0),
                "files over 4 GiB are not supported",
            ));
        }
        let mut ix = Indexer {
            bytes,
            table: Table::Dense {
                slots: Vec::with_capacity(bytes.len() / 64),
                count: 0,
            },
            types: Vec::new(),
            type_ids: TypeNames::default(),
        };
        // A UTF-8 byte-order mark, which some exporters write, is not part of the text.
        let start = if bytes.starts_with(UTF8_BOM) {
            UTF8_BOM.len()
        } else {
            0
        };
        let mut pos = ix.trivia(start)?;
        if !bytes[pos..].starts_with(b"ISO-10303-21") {
            let end = (pos + 1).min(bytes.len());
            return Err(Diagnostic::error(
                codes::NOT_STEP,
                Span::new(pos.min(end), end),
                "this is not a STEP (ISO 10303-21) file: it does not start with `ISO-10303-21;`",
            )
            .with_hint("IFC models must be exported as .ifc (STEP text); .ifcXML, .ifcZIP and other formats are not read"));
        }
        pos = ix.expect_semicolon(pos + "ISO-10303-21".len())?;
        let header = ix.header(pos)?;
        pos = header.end;
        let mut data_end = None;
        loop {
            pos = ix.trivia(pos)?;
            if lex::at_keyword(bytes, pos, b"DATA") {
                let section = lex::instance_end(bytes, pos, pos).map_err(|e| scan_error(e, bytes.len()))?;
                let (endsec, after) = ix.data(section + 1)?;
                data_end = Some(endsec);
                pos = after;
            } else if bytes[pos..].starts_with(b"END-ISO-10303-21") {
                break;
            } else if pos >= bytes.len() {
                return Err(Diagnostic::error(
                    codes::TRUNCATED,
                    Span::at(bytes.len()),
                    "the file ends without `END-ISO-10303-21;`",
                )
                .with_hint("the file was probably cut off while being written or copied; export it again"));
            } else {
                return Err(ix.unexpected(pos, "expected `DATA;` or `END-ISO-10303-21;`"));
            }
        }
        ix.table.finish()?;
        Ok(Indexed {
            schema: header.schema,
            schema_span: header.schema_span,
            table: ix.table,
            types: ix.types,
            layout: Layout {
                file_name: header.file_name,
                file_schema: header.file_schema,
                data_end,
            },
        })
    }

    fn trivia(&self, pos: usize) -> Result<usize, Diagnostic> {
        lex::skip_trivia(self.bytes, pos).map_err(|e| scan_error(e, self.bytes.len()))
    }

    fn unexpected(&self, pos: usize, message: &str) -> Diagnostic {
        let end = lex::keyword_end(self.bytes, pos)
            .max(pos + 1)
            .min(self.bytes.len());
        if end == self.bytes.len() {
            // What is there runs to the end of the file: it was cut off, not miswritten.
            return Diagnostic::error(
                codes::TRUNCATED,
                Span::new(pos.min(end), end),
                "the file ends here, unfinished",
            )
            .with_hint("the file was probably cut off while being written or copied; export it again");
        }
        Diagnostic::error(codes::SYNTAX, Span::new(pos.min(end), end), message)
    }

    fn expect_semicolon(&self, pos: usize) -> Result<usize, Diagnostic> {
        let pos = self.trivia(pos)?;
        if self.bytes.get(pos) == Some(&b';') {
            Ok(pos + 1)
        } else {
            Err(self.unexpected(pos, "expected `;`"))
        }
    }

    /// The HEADER section.
    fn header(&self, pos: usize) -> Result<Header, Diagnostic> {
        let bytes = self.bytes;
        let mut pos = self.trivia(pos)?;
        if !lex::at_keyword(bytes, pos, b"HEADER") {
            return Err(self.unexpected(pos, "expected `HEADER;`"));
        }
        pos = self.expect_semicolon(pos + 6)?;
        let mut schema = None;
        let mut file_name = None;
        loop {
            pos = self.trivia(pos)?;
            if pos >= bytes.len() {
                return Err(Diagnostic::error(
                    codes::TRUNCATED,
                    Span::at(bytes.len()),
                    "the file ends inside its HEADER section",
                ));
            }
            if lex::at_keyword(bytes, pos, b"ENDSEC") {
                pos = self.expect_semicolon(pos + 6)?;
                break;
            }
            let name_end = lex::keyword_end(bytes, pos);
            if name_end == pos {
                return Err(self.unexpected(pos, "expected a header entity such as FILE_SCHEMA(…);"));
            }
            let end = lex::instance_end(bytes, pos, name_end).map_err(|e| scan_error(e, bytes.len()))?;
            if bytes[pos..name_end].eq_ignore_ascii_case(b"FILE_SCHEMA") {
                let (name, span) = self.file_schema(pos, name_end)?;
                schema = Some((name, span, Span::new(pos, end + 1)));
            } else if bytes[pos..name_end].eq_ignore_ascii_case(b"FILE_NAME") {
                file_name = Some(Span::new(pos, end + 1));
            }
            pos = end + 1;
        }
        let (name, span, file_schema) = schema.ok_or_else(|| {
            Diagnostic::error(
                codes::UNKNOWN_SCHEMA,
                Span::new(0, 12),
                "the header has no FILE_SCHEMA",
            )
            .with_hint("an IFC file names its schema in the header, e.g. FILE_SCHEMA(('IFC4'));")
        })?;
        Ok(Header {
            schema: name,
            schema_span: span,
            file_name,
            file_schema,
            end: pos,
        })
    }

    /// `FILE_SCHEMA(('IFC4'))`: the first schema name.
    fn file_schema(&self, start: usize, name_end: usize) -> Result<(String, Span), Diagnostic> {
        let open = self.trivia(name_end)?;
        let syntax = |e: SyntaxError| Diagnostic::error(codes::SYNTAX, e.span, e.message);
        if self.bytes.get(open) != Some(&b'(') {
            return Err(self.unexpected(open, "expected `(` after FILE_SCHEMA"));
        }
        let args = List::at(self.bytes, open).map_err(syntax)?;
        let first = args.iter().next().transpose().map_err(syntax)?;
        if let Some((Value::List(names), _)) = first {
            if let Some((Value::String(s), span)) = names.iter().next().transpose().map_err(syntax)? {
                return Ok((s.decode(), span));
            }
        }
        Err(Diagnostic::error(
            codes::UNKNOWN_SCHEMA,
            Span::new(start, args.span().end),
            "FILE_SCHEMA names no schema",
        )
        .with_hint("write the schema as FILE_SCHEMA(('IFC4'));"))
    }

    /// One DATA section from `pos` (after `DATA;`); returns the offsets of its `ENDSEC` and
    /// after its `ENDSEC;`.
    fn data(&mut self, mut pos: usize) -> Result<(usize, usize), Diagnostic> {
        let bytes = self.bytes;
        loop {
            pos = self.trivia(pos)?;
            match bytes.get(pos) {
                Some(b'#') => pos = self.instance(pos)? + 1,
                Some(_) if lex::at_keyword(bytes, pos, b"ENDSEC") => {
                    return Ok((pos, self.expect_semicolon(pos + 6)?))
                }
                Some(_) => {
                    return Err(self.unexpected(pos, "expected an entity instance `#id = …;` or `ENDSEC;`"))
                }
                None => {
                    return Err(Diagnostic::error(
                        codes::TRUNCATED,
                        Span::at(bytes.len()),
                        "the file ends inside its DATA section, without `ENDSEC;`",
                    )
                    .with_hint(
                        "the file was probably cut off while being written or copied; export it again",
                    ))
                }
            }
        }
    }

    /// Indexes the instance at `start` (its `#`); returns the offset of its `;`.
    fn instance(&mut self, start: usize) -> Result<usize, Diagnostic> {
        let bytes = self.bytes;
        let mut pos = start + 1;
        let mut id: u64 = 0;
        while let Some(d) = bytes.get(pos).filter(|b| b.is_ascii_digit()) {
            id = id * 10 + u64::from(d - b'0');
            if id >= u64::from(u32::MAX) {
                return Err(self.unexpected(start, "entity numbers above 4294967294 are not supported"));
            }
            pos += 1;
        }
        if pos == start + 1 {
            return Err(self.unexpected(start, "expected an entity number after `#`"));
        }
        pos = self.trivia(pos)?;
        if bytes.get(pos) != Some(&b'=') {
            return Err(self.unexpected(pos, "expected `=` after the entity number"));
        }
        pos = self.trivia(pos + 1)?;
        let (ty, args) = if bytes.get(pos) == Some(&b'(') {
            (COMPLEX, pos)
        } else if let Some(known) = self.known_type(pos) {
            known
        } else {
            let name_end = lex::keyword_end(bytes, pos);
            if name_end == pos {
                return Err(self.unexpected(pos, "expected an entity name such as IFCWALL"));
            }
            let open = self.trivia(name_end)?;
            if bytes.get(open) != Some(&b'(') {
                return Err(self.unexpected(open, "expected `(` after the entity name"));
            }
            (self.type_id(&bytes[pos..name_end], pos)?, open)
        };
        let end = lex::instance_end(bytes, start, args).map_err(|e| scan_error(e, bytes.len()))?;
        let Ok(args) = u16::try_from(args - start) else {
            return Err(self.unexpected(start, "this entity's name is too long"));
        };
        self.table.push(
            id as u32,
            Slot {
                start: start as u32,
                len: (end - start) as u32,
                ty,
                args,
            },
        );
        Ok(end)
    }

    /// A type name seen before and directly followed by `(` (the usual case): its id and the
    /// offset of the `(`, without checking the name byte by byte, as the map only holds names
    /// that were checked when first seen.
    fn known_type(&self, pos: usize) -> Option<(u16, usize)> {
        // Longer names take the general path, and a missing `(` does not send the search on.
        let window = self.bytes.get(pos..(pos + 64).min(self.bytes.len()))?;
        let open = pos + lex::find_any(window, 0, [b'('])?;
        self.type_ids.get(&self.bytes[pos..open]).map(|id| (id, open))
    }

    fn type_id(&mut self, name: &[u8], at: usize) -> Result<u16, Diagnostic> {
        if let Some(id) = self.type_ids.get(name) {
            return Ok(id);
        }
        let id = u16::try_from(self.types.len())
            .ok()
            .filter(|&id| id < COMPLEX)
            .ok_or_else(|| {
                self.unexpected(
                    at,
                    "more than 65534 different entity types: this is not an IFC file",
                )
            })?;
        self.types
            .push(String::from_utf8_lossy(name).to_ascii_uppercase());
        self.type_ids.insert(name);
        Ok(id)
    }
}

/// Type ids by their name as written, for the index: open addressing on a hash of the name's
/// length and its first and last eight bytes, a candidate compared eight bytes at a time. (A
/// general hash map hashes every byte and calls memcmp, for every instance of the file.)
#[derive(Default)]
struct TypeNames {
    /// The id + 1 of the name in each slot, 0 for none; a power of two long.
    slots: Vec<u16>,
    /// The names as written, by id.
    names: Vec<Box<[u8]>>,
}

impl TypeNames {
    fn get(&self, name: &[u8]) -> Option<u16> {
        let mask = self.slots.len().checked_sub(1)?;
        let mut at = Self::hash(name) & mask;
        loop {
            let id = self.slots[at].checked_sub(1)?;
            if same_bytes(&self.names[usize::from(id)], name) {
                return Some(id);
            }
            at = (at + 1) & mask;
        }
    }

    /// Adds `name` (not there yet) with the next id.
    fn insert(&mut self, name: &[u8]) {
        self.names.push(name.into());
        if self.names.len() * 2 > self.slots.len() {
            self.slots = vec![0; (self.slots.len() * 2).max(64)];
            for i in 0..self.names.len() {
                self.place(i);
            }
        } else {
            self.place(self.names.len() - 1);
        }
    }

    fn place(&mut self, id: usize) {
        let mask = self.slots.len() - 1;
        let mut at = Self::hash(&self.names[id]) & mask;
        while self.slots[at] != 0 {
            at = (at + 1) & mask;
        }
        self.slots[at] = id as u16 + 1;
    }

    fn hash(name: &[u8]) -> usize {
        let (first, last) = end_words(name);
        let mixed = (first ^ last.rotate_left(29) ^ name.len() as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15);
        (mixed >> 32) as usize
    }
}

/// The first and the last eight bytes of `bytes` as words (one zero-padded word, twice, for
/// fewer than eight).
fn end_words(bytes: &[u8]) -> (u64, u64) {
    match bytes.len() {
        0..8 => {
            let word = bytes.iter().rev().fold(0, |word, &b| word << 8 | u64::from(b));
            (word, word)
        }
        n => (word_at(bytes, 0), word_at(bytes, n - 8)),
    }
}

fn word_at(bytes: &[u8], at: usize) -> u64 {
    u64::from_le_bytes(bytes[at..at + 8].try_into().expect("8 bytes"))
}

/// `a == b`, eight bytes at a time and without a call, for short names.
fn same_bytes(a: &[u8], b: &[u8]) -> bool {
    let n = a.len();
    if n != b.len() {
        return false;
    }
    if n < 8 {
        return end_words(a) == end_words(b);
    }
    let mut at = 0;
    while at + 8 < n {
        if word_at(a, at) != word_at(b, at) {
            return false;
        }
        at += 8;
    }
    word_at(a, n - 8) == word_at(b, n - 8)
}

/// A hash map with [`FxHasher`].
pub type FxHashMap<K, V> = HashMap<K, V, BuildHasherDefault<FxHasher>>;

/// The multiplicative hash of rustc (FxHash), for type names and entity ids: they are short
/// and trusted enough, and the default SipHash would cost more than the rest of indexing an
/// instance or of looking up a relationship.
#[derive(Default)]
pub struct FxHasher(u64);

impl Hasher for FxHasher {
    fn write(&mut self, bytes: &[u8]) {
        let mut words = bytes.chunks_exact(8);
        for word in &mut words {
            self.add(u64::from_le_bytes(word.try_into().expect("8 bytes")));
        }
        // The last few bytes one by one: a copy of a variable length would be a memcpy call.
        let rest = words.remainder();
        if !rest.is_empty() {
            self.add(rest.iter().fold(0, |word, &b| word << 8 | u64::from(b)));
        }
    }

    fn write_u32(&mut self, n: u32) {
        self.add(u64::from(n));
    }

    fn write_u64(&mut self, n: u64) {
        self.add(n);
    }

    fn write_usize(&mut self, n: usize) {
        self.add(n as u64);
    }

    fn finish(&self) -> u64 {
        self.0
    }
}

impl FxHasher {
    fn add(&mut self, word: u64) {
        self.0 = (self.0.rotate_left(5) ^ word).wrapping_mul(0x517c_c1b7_2722_0a95);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(data: &str) -> String {
        format!("ISO-10303-21;\nHEADER;\nFILE_SCHEMA(('IFC4'));\nENDSEC;\nDATA;\n{data}\nENDSEC;\nEND-ISO-10303-21;\n")
    }

    #[test]
    fn indexes_instances_with_gaps_and_forward_references() {
        let step = StepFile::parse(
            file("#10=IFCA(#2,'x;y');\n/* c */ #2 = ifcb ( ) ;\n#5=(IFCC()IFCD());").into_bytes(),
        )
        .unwrap();
        assert_eq!(step.schema(), "IFC4");
        assert_eq!(step.len(), 3);
        let a = step.get(10).unwrap();
        assert_eq!(a.type_name, "IFCA");
        assert_eq!(a.args().unwrap().len(), 2);
        assert_eq!(step.get(2).unwrap().type_name, "IFCB");
        assert!(step.get(5).unwrap().is_complex());
        assert!(step.get(3).is_none());
        assert_eq!(
            step.instances_of(&["IFCA", "IFCB"])
                .map(|i| i.id)
                .collect::<Vec<_>>(),
            vec![2, 10]
        );
        assert_eq!(step.line_of(a.span.start), 6);
        assert_eq!(step.max_id(), 10);
        let text = step.bytes();
        let layout = step.layout();
        assert_eq!(layout.file_name, None);
        assert_eq!(
            &text[layout.file_schema.start..layout.file_schema.end],
            b"FILE_SCHEMA(('IFC4'));"
        );
        assert!(text[layout.data_end.unwrap()..].starts_with(b"ENDSEC;\nEND-ISO"));
    }

    proptest::proptest! {
        /// Names that share lengths, first and last bytes (a small alphabet) are told apart,
        /// and only names inserted are found.
        #[test]
        fn type_names_find_exactly_the_names_inserted(
            names in proptest::collection::hash_set("[AB_]{0,20}", 0..200),
            probes in proptest::collection::vec("[AB_]{0,20}", 0..50),
        ) {
            let mut table = TypeNames::default();
            let mut ids = HashMap::new();
            for (id, name) in names.iter().enumerate() {
                table.insert(name.as_bytes());
                ids.insert(name.as_bytes(), id as u16);
            }
            for name in names.iter().chain(&probes) {
                proptest::prop_assert_eq!(table.get(name.as_bytes()), ids.get(name.as_bytes()).copied());
            }
        }
    }

    #[test]
    fn sparse_ids_use_binary_search() {
        let step = StepFile::parse(file("#1=IFCA();#4000000000=IFCB();").into_bytes()).unwrap();
        assert_eq!(step.get(4_000_000_000).unwrap().type_name, "IFCB");
        assert_eq!(step.max_id(), 4_000_000_000);
        assert!(step.get(2).is_none());
    }

    #[test]
    fn broken_files_are_errors() {
        let code = |text: &str| StepFile::parse(text.as_bytes().to_vec()).err().map(|d| d.code);
        assert_eq!(code("PK\u{3}\u{4}zipped"), Some(codes::NOT_STEP));
        assert_eq!(code(""), Some(codes::NOT_STEP));
        let full = file("#1=IFCA('abc');");
        assert_eq!(code(&full[..full.len() - 25]), Some(codes::TRUNCATED));
        assert_eq!(code(&full[..full.find("abc").unwrap()]), Some(codes::TRUNCATED));
        assert_eq!(code(&file("#1=IFCA();#1=IFCB();")), Some(codes::SYNTAX));
        assert_eq!(code(&file("#1 IFCA();")), Some(codes::SYNTAX));
        assert_eq!(
            code(&full.replace("FILE_SCHEMA(('IFC4'));", "")),
            Some(codes::UNKNOWN_SCHEMA)
        );
    }
}
