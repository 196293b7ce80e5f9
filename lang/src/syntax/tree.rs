//! The syntax tree. Every node carries its byte span; names keep their text so that later
//! tools (hover, completion, go-to-definition) can work from the tree alone. The tree is
//! untyped: `head_joint = "x"` parses, and the checker says why it is wrong.

use super::lexer::Comment;
use super::number::Rational;
use crate::diagnostic::Span;

#[derive(Debug, Clone, PartialEq)]
pub struct File {
    pub header: Option<Header>,
    pub items: Vec<Item>,
    /// Every comment of the file, in order, for the formatter.
    pub comments: Vec<Comment>,
    pub span: Span,
}

/// `asmrep 1`: the language version, and a sign to editors that this is not assembly code.
#[derive(Debug, Clone, PartialEq)]
pub struct Header {
    pub span: Span,
    pub version: Option<NumberLit>,
}

/// Entries are boxed: the parser moves items through many combinator layers, and a small
/// item keeps those moves cheap.
#[derive(Debug, Clone, PartialEq)]
pub enum Item {
    Use(Use),
    Entry(Box<Entry>),
    /// A line the parser could not read (already reported). A `{ … }` block on it is kept so
    /// that the lines inside are still checked for syntax, and the block's `}` is not stray.
    Error {
        span: Span,
        body: Option<Body>,
    },
}

impl Item {
    pub fn span(&self) -> Span {
        match self {
            Item::Use(u) => u.span,
            Item::Entry(e) => e.span,
            Item::Error { span, .. } => *span,
        }
    }
}

/// `use std::formats::NF`, `use std::bonds` or `use "walls/common.asm"`.
#[derive(Debug, Clone, PartialEq)]
pub struct Use {
    pub span: Span,
    pub target: UseTarget,
}

#[derive(Debug, Clone, PartialEq)]
pub enum UseTarget {
    Path(Path),
    File(StrLit),
}

/// One line's fact, or a section: `key = value`, `key { … }`, `kind name { … }`,
/// `kind name = preset with { … }`. Which keys exist is the checker's business.
#[derive(Debug, Clone, PartialEq)]
pub struct Entry {
    pub span: Span,
    pub key: Ident,
    /// The definition name in `pattern half_running { … }`.
    pub name: Option<Ident>,
    /// The `=`; `None` when it is missing (reported, with a fix).
    pub eq: Option<Span>,
    pub value: Option<Value>,
    pub body: Option<Body>,
}

#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    pub span: Span,
    pub open: Span,
    pub items: Vec<Item>,
    /// The closing `}`; `None` when the file ends first (reported, with a fix).
    pub close: Option<Span>,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Ident {
    pub span: Span,
    pub text: String,
}

/// `std::formats::NF`: one or more names joined by `::`.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Path {
    pub span: Span,
    pub segments: Vec<Ident>,
}

impl Path {
    pub fn to_text(&self) -> String {
        let names: Vec<&str> = self.segments.iter().map(|s| s.text.as_str()).collect();
        names.join("::")
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct Value {
    pub span: Span,
    pub kind: ValueKind,
}

#[derive(Debug, Clone, PartialEq)]
pub enum ValueKind {
    /// `12 mm`, `1/2`, `10` (a missing unit is the checker's to report).
    Quantity {
        number: NumberLit,
        unit: Option<Ident>,
    },
    Text(StrLit),
    /// A name: an enum value (`running`) or a definition (`NF`, `std::bonds::running`).
    Path(Path),
    /// `l x w x h`.
    Size(Vec<Value>),
    /// `min .. max`.
    Range(Box<Value>, Box<Value>),
    /// `std::bonds::running with { head_joint = 12 mm }`.
    Preset {
        base: Path,
        overrides: Body,
    },
    /// A value the parser could not read (already reported).
    Error,
}

#[derive(Debug, Clone, PartialEq)]
pub struct NumberLit {
    pub span: Span,
    /// As written, for the formatter.
    pub text: String,
    /// `None` when the literal does not fit (`1/0`, 40 digits).
    pub value: Option<Rational>,
}

#[derive(Debug, Clone, PartialEq, Eq)]
pub struct StrLit {
    pub span: Span,
    /// The text with escapes resolved.
    pub value: String,
}

impl Body {
    /// The entries of the body, skipping lines that did not parse.
    pub fn entries(&self) -> impl Iterator<Item = &Entry> {
        self.items.iter().filter_map(|item| match item {
            Item::Entry(e) => Some(&**e),
            _ => None,
        })
    }
}

impl File {
    pub fn entries(&self) -> impl Iterator<Item = &Entry> {
        self.items.iter().filter_map(|item| match item {
            Item::Entry(e) => Some(&**e),
            _ => None,
        })
    }

    pub fn uses(&self) -> impl Iterator<Item = &Use> {
        self.items.iter().filter_map(|item| match item {
            Item::Use(u) => Some(u),
            _ => None,
        })
    }
}
