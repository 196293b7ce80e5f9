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
        let mut found: Vec<(SectionKind, Evaluated)> = Vec::new();
        let mut complete = true;
        for kind in SectionKind::top_level() {
            match sections.iter_mut().find(|(k, ..)| *k == kind) {
                Some((_, entry, evaluated)) => {
                    spans.insert(kind.spec().json_path, entry.span);
                    match evaluated.take() {
                        Some(evaluated) => found.push((kind, evaluated)),
                        None => complete = false,
                    }
                }
                // Left out, an optional section has the defaults of its fields.
                None if !kind.spec().required => found.push((kind, Evaluated::empty(kind, at))),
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
        if !complete {
            return (None, spans);
        }
        let section = |kind| {
            found
                .iter()
                .find(|(k, _)| *k == kind)
                .map(|(_, e)| e)
                .expect("every top-level section was found or reported")
        };
        let layout = section(SectionKind::Layout);
        let (no_edge, no_gauge) = (
            Evaluated::empty(SectionKind::Edge, layout.span),
            Evaluated::empty(SectionKind::Gauge, layout.span),
        );
        let sections = Sections {
            block: section(SectionKind::Block),
            pattern: section(SectionKind::Pattern),
            layout,
            edge: nested(layout, "edge", &no_edge),
            gauge: nested(layout, "gauge", &no_gauge),
            lintel: section(SectionKind::Lintel),
            sequence: section(SectionKind::Sequence),
        };
        let rep = self.lower(module, &sections, &mut spans);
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
            .with_hint(format!(
                "or name it to make it a definition: `{} NAME {{ … }}`",
                key.text
            )),
            None => Diagnostic::error(Code::E0101, key.span, format!("`{}` is not a section", key.text)),
        };
        if found.is_none() {
            if let Some(fix) = replacement(key, SectionKind::top_level().map(SectionKind::name)) {
                d.fixes.push(fix);
            } else if let Some(field) = schema::FIELDS.iter().find(|f| f.name == key.text.as_str()) {
                d = d.with_hint(format!(
                    "`{}` is a field: it goes inside `{} {{ … }}`",
                    key.text,
                    field.section.name()
                ));
            } else {
                let names = SectionKind::top_level().map(|k| format!("`{}`", k.name()));
                d = d.with_hint(format!("the sections are {}", schema::words(names, "and")));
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
        let d = Diagnostic::error(Code::E0301, self.first_line(module, section.span), message)
            .with_hint(format!("add `{field} = …`: {}{choices}", spec.meaning));
        self.emit(module, d);
        false
    }

    /// The first line of a section's span: a diagnostic points there, not at the whole block.
    fn first_line(&self, module: ModuleId, span: Span) -> Span {
        let text = &self.modules[module].text;
        let line_end =
            crate::source::find_line_break(&text[span.start..span.end]).map_or(span.end, |i| span.start + i);
        Span::new(span.start, line_end)
    }

    /// Lowers the sections, running every check whose inputs are valid (so one bad value
    /// does not hide an unrelated contradiction); the AsmRep only if everything is.
    fn lower(&mut self, module: ModuleId, sections: &Sections, spans: &mut RuleSpans) -> Option<AsmRep> {
        record_spans(sections, spans);
        let mut complete = self.required_are_written(module, sections);
        let values = self.values(module, sections);
        complete &= self.contradictions(module, sections, &values);
        if !complete {
            return None;
        }
        values.asmrep(sections.block)
    }

    /// Reports the required fields not written; `true` when every one is there and every
    /// written value is valid.
    fn required_are_written(&mut self, module: ModuleId, s: &Sections) -> bool {
        let has_unit = s.block.written.contains(&"unit") || self.require(module, s.block, "size");
        let has_bond = self.require(module, s.pattern, "bond");
        let has_align = self.require(module, s.layout, "align");
        let has_anchor = self.require(module, s.layout, "anchor");
        let written_ok = |section: &Evaluated| section.written.iter().all(|w| section.get(w).is_some());
        let mut courses_ok = true;
        for course in sections_of(s.pattern, "course") {
            courses_ok &= self.require(module, course, "lay") && written_ok(course);
        }
        has_unit && has_bond && has_align && has_anchor && courses_ok && s.all().into_iter().all(written_ok)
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
        let material = text_of(s.block, "material");

        let bond = enum_of(s.pattern, "bond");
        let offset = match bond {
            // Written, it is warned of and has no effect: the courses give the shifts.
            Some(bond) if excludes(bond, "offset") => implied(bond, "offset").and_then(Literal::rational),
            Some(bond) => self.implied_ratio(module, s.pattern, bond, "offset"),
            None => None,
        };
        let courses = match bond {
            Some(bond) => self.courses(module, s.pattern, bond),
            None => None,
        };
        let head_joint = number_or(s.pattern, "head_joint");
        let bed_joint = number_or(s.pattern, "bed_joint");
        let overlap = share_of_unit_or(s.pattern, "overlap", size);
        let collar_joint = joint_or(s.pattern, "collar_joint");
        for section in s.all() {
            self.excluded_fields(module, section);
        }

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
        let shift = number_or(s.layout, "shift");
        let junction = enum_or(s.layout, "junction");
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
        Values {
            size,
            material,
            bond,
            offset,
            head_joint,
            bed_joint,
            overlap,
            courses,
            collar_joint,
            align,
            anchor,
            mode,
            shift,
            junction,
            opening,
            edge: edge_values(s.edge, size, s.pattern),
            gauge: GaugeValues {
                bed_joint_range: joint_range_or(s.gauge, "bed_joint_range", s.pattern),
                levelling: enum_or(s.gauge, "levelling"),
                levelling_min: share_of_unit_or(s.gauge, "levelling_min", size),
                tolerance: number_or(s.gauge, "tolerance"),
                top: enum_or(s.gauge, "top"),
                rake: enum_or(s.gauge, "rake"),
            },
            lintel: LintelValues {
                courses: count_or(s.lintel, "courses"),
                bearing: number_or(s.lintel, "bearing"),
                material: text_of(s.lintel, "material"),
            },
            sequence: SequenceValues {
                strategy: enum_or(s.sequence, "strategy"),
                reach: number_or(s.sequence, "reach"),
                lead: count_or(s.sequence, "lead"),
            },
        }
    }

    /// Reports a joint outside its range, an `absorb` the range cannot take, a minimum cut
    /// or levelling course longer than the unit and a bond that cannot give the overlap;
    /// `true` when there is none.
    fn contradictions(&mut self, module: ModuleId, s: &Sections, v: &Values) -> bool {
        let mut none = true;
        let edge = &v.edge;
        if let (Some(head), Some(range)) = (v.head_joint, edge.joint_range) {
            if !self.joint_in_range(module, Code::E0306, s, s.edge, "joint_range", (head, range)) {
                none = false;
            } else if let (Some(absorb), Some(slack), Some(set)) =
                (edge.absorb, edge.slack, s.edge.get("absorb"))
            {
                if absorb > slack {
                    none = false;
                    let max = range.1;
                    self.absorb_too_large(module, s.pattern, s.edge, set, (absorb, slack, head, max));
                }
            }
        }
        if let (Some(bed), Some(range)) = (v.bed_joint, v.gauge.bed_joint_range) {
            none &= self.joint_in_range(module, Code::E0311, s, s.gauge, "bed_joint_range", (bed, range));
        }
        let size_set = s.block.get("size").or(s.block.get("unit"));
        if let (Some([length, _, height]), Some(size_set)) = (v.size, size_set) {
            // A cut and a levelling course are pieces of one unit.
            let pieces = [
                (
                    Code::E0307,
                    s.edge.get("min_cut"),
                    edge.min_cut,
                    length,
                    "the minimum cut of",
                    "longer",
                    "a cut is a piece of one unit: make the minimum cut shorter than the unit",
                ),
                (
                    Code::E0312,
                    s.gauge.get("levelling_min"),
                    v.gauge.levelling_min,
                    height,
                    "the lowest levelling course of",
                    "higher",
                    "a levelling course is a unit cut to height: make `levelling_min` lower than the unit",
                ),
            ];
            for (code, set, value, most, what, longer, hint) in pieces {
                if let (Some(set), Some(value)) = (set, value) {
                    if value > most {
                        none = false;
                        let d = Diagnostic::error(
                            code,
                            set.span,
                            format!("{what} {value} mm is {longer} than the unit ({most} mm)"),
                        )
                        .with_label(size_set.span, "the unit is set here")
                        .with_hint(hint);
                        self.emit(module, d);
                    }
                }
            }
        }
        none &= self.bond_gives_the_overlap(module, s, v);
        none
    }

    /// Reports `joint` (the pattern's joint that `section.field`'s default is computed
    /// around) outside that range; `true` when it is inside.
    fn joint_in_range(
        &mut self,
        module: ModuleId,
        code: Code,
        s: &Sections,
        section: &Evaluated,
        field: &str,
        (joint, (min, max)): (Rational, (Rational, Rational)),
    ) -> bool {
        if min <= joint && joint <= max {
            return true;
        }
        let Computed::AroundJoint {
            joint: joint_field, ..
        } = computed(section, field)
        else {
            unreachable!("a joint range's default is computed around its joint")
        };
        let (joint_words, range_words) = (joint_field.replace('_', " "), field.replace('_', " "));
        let joint_set = s.pattern.get(joint_field);
        let range_set = section.get(field);
        let primary = range_set.or(joint_set).map_or(s.layout.span, |s| s.span);
        let mut d = Diagnostic::error(
            code,
            primary,
            format!("the {joint_words} of {joint} mm is outside the {range_words} {min} mm .. {max} mm"),
        )
        .with_hint(format!(
            "every {joint_words} must stay inside the {range_words}: widen the range or change the {joint_words}"
        ));
        if let (Some(joint_set), Some(_)) = (joint_set, range_set) {
            d = d.with_label(joint_set.span, format!("{joint_words} set here"));
        }
        self.emit(module, d);
        false
    }

    /// Reports a bond whose offset puts the head joints of adjacent courses closer than the
    /// overlap (E0310); `true` when it does not, or a value it needs is not valid.
    fn bond_gives_the_overlap(&mut self, module: ModuleId, s: &Sections, v: &Values) -> bool {
        let (Some(bond), Some(offset), Some(overlap), Some(size), Some(head)) =
            (v.bond, v.offset, v.overlap, v.size, v.head_joint)
        else {
            return true;
        };
        // Without an offset the courses' shifts are the compiler's to lay with the overlap.
        if excludes(bond, "overlap") || excludes(bond, "offset") {
            return true;
        }
        let one = Rational::integer(1);
        let half = Rational::new(1, 2).expect("a ratio");
        // Course c is shifted by frac(c·α) of a module: the head joints of adjacent courses
        // are frac(α) of a module apart one way, 1 − frac(α) the other.
        let (Some(module_x), Some(other_way)) = (size[0].checked_add(head), one.checked_sub(offset)) else {
            return true;
        };
        let (Some(apart), Some(most)) = (
            offset.min(other_way).checked_mul(module_x),
            module_x.checked_mul(half),
        ) else {
            return true;
        };
        if apart >= overlap {
            return true;
        }
        let codes: Vec<String> = schema::OVERLAP_CODES
            .iter()
            .filter_map(|(code, rule)| Some(format!("{code} {} mm", rule.of_unit(size)?)))
            .collect();
        let smaller = format!(
            "write a smaller `overlap` if the code you build to allows one (for this unit: {})",
            codes.join(", ")
        );
        let larger = match overlap.checked_div(module_x) {
            Some(least) if overlap <= most => format!(
                "lay a larger offset (at least {}; 1/2 puts them {most} mm apart), or ",
                fraction(least)
            ),
            _ => format!("no offset puts them more than half a module ({most} mm) apart: "),
        };
        let offset_set = s.pattern.get("offset");
        let bond_set = s.pattern.get("bond");
        let primary = offset_set
            .map(|set| set.value_span)
            .or(bond_set.map(|set| set.span))
            .unwrap_or(s.pattern.span);
        let mut d = Diagnostic::error(
            Code::E0310,
            primary,
            format!(
                "a {} bond with offset {} puts the head joints of adjacent courses {apart} mm apart, less than the overlap of {overlap} mm",
                bond.name,
                fraction(offset)
            ),
        )
        .with_hint(format!("{larger}{smaller}"));
        if let (Some(_), Some(bond_set)) = (offset_set, bond_set) {
            d = d.with_label(bond_set.span, "the bond is set here");
        }
        if let Some(overlap_set) = s.pattern.get("overlap") {
            d = d.with_label(overlap_set.span, "the overlap is set here");
        }
        self.emit(module, d);
        false
    }

    /// Warns of each field written that an enum value of its section excludes (`overlap`
    /// with a stack bond).
    fn excluded_fields(&mut self, module: ModuleId, section: &Evaluated) {
        for by in &section.fields {
            let (Typed::Enum(value), schema::FieldType::Enum(spec)) = (&by.value, by.field.ty) else {
                continue;
            };
            let spec = spec.name;
            for (name, why) in value.excludes {
                let Some(set) = section.get(name) else { continue };
                let mut d = Diagnostic::warning(
                    Code::W0303,
                    set.span,
                    format!("{name} does not apply to a {} {spec}", value.name),
                )
                .with_label(by.span, format!("the {spec} is set here"))
                .with_hint(format!("a {} {spec}: {why}", value.name));
                if !set.inherited {
                    let text = &self.modules[module].text;
                    d = d.with_fix(
                        "remove the line",
                        vec![Edit {
                            span: line_span(text, set.span),
                            text: String::new(),
                        }],
                    );
                }
                self.emit(module, d);
            }
        }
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

    /// The bond's courses: the `course` sections of the pattern (written or from its base), else
    /// for a named bond with headers those of its definition `std::bonds::NAME`; reports
    /// courses a stretcher bond cannot have and a custom bond without them. `None` when they
    /// are not valid.
    fn courses(
        &mut self,
        module: ModuleId,
        pattern: &Evaluated,
        by: &'static EnumValue,
    ) -> Option<Vec<asmrep::Course>> {
        let bond: asmrep::Bond = from_name(by.name)?;
        let first = pattern.get_all("course").next();
        let bond_set = pattern.get("bond");
        match first {
            Some(course) if bond.is_stretcher_only() => {
                let mut d = Diagnostic::error(
                    Code::E0314,
                    self.first_line(module, course.span),
                    format!("a {} bond has no courses of its own", by.name),
                )
                .with_hint(format!(
                    "{}: {}; a bond of the courses written here is `bond = custom`",
                    by.name, by.meaning
                ));
                if let Some(bond_set) = bond_set {
                    d = d.with_label(bond_set.span, "the bond is set here");
                    if !bond_set.inherited {
                        d = d.with_fix(
                            "write `bond = custom`",
                            vec![Edit {
                                span: bond_set.value_span,
                                text: "custom".into(),
                            }],
                        );
                    }
                }
                self.emit(module, d);
                None
            }
            Some(_) => courses_of(pattern),
            None if bond.is_stretcher_only() => Some(Vec::new()),
            None if bond == asmrep::Bond::Custom => {
                let primary = bond_set.map_or(pattern.span, |set| set.span);
                let d = Diagnostic::error(Code::E0313, primary, "a custom bond needs its courses")
                    .with_hint(
                        "add a `course { lay = … }` section for each course, course 0 first (`lay` is `stretcher`, `header` or `flemish`, with `shift` and `closer` if need be), or name a bond that has its courses: `header`, `english`, `english_cross`, `dutch` or `flemish`",
                    );
                self.emit(module, d);
                None
            }
            None => {
                let def = self.std_definition("bonds", by.name, SectionKind::Pattern)?;
                courses_of(&self.definition(def)?)
            }
        }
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
                let written = fraction(value);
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

/// The sections lowered together; a nested section the layout does not have is empty.
struct Sections<'a> {
    block: &'a Evaluated,
    pattern: &'a Evaluated,
    layout: &'a Evaluated,
    edge: &'a Evaluated,
    gauge: &'a Evaluated,
    lintel: &'a Evaluated,
    sequence: &'a Evaluated,
}

impl<'a> Sections<'a> {
    fn all(&self) -> [&'a Evaluated; 7] {
        [
            self.block,
            self.pattern,
            self.layout,
            self.edge,
            self.gauge,
            self.lintel,
            self.sequence,
        ]
    }
}

/// The nested section `field` of the layout, or `none` when the layout does not write it.
fn nested<'a>(layout: &'a Evaluated, field: &str, none: &'a Evaluated) -> &'a Evaluated {
    match layout.get(field).map(|s| &s.value) {
        Some(Typed::Section(section)) => section.as_ref(),
        _ => none,
    }
}

/// Records where each written field is, for the compiler's diagnostics.
fn record_spans(s: &Sections, spans: &mut RuleSpans) {
    for section in s.all() {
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
    overlap: Option<Rational>,
    courses: Option<Vec<asmrep::Course>>,
    collar_joint: Option<Rational>,
    align: Option<&'static EnumValue>,
    anchor: Option<&'static EnumValue>,
    mode: Option<&'static str>,
    shift: Option<Rational>,
    junction: Option<&'static str>,
    opening: Option<String>,
    edge: EdgeValues,
    gauge: GaugeValues,
    lintel: LintelValues,
    sequence: SequenceValues,
}

impl Values {
    fn asmrep(self, block: &Evaluated) -> Option<AsmRep> {
        let [length, width, height] = self.size?;
        let range = |(min, max): (Rational, Rational)| asmrep::LengthRange {
            min: min.to_f64(),
            max: max.to_f64(),
        };
        let (edge, gauge, lintel, sequence) = (self.edge, self.gauge, self.lintel, self.sequence);
        let courses = self.courses?;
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
                overlap: self.overlap?.to_f64(),
                collar_joint: if courses.is_empty() {
                    None
                } else {
                    Some(self.collar_joint?.to_f64())
                },
                courses,
            },
            layout: asmrep::Layout {
                align: from_name(self.align?.name)?,
                opening: self.opening,
                anchor: from_name(self.anchor?.name)?,
                mode: from_name(self.mode?)?,
                shift: self.shift?.to_f64(),
                edge: asmrep::Edge {
                    min_cut: edge.min_cut?.to_f64(),
                    joint_range: range(edge.joint_range?),
                    absorb: edge.absorb?.to_f64(),
                    narrow_pier: from_name(edge.narrow_pier?)?,
                },
                gauge: asmrep::Gauge {
                    bed_joint_range: range(gauge.bed_joint_range?),
                    levelling: from_name(gauge.levelling?)?,
                    levelling_min: gauge.levelling_min?.to_f64(),
                    tolerance: gauge.tolerance?.to_f64(),
                    top: from_name(gauge.top?)?,
                    rake: from_name(gauge.rake?)?,
                },
                junction: from_name(self.junction?)?,
            },
            lintel: asmrep::Lintel {
                courses: lintel.courses?,
                bearing: lintel.bearing?.to_f64(),
                material: lintel.material,
            },
            sequence: asmrep::Sequence {
                strategy: from_name(sequence.strategy?)?,
                reach: sequence.reach?.to_f64(),
                lead: sequence.lead?,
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
    narrow_pier: Option<&'static str>,
}

fn edge_values(edge: &Evaluated, size: Option<[Rational; 3]>, pattern: &Evaluated) -> EdgeValues {
    let joint_range = joint_range_or(edge, "joint_range", pattern);
    let slack = match (number_or(pattern, "head_joint"), joint_range) {
        (Some(head), Some((_, max))) => max
            .checked_sub(head)
            .and_then(|d| d.checked_mul(Rational::integer(schema::ABSORB_JOINTS))),
        _ => None,
    };
    let absorb = match (given(edge, "absorb"), computed(edge, "absorb")) {
        (Some(Some(Typed::Length(v))), _) => Some(*v),
        (Some(None), Computed::CappedByJointRange(most)) => {
            slack.and_then(|slack| Some(not_below_zero(most.rational()?.min(slack))))
        }
        _ => None,
    };
    EdgeValues {
        min_cut: share_of_unit_or(edge, "min_cut", size),
        joint_range,
        slack,
        absorb,
        narrow_pier: enum_or(edge, "narrow_pier"),
    }
}

/// The gauge rod's values, written or by their defaults.
struct GaugeValues {
    bed_joint_range: Option<(Rational, Rational)>,
    levelling: Option<&'static str>,
    levelling_min: Option<Rational>,
    tolerance: Option<Rational>,
    top: Option<&'static str>,
    rake: Option<&'static str>,
}

/// The laying order's values, written or by their defaults.
struct SequenceValues {
    strategy: Option<&'static str>,
    reach: Option<Rational>,
    lead: Option<u32>,
}

/// The lintel's values, written or by their defaults.
struct LintelValues {
    courses: Option<u32>,
    bearing: Option<Rational>,
    material: Option<String>,
}

fn not_below_zero(v: Rational) -> Rational {
    if v.is_negative() {
        Rational::ZERO
    } else {
        v
    }
}

/// What is given for `field`: `Some(Some(value))` written (or brought by a preset),
/// `Some(None)` not written, `None` written but not valid (and reported), so that no
/// default stands in for it.
fn given<'s>(section: &'s Evaluated, field: &str) -> Option<Option<&'s Typed>> {
    match section.get(field) {
        Some(set) => Some(Some(&set.value)),
        None if section.written.contains(&field) => None,
        None => Some(None),
    }
}

/// A length field, or its default by the table's share of the unit (`min_cut`, `overlap`,
/// `levelling_min`).
fn share_of_unit_or(section: &Evaluated, field: &str, size: Option<[Rational; 3]>) -> Option<Rational> {
    match given(section, field)? {
        Some(Typed::Length(v)) => Some(*v),
        Some(_) => None,
        None => computed(section, field).of_unit(size?),
    }
}

/// A range field, or its default around the pattern's joint that the table names
/// (`joint_range` around the head joint, `bed_joint_range` around the bed joint).
fn joint_range_or(section: &Evaluated, field: &str, pattern: &Evaluated) -> Option<(Rational, Rational)> {
    match (given(section, field)?, computed(section, field)) {
        (Some(Typed::Range(a, b)), _) => Some((*a, *b)),
        (None, Computed::AroundJoint { joint, below, above }) => {
            let joint = number_or(pattern, joint)?;
            let min = not_below_zero(joint.checked_sub(below.rational()?)?);
            Some((min, joint.checked_add(above.rational()?)?))
        }
        _ => None,
    }
}

/// The table's rule for the computed default of `field`.
fn computed(section: &Evaluated, field: &str) -> Computed {
    match section.kind.field(field).map(|f| f.default) {
        Some(DefaultRule::Computed(rule)) => rule,
        _ => unreachable!("the table computes the default of `{field}`"),
    }
}

/// The courses of the stdlib bond `std::bonds::NAME`, as a rule file naming it lowers them;
/// none if it has none (or there is no such bond).
pub(super) fn std_bond_courses(name: &str) -> Vec<asmrep::Course> {
    let mut checker = Checker::new(&super::StdlibOnly);
    checker
        .std_definition("bonds", name, SectionKind::Pattern)
        .and_then(|def| courses_of(&checker.definition(def)?))
        .unwrap_or_default()
}

/// Whether `value` says that `field` of its section does not apply (`overlap` to a stack bond).
fn excludes(value: &EnumValue, field: &str) -> bool {
    value.excludes.iter().any(|(name, _)| *name == field)
}

/// The sections a repeated field holds (the pattern's `course`s).
fn sections_of<'s>(section: &'s Evaluated, field: &'s str) -> impl Iterator<Item = &'s Evaluated> + 's {
    section.get_all(field).filter_map(|set| match &set.value {
        Typed::Section(inner) => Some(inner.as_ref()),
        _ => None,
    })
}

/// A pattern's `course` sections as the AsmRep's courses, the shifts exact until here.
fn courses_of(pattern: &Evaluated) -> Option<Vec<asmrep::Course>> {
    sections_of(pattern, "course")
        .map(|course| {
            Some(asmrep::Course {
                lay: from_name(enum_of(course, "lay")?.name)?,
                shift: number_or(course, "shift")?.to_f64(),
                closer: from_name(enum_or(course, "closer")?)?,
            })
        })
        .collect()
}

/// A length field, or its default: the pattern's joint the table names (`collar_joint`).
fn joint_or(pattern: &Evaluated, field: &str) -> Option<Rational> {
    match (given(pattern, field)?, computed(pattern, field)) {
        (Some(Typed::Length(v)), _) => Some(*v),
        (None, Computed::Joint(joint)) => number_or(pattern, joint),
        _ => None,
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

/// A length or ratio field, or its default from the table.
fn number_or(section: &Evaluated, field: &str) -> Option<Rational> {
    match given(section, field)? {
        Some(Typed::Length(v) | Typed::Ratio(v)) => Some(*v),
        Some(_) => None,
        None => default_value(section, field)?.rational(),
    }
}

/// An enum field's value name, or its default from the table.
fn enum_or(section: &Evaluated, field: &str) -> Option<&'static str> {
    match given(section, field)? {
        Some(Typed::Enum(v)) => Some(v.name),
        Some(_) => None,
        None => match default_value(section, field)? {
            Literal::Enum(name) => Some(name),
            _ => None,
        },
    }
}

/// A whole-number field (its bounds checked), or its default from the table.
fn count_or(section: &Evaluated, field: &str) -> Option<u32> {
    let value = match given(section, field)? {
        Some(Typed::Count(v)) => *v,
        Some(_) => return None,
        None => default_value(section, field)?.rational()?,
    };
    u32::try_from(value.numer()).ok().filter(|_| value.denom() == 1)
}

/// A text field; `None` when not given.
fn text_of(section: &Evaluated, field: &str) -> Option<String> {
    match section.get(field).map(|s| &s.value) {
        Some(Typed::Text(t)) => Some(t.clone()),
        _ => None,
    }
}

/// The table's default value of `field`, if it is a constant.
fn default_value(section: &Evaluated, field: &str) -> Option<Literal> {
    match section.kind.field(field)?.default {
        DefaultRule::Value(literal) => Some(literal),
        _ => None,
    }
}

/// A ratio as a fraction (`1/8`, `0`), as the offset is written.
fn fraction(value: Rational) -> String {
    match value.denom() {
        1 => value.numer().to_string(),
        d => format!("{}/{d}", value.numer()),
    }
}

/// The AsmRep enum variant of a table value: the serde name is the value's name.
fn from_name<T: serde::de::DeserializeOwned>(name: &str) -> Option<T> {
    serde_json::from_value(serde_json::Value::String(name.into())).ok()
}
