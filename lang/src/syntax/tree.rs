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

/// The system of units a rule file is written in, which its drawings are dimensioned in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum UnitSystem {
    /// Millimetres, centimetres, metres.
    #[default]
    Metric,
    /// Inches and feet (US customary).
    Imperial,
}

impl UnitSystem {
    pub const ALL: [UnitSystem; 2] = [UnitSystem::Metric, UnitSystem::Imperial];

    /// The name on the command line and in benchmark cases (`--units imperial`).
    pub fn name(self) -> &'static str {
        match self {
            UnitSystem::Metric => "metric",
            UnitSystem::Imperial => "imperial",
        }
    }

    /// The system of a unit of length (`in` → imperial); `None` for a word that is not one.
    pub fn of_unit(unit: &str) -> Option<UnitSystem> {
        match unit {
            "mm" | "cm" | "m" => Some(UnitSystem::Metric),
            "in" | "ft" => Some(UnitSystem::Imperial),
            _ => None,
        }
    }

    /// `choice` as a user gives it: a system's name, or `auto` for `own`, the rule file's.
    pub fn choose(choice: &str, own: UnitSystem) -> Result<UnitSystem, String> {
        if choice == "auto" {
            return Ok(own);
        }
        UnitSystem::ALL
            .into_iter()
            .find(|u| u.name() == choice)
            .ok_or_else(|| {
                let names = UnitSystem::ALL.map(UnitSystem::name).join(", ");
                format!("unknown units `{choice}`: expected one of auto, {names}")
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

    /// The system most of the file's lengths are written in (`7-5/8 in`: imperial); metric on
    /// a tie, and for a file that writes no length (its sizes come from named formats).
    pub fn unit_system(&self) -> UnitSystem {
        let (mut metric, mut imperial) = (0usize, 0usize);
        let mut count = |system| match system {
            UnitSystem::Metric => metric += 1,
            UnitSystem::Imperial => imperial += 1,
        };
        for entry in self.entries() {
            count_entry_units(entry, &mut count);
        }
        if imperial > metric {
            UnitSystem::Imperial
        } else {
            UnitSystem::Metric
        }
    }

    pub fn uses(&self) -> impl Iterator<Item = &Use> {
        self.items.iter().filter_map(|item| match item {
            Item::Use(u) => Some(u),
            _ => None,
        })
    }
}

fn count_entry_units(entry: &Entry, count: &mut impl FnMut(UnitSystem)) {
    if let Some(value) = &entry.value {
        count_value_units(value, count);
    }
    for entry in entry.body.iter().flat_map(Body::entries) {
        count_entry_units(entry, count);
    }
}

fn count_value_units(value: &Value, count: &mut impl FnMut(UnitSystem)) {
    match &value.kind {
        ValueKind::Quantity { unit: Some(unit), .. } => {
            if let Some(system) = UnitSystem::of_unit(&unit.text) {
                count(system);
            }
        }
        ValueKind::Size(parts) => parts.iter().for_each(|v| count_value_units(v, count)),
        ValueKind::Range(min, max) => {
            count_value_units(min, count);
            count_value_units(max, count);
        }
        ValueKind::Preset { overrides, .. } => {
            for entry in overrides.entries() {
                count_entry_units(entry, count);
            }
        }
        ValueKind::Quantity { unit: None, .. }
        | ValueKind::Text(_)
        | ValueKind::Path(_)
        | ValueKind::Error => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn system(text: &str) -> UnitSystem {
        crate::syntax::parse(text).0.unit_system()
    }

    #[test]
    fn a_file_is_in_the_system_most_of_its_lengths_are_written_in() {
        let inches = "asmrep 1\nblock { size = 7-5/8 in x 3-5/8 in x 2-1/4 in }\n\
                      pattern { head_joint = 3/8 in\n bed_joint = 10 mm }\n";
        assert_eq!(system(inches), UnitSystem::Imperial);
        let cm = "asmrep 1\nblock { size = 24 cm x 11.5 cm x 7.1 cm }\npattern { offset = 1/3 }\n";
        assert_eq!(system(cm), UnitSystem::Metric);
        let preset = "asmrep 1\npattern = std::bonds::running with { head_joint = 3/8 in }\n";
        assert_eq!(system(preset), UnitSystem::Imperial, "overrides count");
        let tie = "asmrep 1\npattern { head_joint = 3/8 in\n bed_joint = 10 mm }\n";
        assert_eq!(system(tie), UnitSystem::Metric);
        let none = "asmrep 1\nblock { unit = US_modular }\n";
        assert_eq!(system(none), UnitSystem::Metric, "no length written");
    }

    #[test]
    fn units_are_chosen_by_name_or_automatically() {
        for units in UnitSystem::ALL {
            assert_eq!(UnitSystem::choose(units.name(), UnitSystem::Metric), Ok(units));
        }
        assert_eq!(
            UnitSystem::choose("auto", UnitSystem::Imperial),
            Ok(UnitSystem::Imperial)
        );
        let err = UnitSystem::choose("inches", UnitSystem::Metric).unwrap_err();
        assert!(err.contains("auto, metric, imperial"), "{err}");
    }
}
