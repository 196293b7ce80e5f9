//! What an editor asks of an analysed file, answered from the tree, the symbols and the
//! lowered rules: the sections around an offset, the symbol under the cursor, the values in
//! effect (defaults and presets resolved) and the ones not written, the comments that document
//! a definition. Pure functions; the language server turns the answers into LSP types.

use super::schema::{self, EnumSpec, EnumValue, FieldSpec, FieldType, SectionKind};
use super::{unit_mm, Analysis, Definition, Reference};
use crate::asmrep::{self, AsmRep};
use crate::diagnostic::Span;
use crate::stdlib::StdModule;
use crate::syntax::format::{enum_text, length, quote, ratio};
use crate::syntax::number::Rational;
use crate::syntax::tree::{Body, Entry, File, Ident, Item, StrLit, UseTarget, Value, ValueKind};
use std::fmt;

/// One `{ … }` around an offset.
pub struct Frame<'t> {
    /// The section the body belongs to; `None` on a line that did not parse.
    pub kind: Option<SectionKind>,
    pub body: &'t Body,
}

/// An entry with the section it is in (`None` at the top level) and whether it belongs to the
/// rules (an unnamed top-level section) rather than to a named definition.
pub struct Placed<'t> {
    pub entry: &'t Entry,
    pub section: Option<SectionKind>,
    pub in_rules: bool,
}

/// The bodies of an item: a section's `{ … }` and a preset's `with { … }`.
fn bodies(item: &Item) -> Vec<(Option<SectionKind>, &Body)> {
    match item {
        Item::Entry(entry) => {
            let kind = SectionKind::from_name(&entry.key.text);
            let mut found: Vec<_> = entry.body.iter().map(|b| (kind, b)).collect();
            if let Some(Value {
                kind: ValueKind::Preset { overrides, .. },
                ..
            }) = &entry.value
            {
                found.push((kind, overrides));
            }
            found
        }
        Item::Error { body: Some(body), .. } => vec![(None, body)],
        _ => Vec::new(),
    }
}

/// Whether `offset` is between a body's braces.
fn inside(body: &Body, offset: usize) -> bool {
    offset > body.open.start && offset <= body.close.map_or(body.span.end, |c| c.start)
}

fn touches(span: Span, offset: usize) -> bool {
    span.start <= offset && offset <= span.end
}

/// Whether an entry is (part of) the rules: an unnamed top-level section, or inside one.
fn in_rules(entry: &Entry, section: Option<SectionKind>, parent_in_rules: bool) -> bool {
    parent_in_rules || (section.is_none() && entry.name.is_none())
}

/// The bodies enclosing `offset`, outermost first.
pub fn frames_at(tree: &File, offset: usize) -> Vec<Frame<'_>> {
    let mut frames = Vec::new();
    let mut items = &tree.items;
    'descend: loop {
        for item in items {
            for (kind, body) in bodies(item) {
                if inside(body, offset) {
                    frames.push(Frame { kind, body });
                    items = &body.items;
                    continue 'descend;
                }
            }
        }
        return frames;
    }
}

/// Every entry of the file, depth first in text order.
pub fn placed_entries(tree: &File) -> Vec<Placed<'_>> {
    fn walk<'t>(items: &'t [Item], section: Option<SectionKind>, parent: bool, out: &mut Vec<Placed<'t>>) {
        for item in items {
            let item_in_rules = match item {
                Item::Entry(entry) => in_rules(entry, section, parent),
                _ => false,
            };
            if let Item::Entry(entry) = item {
                out.push(Placed {
                    entry,
                    section,
                    in_rules: item_in_rules,
                });
            }
            for (kind, body) in bodies(item) {
                walk(&body.items, kind, item_in_rules, out);
            }
        }
    }
    let mut out = Vec::new();
    walk(&tree.items, None, false, &mut out);
    out
}

/// The entries whose text touches `offset`, outermost first: only the bodies around it are
/// visited, so a query at the cursor does not walk the whole file.
pub fn entries_at(tree: &File, offset: usize) -> Vec<Placed<'_>> {
    let mut chain = Vec::new();
    let (mut items, mut section, mut parent) = (&tree.items, None, false);
    'descend: loop {
        for item in items {
            let item_in_rules = match item {
                Item::Entry(entry) => in_rules(entry, section, parent),
                _ => false,
            };
            if let Item::Entry(entry) = item {
                if touches(entry.span, offset) {
                    chain.push(Placed {
                        entry,
                        section,
                        in_rules: item_in_rules,
                    });
                }
            }
            for (kind, body) in bodies(item) {
                if touches(body.span, offset) {
                    (items, section, parent) = (&body.items, kind, item_in_rules);
                    continue 'descend;
                }
            }
        }
        return chain;
    }
}

/// What the cursor is on.
pub enum Symbol<'a> {
    Field(Span, &'static FieldSpec),
    EnumValue(Span, &'static EnumValue),
    Reference(&'a Reference),
    Definition(&'a Definition),
    /// The section keyword of an entry (`pattern`, `edge`).
    Section(Span, SectionKind),
    /// `use "common.asm"`.
    Import(&'a StrLit),
    /// `std::formats` in a path.
    StdModule(Span, &'static StdModule),
    /// A quantity (`7-5/8 in`) or its unit.
    Quantity(&'a Value),
}

/// The innermost symbol at `offset` (a cursor just after a word is still on it).
pub fn symbol_at(analysis: &Analysis, offset: usize) -> Option<Symbol<'_>> {
    let symbols = &analysis.symbols;
    let hit = |span: Span| touches(span, offset);
    if let Some(r) = symbols.references.iter().find(|r| hit(r.span)) {
        return Some(Symbol::Reference(r));
    }
    if let Some(d) = symbols.definitions.iter().find(|d| hit(d.span)) {
        return Some(Symbol::Definition(d));
    }
    if let Some((span, field)) = symbols.fields.iter().find(|(s, _)| hit(*s)) {
        return Some(Symbol::Field(*span, field));
    }
    if let Some((span, value)) = symbols.values.iter().find(|(s, _)| hit(*s)) {
        return Some(Symbol::EnumValue(*span, value));
    }
    for u in analysis.tree.uses() {
        match &u.target {
            UseTarget::File(path) if hit(path.span) => return Some(Symbol::Import(path)),
            UseTarget::Path(path) => {
                if let Some(symbol) = std_module_in(&path.segments, offset) {
                    return Some(symbol);
                }
            }
            _ => {}
        }
    }
    for placed in entries_at(&analysis.tree, offset) {
        let entry = placed.entry;
        if hit(entry.key.span) {
            if let Some(kind) = SectionKind::from_name(&entry.key.text) {
                return Some(Symbol::Section(entry.key.span, kind));
            }
        }
        if let Some(symbol) = entry.value.as_ref().and_then(|v| value_symbol(v, offset)) {
            return Some(symbol);
        }
    }
    None
}

fn std_module_in(segments: &[Ident], offset: usize) -> Option<Symbol<'static>> {
    match segments {
        [std, module, ..] if std.text == "std" && touches(module.span, offset) => {
            crate::stdlib::module(&module.text).map(|m| Symbol::StdModule(module.span, m))
        }
        _ => None,
    }
}

fn value_symbol(value: &Value, offset: usize) -> Option<Symbol<'_>> {
    if !touches(value.span, offset) {
        return None;
    }
    match &value.kind {
        ValueKind::Quantity { unit: Some(_), .. } => Some(Symbol::Quantity(value)),
        ValueKind::Size(parts) => parts.iter().find_map(|p| value_symbol(p, offset)),
        ValueKind::Range(min, max) => value_symbol(min, offset).or_else(|| value_symbol(max, offset)),
        ValueKind::Path(path) => std_module_in(&path.segments, offset),
        ValueKind::Preset { base, .. } => std_module_in(&base.segments, offset),
        _ => None,
    }
}

/// A written quantity in exact millimetres (`7-5/8 in` → 193.675), by the checker's units.
pub fn quantity_mm(value: &Value) -> Option<Rational> {
    let ValueKind::Quantity {
        number,
        unit: Some(unit),
    } = &value.kind
    else {
        return None;
    };
    number.value?.checked_mul(unit_mm(&unit.text)?)
}

/// A value of the lowered rules, written as `.asm` writes it (`12.7 mm`, `1/2`, `"clay"`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum InEffect<'r> {
    Length(f64),
    Ratio(f64),
    Count(u32),
    Size([f64; 3]),
    /// `unit`: the format's name, if the size came from one, and the size.
    Format(Option<&'r str>, [f64; 3]),
    Range(f64, f64),
    /// `None` for an optional text not given.
    Text(Option<&'r str>),
    Enum(&'static EnumValue),
}

impl fmt::Display for InEffect<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            InEffect::Length(mm) => f.write_str(&length(mm)),
            InEffect::Ratio(value) => f.write_str(&ratio(value)),
            InEffect::Count(n) => write!(f, "{n}"),
            InEffect::Size(size) | InEffect::Format(None, size) => write_size(f, size),
            InEffect::Format(Some(name), size) => {
                write!(f, "{name}: ")?;
                write_size(f, size)
            }
            InEffect::Range(min, max) => write!(f, "{} .. {}", length(min), length(max)),
            InEffect::Text(Some(text)) => f.write_str(&quote(text)),
            InEffect::Text(None) => f.write_str("none"),
            InEffect::Enum(value) => f.write_str(value.name),
        }
    }
}

fn write_size(f: &mut fmt::Formatter<'_>, [l, w, h]: [f64; 3]) -> fmt::Result {
    write!(f, "{} x {} x {}", length(l), length(w), length(h))
}

/// The table value an AsmRep enum is (their serde names are the table's names).
fn enum_value<T: serde::Serialize>(spec: &'static EnumSpec, value: &T) -> Option<&'static EnumValue> {
    spec.value(&enum_text(value))
}

/// The value `field` has in the lowered rules; `None` for a nested section.
pub fn in_effect<'r>(rep: &'r AsmRep, field: &FieldSpec) -> Option<InEffect<'r>> {
    let (b, p, l, g) = (&rep.block, &rep.pattern, &rep.layout, &rep.layout.gauge);
    let size = [b.length, b.width, b.height];
    Some(match (field.section, field.name) {
        (SectionKind::Block, "unit") => InEffect::Format(b.format.as_deref(), size),
        (SectionKind::Block, "size") => InEffect::Size(size),
        (SectionKind::Block, "material") => InEffect::Text(b.material.as_deref()),
        (SectionKind::Pattern, "bond") => InEffect::Enum(enum_value(&schema::BOND, &p.bond)?),
        (SectionKind::Pattern, "offset") => InEffect::Ratio(p.offset),
        (SectionKind::Pattern, "head_joint") => InEffect::Length(p.head_joint),
        (SectionKind::Pattern, "bed_joint") => InEffect::Length(p.bed_joint),
        (SectionKind::Pattern, "overlap") => InEffect::Length(p.overlap),
        // Not for a one-leaf bond.
        (SectionKind::Pattern, "collar_joint") => InEffect::Length(p.collar_joint?),
        (SectionKind::Layout, "align") => InEffect::Enum(enum_value(&schema::ALIGN, &l.align)?),
        (SectionKind::Layout, "opening") => InEffect::Text(l.opening.as_deref()),
        (SectionKind::Layout, "anchor") => InEffect::Enum(enum_value(&schema::ANCHOR, &l.anchor)?),
        (SectionKind::Layout, "mode") => InEffect::Enum(enum_value(&schema::MODE, &l.mode)?),
        (SectionKind::Layout, "shift") => InEffect::Length(l.shift),
        (SectionKind::Layout, "junction") => InEffect::Enum(enum_value(&schema::JUNCTION, &l.junction)?),
        (SectionKind::Edge, "min_cut") => InEffect::Length(l.edge.min_cut),
        (SectionKind::Edge, "joint_range") => InEffect::Range(l.edge.joint_range.min, l.edge.joint_range.max),
        (SectionKind::Edge, "absorb") => InEffect::Length(l.edge.absorb),
        (SectionKind::Edge, "narrow_pier") => {
            InEffect::Enum(enum_value(&schema::NARROW_PIER, &l.edge.narrow_pier)?)
        }
        (SectionKind::Gauge, "bed_joint_range") => {
            InEffect::Range(g.bed_joint_range.min, g.bed_joint_range.max)
        }
        (SectionKind::Gauge, "levelling") => InEffect::Enum(enum_value(&schema::LEVELLING, &g.levelling)?),
        (SectionKind::Gauge, "levelling_min") => InEffect::Length(g.levelling_min),
        (SectionKind::Gauge, "tolerance") => InEffect::Length(g.tolerance),
        (SectionKind::Gauge, "top") => InEffect::Enum(enum_value(&schema::TOP, &g.top)?),
        (SectionKind::Gauge, "rake") => InEffect::Enum(enum_value(&schema::RAKE, &g.rake)?),
        (SectionKind::Lintel, "courses") => InEffect::Count(rep.lintel.courses),
        (SectionKind::Lintel, "bearing") => InEffect::Length(rep.lintel.bearing),
        (SectionKind::Lintel, "material") => InEffect::Text(rep.lintel.material.as_deref()),
        (SectionKind::Sequence, "strategy") => {
            InEffect::Enum(enum_value(&schema::STRATEGY, &rep.sequence.strategy)?)
        }
        (SectionKind::Sequence, "reach") => InEffect::Length(rep.sequence.reach),
        (SectionKind::Sequence, "lead") => InEffect::Count(rep.sequence.lead),
        _ => return None,
    })
}

/// The courses of the bond `symbol` names, a bond value (`english` in `bond = english`) or a
/// stdlib bond (`std::bonds::english`), one line each (`course 1: headers, shift 1/4, queen
/// closer after the quoin header`); none for a bond whose courses are all stretchers.
pub fn bond_courses(symbol: &Symbol) -> Vec<String> {
    let name = match symbol {
        Symbol::EnumValue(_, value) if schema::BOND.value(value.name) == Some(*value) => value.name,
        Symbol::Reference(r) if r.kind == SectionKind::Pattern && r.file == "std::bonds" => &r.name,
        _ => return Vec::new(),
    };
    super::rules::std_bond_courses(name)
        .iter()
        .enumerate()
        .map(|(i, course)| course_line(i, course))
        .collect()
}

fn course_line(index: usize, course: &asmrep::Course) -> String {
    let lay = match course.lay {
        asmrep::CourseLay::Stretcher => "stretchers",
        asmrep::CourseLay::Header => "headers",
        asmrep::CourseLay::Flemish => "stretchers and headers alternating",
    };
    let closer = match course.closer {
        asmrep::Closer::None => "",
        asmrep::Closer::QueenCloser => ", queen closer after the quoin header",
    };
    format!("course {index}: {lay}, shift {}{closer}", ratio(course.shift))
}

/// What a field written at `key` stands for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum FieldValue<'a> {
    /// In the rules: the value in effect there (defaults and presets resolved).
    InEffect(InEffect<'a>),
    /// Elsewhere (a named definition): the quantity written, in exact mm.
    Written(Rational),
}

/// The value of the field whose name is at `key`.
pub fn field_value<'a>(analysis: &'a Analysis, key: Span, field: &FieldSpec) -> Option<FieldValue<'a>> {
    let chain = entries_at(&analysis.tree, key.start);
    let placed = chain.iter().find(|p| p.entry.key.span == key)?;
    let effective = analysis
        .asmrep
        .as_ref()
        .filter(|_| placed.in_rules)
        .and_then(|rep| in_effect(rep, field));
    match effective {
        Some(value) => Some(FieldValue::InEffect(value)),
        None => placed
            .entry
            .value
            .as_ref()
            .and_then(quantity_mm)
            .map(FieldValue::Written),
    }
}

/// A value in effect that the rules do not write, and where it applies.
#[derive(Debug, Clone, PartialEq)]
pub struct Unwritten<'r> {
    /// Where the section that has it opens: after its `{` (else after its value).
    pub at: usize,
    pub what: Implied<'r>,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Implied<'r> {
    /// A field not written; `within` is the nested section it is in when that section is not
    /// written either (`edge.min_cut`).
    Field {
        within: Option<&'static FieldSpec>,
        field: &'static FieldSpec,
        value: InEffect<'r>,
    },
    /// The size behind `unit = NF`.
    FormatSize([f64; 3]),
    /// The module m_x = l_u + j_h.
    ModuleX(f64),
    /// The course height m_z = h_u + j_b.
    CourseHeight(f64),
}

impl fmt::Display for Implied<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Implied::Field { within, field, value } => {
                if let Some(section) = within {
                    write!(f, "{}.", section.name)?;
                }
                write!(f, "{} = {value}", field.name)
            }
            Implied::FormatSize(size) => write!(f, "= {}", InEffect::Size(*size)),
            Implied::ModuleX(mm) => write!(f, "m_x = l_u + j_h = {}", length(*mm)),
            Implied::CourseHeight(mm) => write!(f, "course height h_u + j_b = {}", length(*mm)),
        }
    }
}

/// The values in effect that the rules do not write, in text order: defaults and what presets
/// bring where each section of the rules opens, the size behind `unit = NF`, the module and
/// the course height at the pattern. Nothing while the rules do not lower.
pub fn unwritten(analysis: &Analysis) -> Vec<Unwritten<'_>> {
    let Some(rep) = &analysis.asmrep else {
        return Vec::new();
    };
    let mut found = Vec::new();
    for entry in analysis.tree.entries().filter(|e| e.name.is_none()) {
        let Some(kind) = SectionKind::from_name(&entry.key.text) else {
            continue;
        };
        let at = opening(entry);
        let mut push = |at: usize, what| found.push(Unwritten { at, what });
        for what in unwritten_fields(rep, kind, Some(entry), None) {
            push(at, what);
        }
        if kind == SectionKind::Pattern {
            push(at, Implied::ModuleX(rep.block.module_x(&rep.pattern)));
            push(at, Implied::CourseHeight(rep.block.module_z(&rep.pattern)));
        }
        for nested in written(entry) {
            match kind.field(&nested.key.text).map(|f| f.ty) {
                Some(FieldType::Format) => {
                    if let Some(value) = &nested.value {
                        let b = &rep.block;
                        push(value.span.end, Implied::FormatSize([b.length, b.width, b.height]));
                    }
                }
                Some(FieldType::Section(inner)) => {
                    for what in unwritten_fields(rep, inner, Some(nested), None) {
                        push(opening(nested), what);
                    }
                }
                _ => {}
            }
        }
    }
    found
}

/// Where a section's implied values go: after its `{`, else after its value (`pattern = NAME`).
fn opening(entry: &Entry) -> usize {
    match (&entry.body, &entry.value) {
        (Some(body), _) => body.open.end,
        (
            None,
            Some(Value {
                kind: ValueKind::Preset { overrides, .. },
                ..
            }),
        ) => overrides.open.end,
        (None, Some(value)) => value.span.end,
        (None, None) => entry.key.span.end,
    }
}

/// The entries written in a section's body (or its `with { … }`).
fn written(entry: &Entry) -> Vec<&Entry> {
    match (&entry.body, &entry.value) {
        (Some(body), _) => body.entries().collect(),
        (
            None,
            Some(Value {
                kind: ValueKind::Preset { overrides, .. },
                ..
            }),
        ) => overrides.entries().collect(),
        _ => Vec::new(),
    }
}

/// The fields of `kind` in effect but not written in `entry` (`None`: a section not written).
fn unwritten_fields<'r>(
    rep: &'r AsmRep,
    kind: SectionKind,
    entry: Option<&Entry>,
    within: Option<&'static FieldSpec>,
) -> Vec<Implied<'r>> {
    let keys: Vec<&str> = entry
        .map(|e| written(e).iter().map(|e| e.key.text.as_str()).collect())
        .unwrap_or_default();
    let gives_size = keys.contains(&"unit") || keys.contains(&"size");
    // A field that a value in effect excludes (a stack bond's overlap) is not in effect.
    let excluded: Vec<&str> = kind
        .fields()
        .filter_map(|f| match in_effect(rep, f) {
            Some(InEffect::Enum(value)) => Some(value.excludes.iter().map(|(name, _)| *name)),
            _ => None,
        })
        .flatten()
        .collect();
    let mut found = Vec::new();
    for field in kind.fields() {
        if keys.contains(&field.name)
            || excluded.contains(&field.name)
            || (gives_size && matches!(field.name, "unit" | "size"))
        {
            continue;
        }
        match field.ty {
            FieldType::Section(inner) => found.extend(unwritten_fields(rep, inner, None, Some(field))),
            // Without a written size, the format is the size's source; the size says it all.
            FieldType::Format => {}
            _ => {
                if let Some(value) = in_effect(rep, field).filter(|v| *v != InEffect::Text(None)) {
                    found.push(Implied::Field { within, field, value });
                }
            }
        }
    }
    found
}

/// The `#` comment lines right above the line of `offset` in `text`, without their `#`: a
/// definition's documentation.
pub fn doc_comment(text: &str, offset: usize) -> String {
    let line_start = crate::source::last_line_start(&text[..offset.min(text.len())]);
    let above: Vec<&str> = crate::source::split_lines(&text[..line_start]).collect();
    // The text above ends with the line break before `offset`'s line: its last piece is empty.
    let mut lines: Vec<&str> = above[..above.len().saturating_sub(1)]
        .iter()
        .rev()
        .map(|l| l.trim())
        .take_while(|l| l.starts_with('#'))
        .map(|l| l.trim_start_matches('#').trim())
        .collect();
    lines.reverse();
    lines.join("\n")
}

/// The text of a whole definition (`entry` is its span in `text`); `None` when `text` is not
/// the one the span was taken from any more.
pub fn definition_source(text: &str, entry: Span) -> Option<&str> {
    text.get(entry.start..entry.end)
}

/// A stdlib module's documentation: its first comment paragraph, on one line.
pub fn module_doc(module: &StdModule) -> String {
    let lines: Vec<&str> = module
        .text
        .lines()
        .skip_while(|l| !l.starts_with('#'))
        .take_while(|l| l.starts_with('#'))
        .map(|l| l.trim_start_matches('#').trim())
        .collect();
    lines.join(" ")
}

/// A named definition of a stdlib module, documented.
pub struct StdDefinition {
    pub kind: SectionKind,
    pub name: String,
    pub doc: String,
}

/// The named definitions of a stdlib module (of `wanted` kind), from its tree parsed once.
pub fn std_definitions(module: &'static StdModule, wanted: Option<SectionKind>) -> Vec<StdDefinition> {
    let (tree, _) = super::resolve::std_tree(module);
    tree.entries()
        .filter_map(|e| {
            let kind = SectionKind::from_name(&e.key.text)?;
            let name = e.name.as_ref()?;
            wanted.is_none_or(|w| w == kind).then(|| StdDefinition {
                kind,
                name: name.text.clone(),
                doc: doc_comment(module.text, name.span.start),
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::check::{analyze, StdlibOnly};
    use crate::SourceFile;

    fn analysis(text: &str) -> Analysis {
        analyze(&SourceFile::new("test.asm", text), &StdlibOnly)
    }

    #[test]
    fn frames_follow_nesting_and_presets() {
        let text = "layout {\n  edge {\n    \n  }\n}\npattern = std::bonds::running with {\n  \n}\n";
        let (tree, _) = crate::syntax::parse(text);
        let in_edge = text.find("    \n").unwrap() + 2;
        let kinds: Vec<_> = frames_at(&tree, in_edge).iter().map(|f| f.kind).collect();
        assert_eq!(kinds, [Some(SectionKind::Layout), Some(SectionKind::Edge)]);
        let in_preset = text.rfind("  \n").unwrap() + 1;
        let kinds: Vec<_> = frames_at(&tree, in_preset).iter().map(|f| f.kind).collect();
        assert_eq!(kinds, [Some(SectionKind::Pattern)]);
        assert!(frames_at(&tree, 0).is_empty());
    }

    #[test]
    fn entries_at_are_the_chain_around_the_offset() {
        let text =
            "pattern p {\n    bond = stack\n}\nlayout {\n    edge {\n        absorb = 2 mm\n    }\n}\n";
        let (tree, _) = crate::syntax::parse(text);
        let chain = entries_at(&tree, text.find("absorb").unwrap());
        let keys: Vec<_> = chain
            .iter()
            .map(|p| (p.entry.key.text.as_str(), p.in_rules))
            .collect();
        assert_eq!(keys, [("layout", true), ("edge", true), ("absorb", true)]);
        let chain = entries_at(&tree, text.find("stack").unwrap());
        let keys: Vec<_> = chain
            .iter()
            .map(|p| (p.entry.key.text.as_str(), p.in_rules))
            .collect();
        assert_eq!(keys, [("pattern", false), ("bond", false)]);
    }

    fn rules_of(bond: &str) -> Analysis {
        analysis(&format!("asmrep 1\nuse std::formats::NF\nblock {{\n    unit = NF\n}}\npattern = std::bonds::{bond}\nlayout {{\n    align = wall_center\n    anchor = unit_center\n}}\n"))
    }

    /// But a course's fields, each of which has a value per course, and the collar joint of a
    /// one-leaf bond.
    #[test]
    fn every_field_but_a_section_has_a_value_in_effect() {
        let rules = rules_of("third_running");
        let rep = rules.asmrep.as_ref().expect("lowered");
        for field in schema::FIELDS {
            let value = in_effect(rep, field);
            let none = matches!(field.ty, FieldType::Section(_))
                || field.section == SectionKind::Course
                || field.name == "collar_joint";
            assert_eq!(value.is_none(), none, "{}", field.name);
        }
        let english = rules_of("english");
        let collar = SectionKind::Pattern.field("collar_joint").unwrap();
        let value = in_effect(english.asmrep.as_ref().expect("lowered"), collar);
        assert_eq!(value.map(|v| v.to_string()).as_deref(), Some("10 mm"));
        let text = |name| {
            in_effect(rep, SectionKind::Pattern.field(name).unwrap())
                .unwrap()
                .to_string()
        };
        assert_eq!(text("offset"), "1/3");
        assert_eq!(text("bed_joint"), "12 mm");
        let unit = in_effect(rep, SectionKind::Block.field("unit").unwrap()).unwrap();
        assert_eq!(unit.to_string(), "NF: 240 mm x 115 mm x 71 mm");
        let material = in_effect(rep, SectionKind::Block.field("material").unwrap()).unwrap();
        assert_eq!(material.to_string(), "none");
    }

    #[test]
    fn a_field_in_the_rules_has_its_value_in_effect_one_in_a_definition_as_written() {
        let text = "asmrep 1\nblock {\n    size = 240 mm x 115 mm x 71 mm\n}\npattern p {\n    bond = stack\n    head_joint = 3/8 in\n}\npattern = p with { bed_joint = 1/2 in }\nlayout {\n    align = wall_center\n    anchor = unit_center\n}\n";
        let analysis = analysis(text);
        let value_at = |name: &str| {
            let (key, field) = analysis
                .symbols
                .fields
                .iter()
                .find(|(_, f)| f.name == name)
                .expect("a field");
            field_value(&analysis, *key, field)
        };
        assert_eq!(
            value_at("head_joint"),
            Some(FieldValue::Written(Rational::new(381, 40).unwrap()))
        );
        assert_eq!(
            value_at("bed_joint").map(|v| match v {
                FieldValue::InEffect(v) => v.to_string(),
                FieldValue::Written(_) => "written".into(),
            }),
            Some("12.7 mm".into())
        );
    }

    #[test]
    fn quantities_convert_with_the_checkers_units() {
        let (tree, _) =
            crate::syntax::parse("pattern {\n    head_joint = 7-5/8 in\n    bed_joint = 12 furlong\n}\n");
        let values: Vec<_> = placed_entries(&tree)
            .iter()
            .filter_map(|p| p.entry.value.as_ref())
            .map(quantity_mm)
            .collect();
        assert_eq!(values, [Rational::new(193675, 1000), None]);
    }

    #[test]
    fn unwritten_values_are_placed_where_their_section_opens() {
        let text = "block {\n    size = 200 mm x 100 mm x 50 mm\n}\npattern {\n    bond = stack\n}\nlayout {\n    align = wall_center\n    anchor = unit_center\n}\n";
        let analysis = analysis(text);
        let at_layout = text.find("layout {").unwrap() + "layout {".len();
        let labels: Vec<String> = unwritten(&analysis)
            .iter()
            .filter(|u| u.at == at_layout)
            .map(|u| u.what.to_string())
            .collect();
        assert_eq!(
            labels,
            [
                "mode = grid",
                "shift = 0 mm",
                "junction = bonded",
                "edge.min_cut = 50 mm",
                "edge.joint_range = 8 mm .. 14 mm",
                "edge.absorb = 5 mm",
                "edge.narrow_pier = fill",
                "gauge.bed_joint_range = 10 mm .. 16 mm",
                "gauge.levelling = base",
                "gauge.levelling_min = 50/3 mm",
                "gauge.tolerance = 3 mm",
                "gauge.top = closed",
                "gauge.rake = cut"
            ]
        );
        // A stack bond has no overlap: none is hinted at the pattern.
        let at_pattern = text.find("pattern {").unwrap() + "pattern {".len();
        let labels: Vec<String> = unwritten(&analysis)
            .iter()
            .filter(|u| u.at == at_pattern)
            .map(|u| u.what.to_string())
            .collect();
        assert_eq!(
            labels,
            [
                "offset = 0",
                "head_joint = 10 mm",
                "bed_joint = 12 mm",
                "m_x = l_u + j_h = 210 mm",
                "course height h_u + j_b = 62 mm"
            ]
        );
        assert!(unwritten(&self::analysis("pattern {\n    bond = stak\n}\n")).is_empty());
    }

    #[test]
    fn a_bond_value_and_a_stdlib_bond_list_their_courses() {
        let text = "asmrep 1\npattern p {\n    bond = english\n}\npattern q = std::bonds::english\npattern r = std::bonds::running\n";
        let analysis = analysis(text);
        let at = |word: &str| text.find(word).unwrap() + 1;
        let english = [
            "course 0: stretchers, shift 0",
            "course 1: headers, shift 1/4, queen closer after the quoin header",
        ];
        let courses = |offset| bond_courses(&symbol_at(&analysis, offset).expect("a symbol"));
        assert_eq!(courses(at("english")), english);
        assert_eq!(courses(at("english\npattern r")), english);
        assert!(courses(at("running")).is_empty());
        assert!(courses(at("bond")).is_empty());
    }

    #[test]
    fn doc_comments_are_the_comment_lines_right_above() {
        let text = "# not this\n\n# Running bond.\n# Half.\npattern running {\n}\n";
        let at = text.find("pattern").unwrap();
        assert_eq!(doc_comment(text, at + 9), "Running bond.\nHalf.");
        assert_eq!(doc_comment(text, 0), "");
        // Whatever ends the lines.
        for ending in ["\r\n", "\r"] {
            let other = text.replace('\n', ending);
            let at = other.find("pattern").unwrap();
            assert_eq!(doc_comment(&other, at + 9), "Running bond.\nHalf.", "{ending:?}");
        }
    }

    #[test]
    fn stdlib_definitions_come_documented() {
        let bonds = crate::stdlib::module("bonds").unwrap();
        let names: Vec<_> = std_definitions(bonds, Some(SectionKind::Pattern))
            .into_iter()
            .map(|d| (d.name, d.doc))
            .collect();
        assert_eq!(names[0].0, "stack");
        assert!(
            names[1].1.starts_with("Running bond, half bond"),
            "{:?}",
            names[1]
        );
        assert!(std_definitions(bonds, Some(SectionKind::Block)).is_empty());
        assert!(module_doc(bonds).starts_with("Bond presets:"));
    }
}
