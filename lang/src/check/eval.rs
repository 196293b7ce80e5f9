//! Types and units: evaluating sections (bodies, definitions, presets with overrides) into
//! typed, exact values, with the checks that need one field only (unknown or duplicate
//! fields, wrong types, missing or unknown units, values out of range).

use super::resolve::{line_span, Checker, DefId, ModuleId};
use super::schema::{Bounds, EnumValue, FieldSpec, FieldType, SectionKind};
use super::suggest::replacement;
use crate::codes::Code;
use crate::diagnostic::{Diagnostic, Edit, Span};
use crate::syntax::number::Rational;
use crate::syntax::tree::{Body, Entry, Item, NumberLit, Value, ValueKind};

/// A checked value: lengths are exact millimetres.
#[derive(Debug, Clone, PartialEq)]
pub enum Typed {
    Length(Rational),
    Ratio(Rational),
    /// A whole number (its bounds are checked on the exact value written).
    Count(Rational),
    Size([Rational; 3]),
    Range(Rational, Rational),
    Text(String),
    Enum(&'static EnumValue),
    /// `unit = NF`: the block definition it names.
    Format(Box<Evaluated>),
    Section(Box<Evaluated>),
}

/// One field's value and where it was set.
#[derive(Debug, Clone, PartialEq)]
pub struct Set {
    pub field: &'static FieldSpec,
    pub value: Typed,
    /// The whole fact (`head_joint = 10 mm`).
    pub span: Span,
    /// The value alone (`10 mm`).
    pub value_span: Span,
    /// Set in another file (an import, the stdlib): the spans are those of the name that
    /// brought it in, so a fix must not edit them.
    pub inherited: bool,
}

/// A section with its fields checked. Spans are in the file being analysed: values that come
/// from another file (an import, the stdlib) carry the span of the name that brought them in.
#[derive(Debug, Clone, PartialEq)]
pub struct Evaluated {
    pub kind: SectionKind,
    pub span: Span,
    pub fields: Vec<Set>,
    /// For a block: the named format its size came from (`NF`), if any.
    pub format: Option<String>,
    /// The fields written, valid or not: a field written wrongly is not also "missing".
    pub written: Vec<&'static str>,
}

impl Evaluated {
    pub(super) fn empty(kind: SectionKind, span: Span) -> Self {
        Evaluated {
            kind,
            span,
            fields: Vec::new(),
            format: None,
            written: Vec::new(),
        }
    }

    pub fn get(&self, name: &str) -> Option<&Set> {
        self.fields.iter().find(|s| s.field.name == name)
    }

    /// Every value of a repeated field (`course`), in the order written; one at most for
    /// another field.
    pub fn get_all<'s>(&'s self, name: &'s str) -> impl Iterator<Item = &'s Set> + 's {
        self.fields.iter().filter(move |s| s.field.name == name)
    }

    /// Sets a field, replacing an earlier value (an override); `unit` and `size` replace each
    /// other, since both give the size. A repeated field's value is added to its list.
    fn set(&mut self, set: Set, definition: Option<&str>) {
        let exclusive = match set.field.name {
            "unit" => Some("size"),
            "size" => Some("unit"),
            _ => None,
        };
        match &set.value {
            Typed::Format(inner) => self.format = inner.format.clone(),
            Typed::Size(_) => self.format = definition.map(String::from),
            _ => {}
        }
        if !set.field.repeats() {
            self.fields
                .retain(|s| s.field.name != set.field.name && Some(s.field.name) != exclusive);
        }
        self.fields.push(set);
    }

    /// The same section, every span replaced by `span` (for values from another file).
    fn relocated(mut self, span: Span) -> Self {
        self.span = span;
        for set in &mut self.fields {
            set.span = span;
            set.value_span = span;
            set.inherited = true;
            match &mut set.value {
                Typed::Format(inner) | Typed::Section(inner) => {
                    let kind = inner.kind;
                    **inner = std::mem::replace(&mut **inner, Evaluated::empty(kind, span)).relocated(span);
                }
                _ => {}
            }
        }
        self
    }
}

/// The length units and how many millimetres each is, exactly.
pub const UNITS: [(&str, i128, i128); 5] = [
    ("mm", 1, 1),
    ("cm", 10, 1),
    ("m", 1000, 1),
    ("in", 254, 10),
    ("ft", 3048, 10),
];

/// Millimetres per `unit`, exactly; `None` for a word that is not a unit of length.
pub fn unit_mm(unit: &str) -> Option<Rational> {
    UNITS
        .iter()
        .find(|(name, ..)| *name == unit)
        .and_then(|&(_, n, d)| Rational::new(n, d))
}

impl Checker<'_> {
    /// Checks a definition once (later uses get the memo); a definition built from itself is
    /// reported and yields nothing.
    pub fn definition(&mut self, def: DefId) -> Option<Evaluated> {
        self.check_definition(def);
        self.memo.get(&def).cloned().flatten()
    }

    /// Checks a definition once, keeping the result for its uses.
    pub fn check_definition(&mut self, def: DefId) {
        if self.memo.contains_key(&def) {
            return;
        }
        let (module, index) = def;
        let tree = self.modules[module].tree.clone();
        let Item::Entry(entry) = &tree.items[index] else {
            return;
        };
        if self.evaluating.contains(&def) {
            let d = Diagnostic::error(
                Code::E0109,
                entry.name.as_ref().map_or(entry.span, |n| n.span),
                format!(
                    "`{}` is built from itself",
                    entry.name.as_ref().map_or("", |n| n.text.as_str())
                ),
            )
            .with_hint("a definition may use another one, but not, through others, itself");
            self.emit(module, d);
            return;
        }
        let Some(kind) = SectionKind::from_name(&entry.key.text) else {
            return;
        };
        self.evaluating.push(def);
        let name = entry.name.as_ref().map(|n| n.text.to_string());
        let result = self.section(module, kind, entry, name.as_deref());
        self.evaluating.pop();
        self.memo.insert(def, result);
    }

    /// A section written as `kind { … }`, `kind = NAME` or `kind = NAME with { … }`.
    pub fn section(
        &mut self,
        module: ModuleId,
        kind: SectionKind,
        entry: &Entry,
        definition: Option<&str>,
    ) -> Option<Evaluated> {
        if let Some(body) = &entry.body {
            return Some(self.body(module, kind, body, None, definition, entry.span));
        }
        let value = entry.value.as_ref()?;
        self.section_value(module, kind, value, definition, entry.span)
    }

    fn section_value(
        &mut self,
        module: ModuleId,
        kind: SectionKind,
        value: &Value,
        definition: Option<&str>,
        span: Span,
    ) -> Option<Evaluated> {
        match &value.kind {
            ValueKind::Path(path) => {
                let mut base = self.base(module, path, kind)?;
                base.span = span;
                Some(base)
            }
            ValueKind::Preset { base, overrides } => {
                let base = self.base(module, base, kind)?;
                Some(self.body(module, kind, overrides, Some(base), definition, span))
            }
            ValueKind::Error => None,
            _ => {
                let d = Diagnostic::error(
                    Code::E0203,
                    value.span,
                    format!(
                        "a `{}` is written `{} {{ … }}` or as the name of a definition",
                        kind.name(),
                        kind.name()
                    ),
                );
                self.emit(module, d);
                None
            }
        }
    }

    fn base(
        &mut self,
        module: ModuleId,
        path: &crate::syntax::tree::Path,
        kind: SectionKind,
    ) -> Option<Evaluated> {
        let def = self.resolve(module, path, kind)?;
        let base = self.definition(def)?;
        Some(if def.0 == module {
            base
        } else {
            base.relocated(path.span)
        })
    }

    fn body(
        &mut self,
        module: ModuleId,
        kind: SectionKind,
        body: &Body,
        base: Option<Evaluated>,
        definition: Option<&str>,
        span: Span,
    ) -> Evaluated {
        let mut section = base.unwrap_or_else(|| Evaluated::empty(kind, span));
        section.span = span;
        let mut seen: Vec<(&'static str, Span)> = Vec::new();
        for item in &body.items {
            let entry = match item {
                Item::Entry(entry) => entry,
                Item::Use(u) => {
                    let d = Diagnostic::error(
                        Code::E0115,
                        u.span,
                        "`use` goes at the top of the file, not inside a section",
                    );
                    self.emit(module, d);
                    continue;
                }
                Item::Error { .. } => continue,
            };
            if let Some(name) = &entry.name {
                let d = Diagnostic::error(
                    Code::E0113,
                    name.span,
                    format!("a named definition cannot be inside `{}`", kind.name()),
                )
                .with_hint(format!(
                    "move `{} {}` to the top level of the file",
                    entry.key.text, name.text
                ));
                self.emit(module, d);
                continue;
            }
            let Some(field) = kind.field(&entry.key.text) else {
                self.unknown_field(module, kind, entry);
                continue;
            };
            if module == 0 {
                self.symbols.fields.push((entry.key.span, field));
            }
            let again = seen
                .iter()
                .find(|(n, _)| *n == field.name)
                .map(|&(_, first)| first);
            if let Some(first) = again.filter(|_| !field.repeats()) {
                let text = &self.modules[module].text;
                let d = Diagnostic::error(Code::E0302, entry.span, format!("`{}` is set twice", field.name))
                    .with_label(first, "first set here")
                    .with_fix(
                        "remove the second one",
                        vec![Edit {
                            span: line_span(text, entry.span),
                            text: String::new(),
                        }],
                    );
                self.emit(module, d);
                continue;
            }
            let other = match field.name {
                "unit" => Some("size"),
                "size" => Some("unit"),
                _ => None,
            };
            if let Some(&(other, first)) = seen.iter().find(|(n, _)| Some(*n) == other) {
                let d = Diagnostic::error(
                    Code::E0309,
                    entry.span,
                    format!(
                        "`{}` and `{other}` both give the unit's size; keep one",
                        field.name
                    ),
                )
                .with_label(first, format!("`{other}` set here"))
                .with_fix(
                    format!("remove this `{}`", field.name),
                    vec![Edit {
                        span: line_span(&self.modules[module].text, entry.span),
                        text: String::new(),
                    }],
                );
                self.emit(module, d);
                continue;
            }
            if field.repeats() && again.is_none() {
                // A repeated field's values are one list: the first written replaces a base's.
                section.fields.retain(|s| s.field.name != field.name);
            }
            seen.push((field.name, entry.span));
            section.written.push(field.name);
            if let Some((value, value_span)) = self.field(module, field, entry) {
                let set = Set {
                    field,
                    value,
                    span: entry.span,
                    value_span,
                    inherited: false,
                };
                section.set(set, definition);
            }
        }
        section
    }

    fn unknown_field(&mut self, module: ModuleId, kind: SectionKind, entry: &Entry) {
        let key = &entry.key;
        let names: Vec<&str> = kind.fields().map(|f| f.name).collect();
        let mut d = Diagnostic::error(
            Code::E0102,
            key.span,
            format!("`{}` is not a field of `{}`", key.text, kind.name()),
        );
        if let Some(fix) = replacement(key, names.iter().copied()) {
            d.fixes.push(fix);
        } else if let Some(home) = super::schema::FIELDS.iter().find(|f| f.name == key.text.as_str()) {
            d = d.with_hint(format!("`{}` belongs in `{}`", key.text, home.section.name()));
        } else {
            d = d.with_hint(format!(
                "the fields of `{}` are {}",
                kind.name(),
                names.join(", ")
            ));
        }
        self.emit(module, d);
    }

    /// One field's value, typed; `None` (reported) when it is not usable.
    fn field(&mut self, module: ModuleId, field: &'static FieldSpec, entry: &Entry) -> Option<(Typed, Span)> {
        match field.ty {
            FieldType::Section(kind) => {
                let section = self.section(module, kind, entry, None)?;
                let span = entry.value.as_ref().map_or(entry.span, |v| v.span);
                return Some((Typed::Section(Box::new(section)), span));
            }
            _ if entry.body.is_some() => {
                let d = Diagnostic::error(
                    Code::E0114,
                    entry.key.span,
                    format!("`{}` is a single value, not a section", field.name),
                )
                .with_hint(format!(
                    "write `{} = …` with {}",
                    field.name,
                    field.ty.expectation()
                ));
                self.emit(module, d);
                return None;
            }
            _ => {}
        }
        let value = entry.value.as_ref()?;
        let typed = match field.ty {
            FieldType::Format => match &value.kind {
                ValueKind::Path(path) => {
                    let format = self.base(module, path, SectionKind::Block)?;
                    Typed::Format(Box::new(format))
                }
                _ => return self.wrong_type(module, field, value),
            },
            _ => self.value(module, field, value)?,
        };
        self.check_bounds(module, field, &typed, value)?;
        Some((typed, value.span))
    }

    fn wrong_type<T>(&mut self, module: ModuleId, field: &FieldSpec, value: &Value) -> Option<T> {
        if matches!(value.kind, ValueKind::Error) {
            return None;
        }
        let found = match &value.kind {
            ValueKind::Quantity { unit: Some(_), .. } => "a length",
            ValueKind::Quantity { unit: None, .. } => "a plain number",
            ValueKind::Text(_) => "a text",
            ValueKind::Path(_) => "a name",
            ValueKind::Size(_) => "a size",
            ValueKind::Range(..) => "a range",
            ValueKind::Preset { .. } => "a preset",
            ValueKind::Error => "",
        };
        let mut d = Diagnostic::error(
            Code::E0203,
            value.span,
            format!("`{}` needs {}, not {found}", field.name, field.ty.expectation()),
        );
        if let (FieldType::Text, ValueKind::Path(path)) = (field.ty, &value.kind) {
            d = d.with_fix(
                "put it in quotes",
                vec![Edit {
                    span: value.span,
                    text: format!("\"{}\"", path.to_text()),
                }],
            );
        }
        self.emit(module, d);
        None
    }

    fn value(&mut self, module: ModuleId, field: &'static FieldSpec, value: &Value) -> Option<Typed> {
        match (field.ty, &value.kind) {
            (FieldType::Length, ValueKind::Quantity { .. }) => {
                self.length(module, value, "mm").map(Typed::Length)
            }
            (FieldType::Ratio | FieldType::Count, ValueKind::Quantity { number, unit }) => {
                let count = field.ty == FieldType::Count;
                if let Some(unit) = unit {
                    let what = if count { "a count" } else { "a ratio" };
                    let d = Diagnostic::error(
                        Code::E0204,
                        unit.span,
                        format!("`{}` is {what} and has no unit", field.name),
                    )
                    .with_fix(
                        format!("remove `{}`", unit.text),
                        vec![Edit {
                            span: Span::new(number.span.end, unit.span.end),
                            text: String::new(),
                        }],
                    );
                    self.emit(module, d);
                    return None;
                }
                number.value.map(if count { Typed::Count } else { Typed::Ratio })
            }
            (FieldType::Size, ValueKind::Size(parts)) if parts.len() == 3 => {
                let unit = sibling_unit(parts);
                let l = self.length(module, &parts[0], unit);
                let w = self.length(module, &parts[1], unit);
                let h = self.length(module, &parts[2], unit);
                Some(Typed::Size([l?, w?, h?]))
            }
            (FieldType::Size, ValueKind::Size(_) | ValueKind::Quantity { .. }) => {
                let d = Diagnostic::error(
                    Code::E0205,
                    value.span,
                    "a size is three lengths: length x width x height",
                )
                .with_hint("for example `240 mm x 115 mm x 71 mm`");
                self.emit(module, d);
                None
            }
            (FieldType::LengthRange, ValueKind::Range(min, max)) => {
                let unit = sibling_unit([min.as_ref(), max.as_ref()]);
                let (min_v, max_v) = (self.length(module, min, unit), self.length(module, max, unit));
                let (min_v, max_v) = (min_v?, max_v?);
                if min_v > max_v {
                    let text = &self.modules[module].text;
                    let (a, b) = (
                        text[min.span.start..min.span.end].to_string(),
                        text[max.span.start..max.span.end].to_string(),
                    );
                    let d = Diagnostic::error(
                        Code::E0206,
                        value.span,
                        "the smaller length comes first in a range",
                    )
                    .with_fix(
                        "swap them",
                        vec![
                            Edit {
                                span: min.span,
                                text: b,
                            },
                            Edit {
                                span: max.span,
                                text: a,
                            },
                        ],
                    );
                    self.emit(module, d);
                    return None;
                }
                Some(Typed::Range(min_v, max_v))
            }
            (FieldType::Text, ValueKind::Text(s)) => Some(Typed::Text(s.value.clone())),
            (FieldType::Enum(spec), ValueKind::Path(path)) if path.segments.len() == 1 => {
                let word = &path.segments[0];
                if let Some(v) = spec.value(&word.text) {
                    if module == 0 {
                        self.symbols.values.push((word.span, v));
                    }
                    return Some(Typed::Enum(v));
                }
                let mut d = Diagnostic::error(
                    Code::E0103,
                    word.span,
                    format!(
                        "`{}` is not a valid `{}`; it is one of {}",
                        word.text,
                        spec.name,
                        spec.list()
                    ),
                );
                if let Some(fix) = replacement(word, spec.values.iter().map(|v| v.name)) {
                    d.fixes.push(fix);
                }
                if spec.name == "bond"
                    && crate::stdlib::module("bonds")
                        .is_some_and(|m| m.text.contains(&format!("pattern {} ", word.text)))
                {
                    d = d.with_hint(format!(
                        "`{0}` is a bond preset: write `pattern = std::bonds::{0}`",
                        word.text
                    ));
                }
                self.emit(module, d);
                None
            }
            _ => self.wrong_type(module, field, value),
        }
    }

    /// A length in exact millimetres, reporting a missing or unknown unit.
    /// (The fix for a missing unit adds `fix_unit`.)
    pub fn length(&mut self, module: ModuleId, value: &Value, fix_unit: &str) -> Option<Rational> {
        let ValueKind::Quantity { number, unit } = &value.kind else {
            if !matches!(value.kind, ValueKind::Error) {
                let d = Diagnostic::error(
                    Code::E0203,
                    value.span,
                    "a length is a number with its unit, like `10 mm`",
                );
                self.emit(module, d);
            }
            return None;
        };
        let Some(unit) = unit else {
            self.missing_unit(module, number, fix_unit);
            return None;
        };
        let Some(per_unit) = unit_mm(&unit.text) else {
            let mut diag = Diagnostic::error(
                Code::E0202,
                unit.span,
                format!("`{}` is not a unit of length", unit.text),
            )
            .with_hint("the units are mm, cm, m, in and ft");
            if let Some(fix) = replacement(unit, UNITS.iter().map(|u| u.0)) {
                diag.fixes.push(fix);
            }
            self.emit(module, diag);
            return None;
        };
        let converted = number.value?.checked_mul(per_unit);
        if converted.is_none() {
            let d = Diagnostic::error(Code::E0007, value.span, "this length is far too large");
            self.emit(module, d);
        }
        converted
    }

    fn missing_unit(&mut self, module: ModuleId, number: &NumberLit, unit: &str) {
        let d = Diagnostic::error(
            Code::E0201,
            number.span,
            format!("`{}` needs a unit", number.text),
        )
        .with_fix(
            format!("add `{unit}`"),
            vec![Edit {
                span: Span::at(number.span.end),
                text: format!(" {unit}"),
            }],
        )
        .with_hint("every length says its unit: mm, cm, m, in or ft");
        self.emit(module, d);
    }

    fn check_bounds(
        &mut self,
        module: ModuleId,
        field: &FieldSpec,
        typed: &Typed,
        value: &Value,
    ) -> Option<()> {
        let values: Vec<Rational> = match typed {
            Typed::Length(v) | Typed::Ratio(v) | Typed::Count(v) => vec![*v],
            Typed::Size(v) => v.to_vec(),
            Typed::Range(a, b) => vec![*a, *b],
            _ => return Some(()),
        };
        let one = Rational::integer(1);
        let problem = match field.bounds {
            Bounds::Any => None,
            Bounds::NonNegative => values
                .iter()
                .any(|v| v.is_negative())
                .then(|| (Code::E0304, format!("`{}` cannot be negative", field.name))),
            Bounds::Positive => values.iter().any(|v| *v <= Rational::ZERO).then(|| {
                let what = if values.len() > 1 {
                    "every dimension of "
                } else {
                    ""
                };
                (
                    Code::E0304,
                    format!("{what}`{}` must be more than 0 mm", field.name),
                )
            }),
            Bounds::UnitInterval => values.iter().any(|v| v.is_negative() || *v >= one).then(|| {
                (
                    Code::E0303,
                    format!(
                        "`{}` must be at least 0 and less than 1 (a fraction of a module)",
                        field.name
                    ),
                )
            }),
            Bounds::WholeNumber => values
                .iter()
                .any(|v| v.denom() != 1 || *v < one || u32::try_from(v.numer()).is_err())
                .then(|| {
                    (
                        Code::E0304,
                        format!("`{}` must be a whole number, 1 or more", field.name),
                    )
                }),
        };
        match problem {
            Some((code, message)) => {
                let mut d = Diagnostic::error(code, value.span, message);
                if let (Bounds::NonNegative, ValueKind::Quantity { number, .. }) = (field.bounds, &value.kind)
                {
                    d = d.with_fix(
                        "remove the minus sign",
                        vec![Edit {
                            span: Span::new(number.span.start, number.span.start + 1),
                            text: String::new(),
                        }],
                    );
                }
                if field.bounds == Bounds::UnitInterval {
                    d = d.with_hint(match field.section {
                        SectionKind::Course => {
                            "a share of a unit plus joint: 1/4 shifts the course by a quarter brick; a shift of 1 lays the course as a shift of 0 does"
                        }
                        _ => "1/2 shifts every other course by half a unit; 0 is a stack bond",
                    });
                }
                self.emit(module, d);
                None
            }
            None => Some(()),
        }
    }
}

/// The unit the other lengths of a size or range are written in, for the fix of one without
/// (`7-5/8 in x 3-5/8 x 2-1/4 in` → `in`); millimetres if none has a known unit.
fn sibling_unit<'v>(parts: impl IntoIterator<Item = &'v Value>) -> &'static str {
    parts
        .into_iter()
        .find_map(|p| match &p.kind {
            ValueKind::Quantity { unit: Some(u), .. } => UNITS
                .iter()
                .find(|(n, ..)| *n == u.text.as_str())
                .map(|(n, ..)| *n),
            _ => None,
        })
        .unwrap_or("mm")
}
