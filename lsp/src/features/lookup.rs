//! What is where in a document, shared by the features: the sections around an offset, the
//! symbol under the cursor, the values in effect, and the comments that document a definition.

use crate::documents::Document;
use asmrep::check::schema::{EnumValue, FieldSpec, FieldType, SectionKind};
use asmrep::check::{Definition, Reference, UNITS};
use asmrep::syntax::number::Rational;
use asmrep::syntax::tree::{Body, Entry, File, Item, StrLit, UseTarget, Value, ValueKind};
use asmrep::Span;

/// The texts of other files: imports (by canonical path) and the stdlib (`std::formats`).
pub trait Files {
    fn text(&self, name: &str) -> Option<String>;
}

/// The stdlib's files need no reading.
pub fn std_text(name: &str) -> Option<&'static str> {
    asmrep::stdlib::module(name.strip_prefix("std::")?).map(|m| m.text)
}

/// One `{ … }` around an offset.
pub struct Frame<'t> {
    /// The section the body belongs to; `None` on a line that did not parse.
    pub kind: Option<SectionKind>,
    pub body: &'t Body,
}

/// Every entry of a file with the section it is in (`None` at the top level) and whether it
/// belongs to the rules (an unnamed top-level section) rather than to a named definition.
pub struct Placed<'t> {
    pub entry: &'t Entry,
    pub section: Option<SectionKind>,
    pub in_rules: bool,
}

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
    fn walk<'t>(items: &'t [Item], section: Option<SectionKind>, in_rules: bool, out: &mut Vec<Placed<'t>>) {
        for item in items {
            // An unnamed top-level section is (part of) the rules; what is inside it too.
            let item_in_rules = match item {
                Item::Entry(entry) => in_rules || (section.is_none() && entry.name.is_none()),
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
    StdModule(Span, &'static asmrep::stdlib::StdModule),
    /// A quantity (`7-5/8 in`) or its unit.
    Quantity(&'a Value),
}

fn touches(span: Span, offset: usize) -> bool {
    span.start <= offset && offset <= span.end
}

/// The innermost symbol at `offset` (a cursor just after a word is still on it).
pub fn symbol_at(document: &Document, offset: usize) -> Option<Symbol<'_>> {
    let analysis = &document.analysis;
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
    for placed in placed_entries(&analysis.tree) {
        let entry = placed.entry;
        if hit(entry.key.span) {
            if let Some(kind) = SectionKind::from_name(&entry.key.text) {
                return Some(Symbol::Section(entry.key.span, kind));
            }
        }
        if let Some(value) = &entry.value {
            if let Some(symbol) = value_symbol(value, offset) {
                return Some(symbol);
            }
        }
    }
    None
}

fn std_module_in(segments: &[asmrep::syntax::tree::Ident], offset: usize) -> Option<Symbol<'static>> {
    match segments {
        [std, module, ..] if std.text == "std" && touches(module.span, offset) => {
            asmrep::stdlib::module(&module.text).map(|m| Symbol::StdModule(module.span, m))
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

/// Millimetres per unit of length.
pub fn unit_factor(unit: &str) -> Option<Rational> {
    UNITS
        .iter()
        .find(|(name, ..)| *name == unit)
        .and_then(|&(_, n, d)| Rational::new(n, d))
}

/// A written quantity in millimetres (`7-5/8 in` → `193.675 mm`).
pub fn quantity_mm(value: &Value) -> Option<Rational> {
    let ValueKind::Quantity {
        number,
        unit: Some(unit),
    } = &value.kind
    else {
        return None;
    };
    number.value?.checked_mul(unit_factor(&unit.text)?)
}

/// A length in mm as people write it: `10 mm`, `193.675 mm`, `83 1/3 mm` as `83.333 mm`.
pub fn mm(value: f64) -> String {
    let rounded = format!("{value:.3}");
    let trimmed = rounded.trim_end_matches('0').trim_end_matches('.');
    format!("{trimmed} mm")
}

/// The value of `field` in the lowered rules (defaults, presets and `in` resolved), as text.
pub fn in_effect(rules: &serde_json::Value, field: &FieldSpec) -> Option<String> {
    let at = |path: &str| {
        path.split('.')
            .try_fold(rules, |v, key| v.get(key))
            .filter(|v| !v.is_null())
    };
    let length = |path: &str| at(path).and_then(serde_json::Value::as_f64).map(mm);
    let path = field.json_paths.first()?.as_str();
    match field.ty {
        FieldType::Length => length(path),
        FieldType::Ratio => {
            let value = at(path)?.as_f64()?;
            Some(Rational::from_f64(value).map_or_else(|| value.to_string(), |r| r.to_string()))
        }
        FieldType::Size | FieldType::Format => {
            let size = format!(
                "{} x {} x {}",
                length("block.length")?,
                length("block.width")?,
                length("block.height")?
            );
            match at("block.format").and_then(|f| f.as_str()) {
                Some(format) if field.ty == FieldType::Format => Some(format!("{format}: {size}")),
                _ => Some(size),
            }
        }
        FieldType::LengthRange => Some(format!(
            "{} .. {}",
            length(&format!("{path}.min"))?,
            length(&format!("{path}.max"))?
        )),
        FieldType::Text => Some(at(path).map_or_else(|| "none".into(), |v| v.to_string())),
        FieldType::Enum(_) => at(path)?.as_str().map(String::from),
        FieldType::Section(_) => None,
    }
}

/// The lowered rules as JSON, the form [`in_effect`] reads.
pub fn rules_json(document: &Document) -> Option<serde_json::Value> {
    serde_json::to_value(document.analysis.asmrep.as_ref()?).ok()
}

/// The `#` comment lines right above the line of `offset`, without their `#`.
pub fn doc_comment(text: &str, offset: usize) -> String {
    let line_start = text[..offset.min(text.len())].rfind('\n').map_or(0, |i| i + 1);
    let mut lines: Vec<&str> = text[..line_start]
        .lines()
        .rev()
        .map(str::trim)
        .take_while(|l| l.starts_with('#'))
        .map(|l| l.trim_start_matches('#').trim())
        .collect();
    lines.reverse();
    lines.join("\n")
}

/// The whole definition whose name is at `name`: from its line to its closing `}`.
pub fn definition_text(text: &str, name: Span) -> Option<String> {
    let (tree, _) = asmrep::syntax::parse(text);
    let found = tree
        .entries()
        .find(|e| e.name.as_ref().is_some_and(|n| n.span == name))
        .map(|e| text[e.span.start..e.span.end].to_string());
    found
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn frames_follow_nesting_and_presets() {
        let text = "layout {\n  edge {\n    \n  }\n}\npattern = std::bonds::running with {\n  \n}\n";
        let (tree, _) = asmrep::syntax::parse(text);
        let in_edge = text.find("    \n").unwrap() + 2;
        let kinds: Vec<_> = frames_at(&tree, in_edge).iter().map(|f| f.kind).collect();
        assert_eq!(kinds, [Some(SectionKind::Layout), Some(SectionKind::Edge)]);
        let in_preset = text.rfind("  \n").unwrap() + 1;
        let kinds: Vec<_> = frames_at(&tree, in_preset).iter().map(|f| f.kind).collect();
        assert_eq!(kinds, [Some(SectionKind::Pattern)]);
        assert!(frames_at(&tree, 0).is_empty());
    }

    #[test]
    fn doc_comments_are_the_comment_lines_right_above() {
        let text = "# not this\n\n# Running bond.\n# Half.\npattern running {\n}\n";
        let at = text.find("pattern").unwrap();
        assert_eq!(doc_comment(text, at + 9), "Running bond.\nHalf.");
        assert_eq!(doc_comment(text, 0), "");
    }

    #[test]
    fn lengths_in_mm_drop_needless_decimals() {
        assert_eq!(mm(10.0), "10 mm");
        assert_eq!(mm(193.675), "193.675 mm");
        assert_eq!(mm(250.0 / 3.0), "83.333 mm");
    }
}
