//! The rules of a rule file: its top-level sections, the checks that relate fields to each
//! other (the design's contradictions), and the lowering to the AsmRep with every default
//! made explicit. The defaults live in [`super::schema`], with the rules of the computed ones;
//! this is where they are applied.

use super::eval::{Evaluated, Set, Typed};
use super::resolve::{line_span, Checker, ModuleId};
use super::schema::{self, Computed, DefaultRule, EnumValue, Literal, SectionKind};
use super::suggest::replacement;
use crate::asmrep::{self, AsmRep, RuleSpans, ASMREP_FORMAT};
use crate::codes::Code;
use crate::diagnostic::{Diagnostic, Edit, Span};
use crate::syntax::number::Rational;
use crate::syntax::tree::{Entry, File, Item};

const TOP_LEVEL: [SectionKind; 3] = [SectionKind::Block, SectionKind::Pattern, SectionKind::Layout];

impl Checker<'_> {
    /// Checks and lowers the rules of `module`; a library (definitions only) has none.
    pub fn check_rules(&mut self, module: ModuleId, tree: &File) -> (Option<AsmRep>, RuleSpans) {
        let mut sections: Vec<(SectionKind, &Entry, Option<Evaluated>)> = Vec::new();
        // A misspelt section is most likely the missing one: do not report it twice.
        let mut unknown_sections = false;
        for item in &tree.items {
            let Item::Entry(entry) = item else { continue };
            if entry.name.is_some() {
                continue;
            }
            let kind = match SectionKind::from_name(&entry.key.text) {
                Some(kind) if kind.spec().parent.is_none() => kind,
                found => {
                    unknown_sections = true;
                    self.unknown_section(module, entry, found);
                    continue;
                }
            };
            if let Some((_, first, _)) = sections.iter().find(|(k, ..)| *k == kind) {
                let d = Diagnostic::error(
                    Code::E0112,
                    entry.key.span,
                    format!("the rules have a second `{}`", kind.name()),
                )
                .with_label(first.key.span, "the first one is here")
                .with_hint("merge the two into one section");
                self.emit(module, d);
                continue;
            }
            let evaluated = self.section(module, kind, entry, None);
            sections.push((kind, entry, evaluated));
        }
        let mut spans = RuleSpans::default();
        if sections.is_empty() && !self.modules[module].defs.is_empty() {
            return (None, spans);
        }
        let at = tree.header.as_ref().map_or(Span::at(0), |h| h.span);
        let mut found: [Option<Evaluated>; 3] = [None, None, None];
        let mut complete = true;
        for (slot, kind) in TOP_LEVEL.iter().enumerate() {
            match sections.iter_mut().find(|(k, ..)| k == kind) {
                Some((_, entry, evaluated)) => {
                    spans.insert(kind.spec().json_path, entry.span);
                    found[slot] = evaluated.take();
                    complete &= found[slot].is_some();
                }
                None if unknown_sections => complete = false,
                None => {
                    let d = Diagnostic::error(
                        Code::E0301,
                        at,
                        format!("the rules have no `{}` section", kind.name()),
                    )
                    .with_hint(format!(
                        "add `{} {{ … }}`: {}",
                        kind.name(),
                        kind.spec().meaning
                    ));
                    self.emit(module, d);
                    complete = false;
                }
            }
        }
        let [Some(block), Some(pattern), Some(layout)] = found else {
            return (None, spans);
        };
        if !complete {
            return (None, spans);
        }
        let rep = self.lower(module, &block, &pattern, &layout, &mut spans);
        (rep, spans)
    }

    fn unknown_section(&mut self, module: ModuleId, entry: &Entry, found: Option<SectionKind>) {
        let key = &entry.key;
        let mut d = match found {
            Some(kind) => Diagnostic::error(
                Code::E0101,
                key.span,
                format!(
                    "`{}` goes inside `{}`",
                    key.text,
                    kind.spec().parent.map_or("", SectionKind::name)
                ),
            )
            .with_hint("or name it to make it a definition: `edge NAME { … }`"),
            None => Diagnostic::error(Code::E0101, key.span, format!("`{}` is not a section", key.text)),
        };
        if found.is_none() {
            if let Some(fix) = replacement(key, TOP_LEVEL.iter().map(|k| k.name())) {
                d.fixes.push(fix);
            } else if let Some(field) = schema::FIELDS.iter().find(|f| f.name == key.text.as_str()) {
                d = d.with_hint(format!(
                    "`{}` is a field: it goes inside `{} {{ … }}`",
                    key.text,
                    field.section.name()
                ));
            } else {
                d = d.with_hint("the sections are `block`, `pattern` and `layout`");
            }
        }
        self.emit(module, d);
    }

    /// Reports a required field that was not written; `true` when it is there.
    fn require(&mut self, module: ModuleId, section: &Evaluated, field: &str) -> bool {
        if section.get(field).is_some() || section.written.contains(&field) {
            return true;
        }
        let spec = section.kind.field(field).expect("a field of the table");
        let choices = match spec.ty {
            schema::FieldType::Enum(e) => format!(" ({})", e.list()),
            _ => String::new(),
        };
        let message = match spec.default {
            DefaultRule::RequiredUnless(other) => {
                format!(
                    "the `{}` does not say its `{field}` or `{other}`",
                    section.kind.name()
                )
            }
            _ => format!("the `{}` does not say its `{field}`", section.kind.name()),
        };
        // Point at the section's first line, not the whole block.
        let text = &self.modules[module].text;
        let line_end = crate::source::find_line_break(&text[section.span.start..section.span.end])
            .map_or(section.span.end, |i| section.span.start + i);
        let d = Diagnostic::error(Code::E0301, Span::new(section.span.start, line_end), message)
            .with_hint(format!("add `{field} = …`: {}{choices}", spec.meaning));
        self.emit(module, d);
        false
    }

    /// Lowers the three sections, running every check whose inputs are valid (so one bad
    /// value does not hide an unrelated contradiction); the AsmRep only if everything is.
    fn lower(
        &mut self,
        module: ModuleId,
        block: &Evaluated,
        pattern: &Evaluated,
        layout: &Evaluated,
        spans: &mut RuleSpans,
    ) -> Option<AsmRep> {
        let no_edge = Evaluated::empty(SectionKind::Edge, layout.span);
        let edge = match layout.get("edge").map(|s| &s.value) {
            Some(Typed::Section(edge)) => edge.as_ref(),
            _ => &no_edge,
        };
        let sections = Sections {
            block,
            pattern,
            layout,
            edge,
        };
        record_spans(&sections, spans);
        let mut complete = self.required_are_written(module, &sections);
        let values = self.values(module, &sections);
        complete &= self.contradictions(module, &sections, &values);
        if !complete {
            return None;
        }
        values.asmrep(block)
    }

    /// Reports the required fields not written; `true` when every one is there and every
    /// written value is valid.
    fn required_are_written(&mut self, module: ModuleId, s: &Sections) -> bool {
        let has_unit = s.block.written.contains(&"unit") || self.require(module, s.block, "size");
        let has_bond = self.require(module, s.pattern, "bond");
        let has_align = self.require(module, s.layout, "align");
        let has_anchor = self.require(module, s.layout, "anchor");
        let written_ok = |section: &Evaluated| section.written.iter().all(|w| section.get(w).is_some());
        has_unit
            && has_bond
            && has_align
            && has_anchor
            && [s.block, s.pattern, s.layout, s.edge].into_iter().all(written_ok)
    }

    /// Every value, written or by its default; reports the bond's and the layout line's
    /// contradictions on the way.
    fn values(&mut self, module: ModuleId, s: &Sections) -> Values {
        let size_set = s.block.get("size").or(s.block.get("unit"));
        let size = size_set.and_then(|set| match &set.value {
            Typed::Size(size) => Some(*size),
            Typed::Format(format) => match format.get("size").map(|s| &s.value) {
                Some(Typed::Size(size)) => Some(*size),
                _ => None,
            },
            _ => None,
        });
        let material = match s.block.get("material").map(|s| &s.value) {
            Some(Typed::Text(t)) => Some(t.clone()),
            _ => None,
        };

        let bond = enum_of(s.pattern, "bond");
        let offset = match bond {
            Some(bond) => self.implied_ratio(module, s.pattern, bond, "offset"),
            None => None,
        };
        let head_joint = length_or(s.pattern, "head_joint");
        let bed_joint = length_or(s.pattern, "bed_joint");

        let align = enum_of(s.layout, "align");
        let anchor = enum_of(s.layout, "anchor");
        let mode = match (s.layout.get("mode").map(|s| &s.value), align) {
            (Some(Typed::Enum(v)), _) => Some(v.name),
            (_, Some(align)) => match implied(align, "mode") {
                Some(Literal::Enum(name)) => Some(name),
                _ => None,
            },
            _ => None,
        };
        let shift = length_or(s.layout, "shift");
        let opening = match s.layout.get("opening") {
            Some(
                set @ Set {
                    value: Typed::Text(t),
                    ..
                },
            ) => {
                if let Some(align) = align.filter(|a| a.name != "opening_center") {
                    self.opening_without_opening_center(module, s.layout, set, align);
                }
                Some(t.clone())
            }
            _ => None,
        };
        let edge = edge_values(s.edge, size.map(|[l, _, _]| l), head_joint);
        Values {
            size,
            material,
            bond,
            offset,
            head_joint,
            bed_joint,
            align,
            anchor,
            mode,
            shift,
            opening,
            edge,
        }
    }

    /// Reports the head joint outside its range, an `absorb` the range cannot take and a
    /// minimum cut longer than the unit; `true` when there is none.
    fn contradictions(&mut self, module: ModuleId, s: &Sections, v: &Values) -> bool {
        let mut none = true;
        let edge = &v.edge;
        if let (Some(head), Some((min, max))) = (v.head_joint, edge.joint_range) {
            if head < min || head > max {
                none = false;
                self.head_joint_outside_range(module, s.pattern, s.edge, s.layout, head, (min, max));
            } else if let (Some(absorb), Some(slack), Some(set)) =
                (edge.absorb, edge.slack, s.edge.get("absorb"))
            {
                if absorb > slack {
                    none = false;
                    self.absorb_too_large(module, s.pattern, s.edge, set, (absorb, slack, head, max));
                }
            }
        }
        let size_set = s.block.get("size").or(s.block.get("unit"));
        if let (Some(min_cut), Some([length, _, _]), Some(set), Some(size_set)) =
            (edge.min_cut, v.size, s.edge.get("min_cut"), size_set)
        {
            if min_cut > length {
                none = false;
                let d = Diagnostic::error(
                    Code::E0307,
                    set.span,
                    format!("the minimum cut of {min_cut} mm is longer than the unit ({length} mm)"),
                )
                .with_label(size_set.span, "the unit is set here")
                .with_hint("a cut is a piece of one unit: make the minimum cut shorter than the unit");
                self.emit(module, d);
            }
        }
        none
    }

    fn opening_without_opening_center(
        &mut self,
        module: ModuleId,
        layout: &Evaluated,
        set: &Set,
        align: &EnumValue,
    ) {
        let text = &self.modules[module].text;
        let mut d = Diagnostic::warning(
            Code::W0301,
            set.span,
            format!(
                "`opening` only matters with `align = opening_center`, not `{}`",
                align.name
            ),
        );
        if !set.inherited {
            d = d.with_fix(
                "remove the line",
                vec![Edit {
                    span: line_span(text, set.span),
                    text: String::new(),
                }],
            );
        }
        if let Some(align_set) = layout.get("align") {
            d = d.with_label(align_set.span, "the layout line is set here");
        }
        self.emit(module, d);
    }

    fn head_joint_outside_range(
        &mut self,
        module: ModuleId,
        pattern: &Evaluated,
        edge: &Evaluated,
        layout: &Evaluated,
        head: Rational,
        (min, max): (Rational, Rational),
    ) {
        let head_set = pattern.get("head_joint");
        let range_set = edge.get("joint_range");
        let primary = range_set.or(head_set).map_or(layout.span, |s| s.span);
        let mut d = Diagnostic::error(
            Code::E0306,
            primary,
            format!("the head joint of {head} mm is outside the joint range {min} mm .. {max} mm"),
        )
        .with_hint(
            "every head joint must stay inside the joint range: widen the range or change the head joint",
        );
        if let (Some(head_set), Some(_)) = (head_set, range_set) {
            d = d.with_label(head_set.span, "head joint set here");
        }
        self.emit(module, d);
    }

    fn absorb_too_large(
        &mut self,
        module: ModuleId,
        pattern: &Evaluated,
        edge: &Evaluated,
        set: &Set,
        (absorb, slack, head, max): (Rational, Rational, Rational, Rational),
    ) {
        let mut d = Diagnostic::error(
            Code::E0308,
            set.span,
            format!(
                "absorbing {absorb} mm needs more than the joint range allows: the two head joints nearest a wall end can take {slack} mm together"
            ),
        )
        .with_hint(format!(
            "each of the two joints may widen from {head} mm to at most {max} mm; lower `absorb` or raise the joint range's maximum"
        ));
        if !set.inherited {
            d = d.with_fix(
                format!("lower `absorb` to {slack} mm"),
                vec![Edit {
                    span: set.value_span,
                    text: format!("{slack} mm"),
                }],
            );
        }
        if let Some(range) = edge.get("joint_range") {
            d = d.with_label(range.span, "joint range set here");
        }
        if let Some(head) = pattern.get("head_joint") {
            d = d.with_label(head.span, "head joint set here");
        }
        self.emit(module, d);
    }

    /// A ratio field whose default comes from an enum value, with the value's contradictions.
    fn implied_ratio(
        &mut self,
        module: ModuleId,
        section: &Evaluated,
        by: &'static EnumValue,
        field: &str,
    ) -> Option<Rational> {
        let implied_value = implied(by, field).and_then(Literal::rational);
        let Some(set) = section.get(field) else {
            return implied_value;
        };
        let Typed::Ratio(value) = set.value else {
            return None;
        };
        let by_field = section
            .fields
            .iter()
            .find(|s| matches!(s.value, Typed::Enum(v) if std::ptr::eq(v, by)));
        if let (true, Some(expected)) = (by.fixes.contains(&field), implied_value) {
            if value != expected {
                let literal = implied(by, field).map(Literal::to_asm).unwrap_or_default();
                let written = match value.denom() {
                    1 => value.numer().to_string(),
                    d => format!("{}/{d}", value.numer()),
                };
                let mut d = Diagnostic::error(
                    Code::E0305,
                    set.value_span,
                    format!("a {} bond has {field} {literal}, not {written}", by.name),
                )
                .with_hint(format!("{}: {}", by.name, by.meaning));
                if !set.inherited {
                    d = d.with_fix(
                        format!("set {field} to {literal}"),
                        vec![Edit {
                            span: set.value_span,
                            text: literal.clone(),
                        }],
                    );
                }
                if let Some(b) = by_field {
                    d = d.with_label(b.span, "the bond is set here");
                }
                self.emit(module, d);
                return None;
            }
        }
        for (name, literal, why) in by.discourages {
            if *name == field && literal.rational() == Some(value) {
                let mut d = Diagnostic::warning(
                    Code::W0302,
                    set.value_span,
                    format!("{field} {} with a {} bond", literal.to_asm(), by.name),
                )
                .with_hint(*why);
                if let Some(b) = by_field {
                    d = d.with_label(b.span, "the bond is set here");
                }
                self.emit(module, d);
            }
        }
        Some(value)
    }
}

/// The sections lowered together; `edge` is empty when the layout has none.
struct Sections<'a> {
    block: &'a Evaluated,
    pattern: &'a Evaluated,
    layout: &'a Evaluated,
    edge: &'a Evaluated,
}

/// Records where each written field is, for the compiler's diagnostics.
fn record_spans(s: &Sections, spans: &mut RuleSpans) {
    for section in [s.block, s.pattern, s.layout, s.edge] {
        for set in &section.fields {
            for path in set.field.json_paths {
                spans.insert(*path, set.span);
            }
        }
    }
}

/// Every lowered value; `None` where it is invalid, or missing without a default.
struct Values {
    size: Option<[Rational; 3]>,
    material: Option<String>,
    bond: Option<&'static EnumValue>,
    offset: Option<Rational>,
    head_joint: Option<Rational>,
    bed_joint: Option<Rational>,
    align: Option<&'static EnumValue>,
    anchor: Option<&'static EnumValue>,
    mode: Option<&'static str>,
    shift: Option<Rational>,
    opening: Option<String>,
    edge: EdgeValues,
}

impl Values {
    fn asmrep(self, block: &Evaluated) -> Option<AsmRep> {
        let [length, width, height] = self.size?;
        let (range_min, range_max) = self.edge.joint_range?;
        Some(AsmRep {
            format: ASMREP_FORMAT.into(),
            length_unit: asmrep::LengthUnit::Millimetre,
            block: asmrep::Block {
                format: block.format.clone(),
                length: length.to_f64(),
                width: width.to_f64(),
                height: height.to_f64(),
                material: self.material,
            },
            pattern: asmrep::Pattern {
                bond: from_name(self.bond?.name)?,
                offset: self.offset?.to_f64(),
                head_joint: self.head_joint?.to_f64(),
                bed_joint: self.bed_joint?.to_f64(),
            },
            layout: asmrep::Layout {
                align: from_name(self.align?.name)?,
                opening: self.opening,
                anchor: from_name(self.anchor?.name)?,
                mode: from_name(self.mode?)?,
                shift: self.shift?.to_f64(),
                edge: asmrep::Edge {
                    min_cut: self.edge.min_cut?.to_f64(),
                    joint_range: asmrep::LengthRange {
                        min: range_min.to_f64(),
                        max: range_max.to_f64(),
                    },
                    absorb: self.edge.absorb?.to_f64(),
                },
            },
        })
    }
}

/// The edge policy's values, written or computed by the table's rule.
struct EdgeValues {
    min_cut: Option<Rational>,
    joint_range: Option<(Rational, Rational)>,
    /// What the head joints nearest a wall end can take together.
    slack: Option<Rational>,
    absorb: Option<Rational>,
}

fn edge_values(edge: &Evaluated, unit_length: Option<Rational>, head_joint: Option<Rational>) -> EdgeValues {
    let not_below_zero = |v: Rational| if v.is_negative() { Rational::ZERO } else { v };
    let min_cut = match (edge.get("min_cut").map(|s| &s.value), computed(edge, "min_cut")) {
        (Some(Typed::Length(v)), _) => Some(*v),
        (_, Computed::ShareOfUnitLength(share)) => unit_length.and_then(|l| l.checked_mul(share.rational()?)),
        _ => None,
    };
    let joint_range = match (
        edge.get("joint_range").map(|s| &s.value),
        computed(edge, "joint_range"),
    ) {
        (Some(Typed::Range(a, b)), _) => Some((*a, *b)),
        (_, Computed::AroundHeadJoint { below, above }) => head_joint.and_then(|head| {
            let min = not_below_zero(head.checked_sub(below.rational()?)?);
            Some((min, head.checked_add(above.rational()?)?))
        }),
        _ => None,
    };
    let slack = match (head_joint, joint_range) {
        (Some(head), Some((_, max))) => max
            .checked_sub(head)
            .and_then(|d| d.checked_mul(Rational::integer(schema::ABSORB_JOINTS))),
        _ => None,
    };
    let absorb = match (edge.get("absorb").map(|s| &s.value), computed(edge, "absorb")) {
        (Some(Typed::Length(v)), _) => Some(*v),
        (_, Computed::CappedByJointRange(most)) => {
            slack.and_then(|slack| Some(not_below_zero(most.rational()?.min(slack))))
        }
        _ => None,
    };
    EdgeValues {
        min_cut,
        joint_range,
        slack,
        absorb,
    }
}

/// The table's rule for the computed default of `field`.
fn computed(section: &Evaluated, field: &str) -> Computed {
    match section.kind.field(field).map(|f| f.default) {
        Some(DefaultRule::Computed(rule)) => rule,
        _ => unreachable!("the table computes the default of `{field}`"),
    }
}

fn implied(value: &EnumValue, field: &str) -> Option<Literal> {
    value
        .implies
        .iter()
        .find(|(name, _)| *name == field)
        .map(|(_, lit)| *lit)
}

fn enum_of(section: &Evaluated, field: &str) -> Option<&'static EnumValue> {
    match section.get(field).map(|s| &s.value) {
        Some(Typed::Enum(v)) => Some(v),
        _ => None,
    }
}

/// A length field, or its default from the table.
fn length_or(section: &Evaluated, field: &str) -> Option<Rational> {
    match section.get(field).map(|s| &s.value) {
        Some(Typed::Length(v)) => Some(*v),
        Some(_) => None,
        None => match section.kind.field(field)?.default {
            DefaultRule::Value(literal) => literal.rational(),
            _ => None,
        },
    }
}

/// The AsmRep enum variant of a table value: the serde name is the value's name.
fn from_name<T: serde::de::DeserializeOwned>(name: &str) -> Option<T> {
    serde_json::from_value(serde_json::Value::String(name.into())).ok()
}
