//! The formatter: one canonical layout, comments kept, idempotent.
//!
//! The layout is the design's sketch: four spaces per level; inside a section the `=` of its
//! facts line up one column after the longest name; a trailing comment starts at column 35
//! ([`COMMENT_COLUMN`] + 1), or three spaces after a longer line; blank lines are kept (one at
//! most) and a section at the top level always has one before it; `x` joins sizes and ` .. `
//! ranges; numbers stay as written (`7-5/8` stays a mixed number), units get their space
//! (`10mm` → `10 mm`). A preset override with a single fact stays on its line
//! (`std::bonds::running with { head_joint = 12 mm }`), longer ones open a block.

use super::lexer::Comment;
use super::number::Rational;
use super::parser::{parse, LANGUAGE_VERSION};
use super::tree::*;
use crate::asmrep::{AsmRep, Course, LengthRange};
use crate::check::schema::{self, SectionKind};
use crate::diagnostic::Diagnostic;

/// 0-based column where trailing comments start.
pub const COMMENT_COLUMN: usize = 34;
/// The least gap between a long line's code and its trailing comment.
const COMMENT_GAP: usize = 3;
const INDENT: &str = "    ";

/// Formats `text` in the canonical layout. Refuses a text with syntax errors (returning
/// them), since a line that did not parse cannot be laid out without guessing.
pub fn format(text: &str) -> Result<String, Vec<Diagnostic>> {
    let (file, diagnostics) = parse(text);
    let errors: Vec<Diagnostic> = diagnostics.into_iter().filter(Diagnostic::is_error).collect();
    if errors.is_empty() {
        Ok(format_file(&file, text))
    } else {
        Err(errors)
    }
}

/// Lays out a parsed file; `text` is the source it was parsed from (for blank lines).
pub fn format_file(file: &File, text: &str) -> String {
    let mut printer = Printer {
        out: String::with_capacity(text.len() + 64),
        text,
        comments: &file.comments,
        next_comment: 0,
        last_end: 0,
        at_start: true,
    };
    if let Some(header) = &file.header {
        let version = header
            .version
            .as_ref()
            .map_or(String::new(), |v| format!(" {}", v.text));
        printer.leading_comments(header.span.start, 0, false);
        printer.line(
            0,
            &format!("asmrep{version}"),
            header
                .version
                .as_ref()
                .map_or(header.span.start + 6, |v| v.span.end),
        );
    }
    // A blank line after the header, around top-level sections, and after the `use` lines.
    let mut previous_was_section = file.header.is_some();
    let mut previous_was_use = false;
    let widths = name_widths(&file.items, text, &file.comments);
    for (item, width) in file.items.iter().zip(widths) {
        let is_section = matches!(item, Item::Entry(e) if e.body.is_some() || is_multiline_value(e, file));
        let is_use = matches!(item, Item::Use(_));
        let blank = previous_was_section || is_section || (previous_was_use && !is_use);
        printer.item(item, 0, width, blank);
        previous_was_section = is_section;
        previous_was_use = is_use;
    }
    printer.leading_comments(text.len(), 0, false);
    printer.out
}

fn is_multiline_value(entry: &Entry, file: &File) -> bool {
    matches!(&entry.value, Some(Value { kind: ValueKind::Preset { overrides, .. }, .. }) if !inline_overrides(overrides, &file.comments))
}

/// A preset's override stays on its line when it is one plain fact without comments.
fn inline_overrides(body: &Body, comments: &[Comment]) -> bool {
    // Comments are in source order: the first one at or after the body's start decides.
    let first_after = comments.partition_point(|c| c.span.start < body.span.start);
    let no_comments = comments
        .get(first_after)
        .is_none_or(|c| c.span.start >= body.span.end);
    no_comments
        && body.items.len() == 1
        && matches!(&body.items[0], Item::Entry(e) if e.body.is_none()
            && !matches!(e.value.as_ref().map(|v| &v.kind), Some(ValueKind::Preset { .. })))
}

fn entry_name(entry: &Entry) -> String {
    match &entry.name {
        Some(name) => format!("{} {}", entry.key.text, name.text),
        None => entry.key.text.to_string(),
    }
}

/// For each item, the width its `=` is aligned to: facts on consecutive lines line up; a
/// blank line, a section or a `use` starts a new group.
fn name_widths(items: &[Item], text: &str, comments: &[Comment]) -> Vec<usize> {
    let one_line_fact = |item: &Item| match item {
        Item::Entry(e) if e.body.is_none() => match &e.value {
            Some(Value {
                kind: ValueKind::Preset { overrides, .. },
                ..
            }) => inline_overrides(overrides, comments),
            _ => true,
        },
        _ => false,
    };
    let mut widths = vec![0; items.len()];
    let mut group_start = 0;
    for i in 0..=items.len() {
        let breaks = i == items.len()
            || !one_line_fact(&items[i])
            || (i > 0 && has_blank_line(text, items[i - 1].span().end, items[i].span().start));
        if breaks {
            let group = group_start..i;
            let width = items[group.clone()]
                .iter()
                .filter_map(|item| match item {
                    Item::Entry(e) => Some(entry_name(e).chars().count()),
                    _ => None,
                })
                .max()
                .unwrap_or(0);
            widths[group].fill(width);
            group_start = if i < items.len() && one_line_fact(&items[i]) {
                i
            } else {
                i + 1
            };
        }
    }
    widths
}

/// Whether an empty line lies between two offsets (the lines they are on do not count).
fn has_blank_line(text: &str, from: usize, to: usize) -> bool {
    let between = &text[from.min(to)..to];
    let mut lines = crate::source::split_lines(between);
    lines.next();
    let mut inner: Vec<&str> = lines.collect();
    inner.pop();
    inner.iter().any(|line| line.trim().is_empty())
}

struct Printer<'a> {
    out: String,
    text: &'a str,
    comments: &'a [Comment],
    next_comment: usize,
    /// Source offset of the end of the last thing printed, to see blank lines in the source.
    last_end: usize,
    at_start: bool,
}

impl Printer<'_> {
    fn blank_before(&self, start: usize) -> bool {
        !self.at_start && crate::source::line_break_count(&self.text[self.last_end.min(start)..start]) >= 2
    }

    fn push_indent(&mut self, depth: usize) {
        for _ in 0..depth {
            self.out.push_str(INDENT);
        }
    }

    /// Prints the comments that stand on their own lines before `start`.
    fn leading_comments(&mut self, start: usize, depth: usize, mut force_blank: bool) {
        while let Some(comment) = self.comments.get(self.next_comment) {
            if comment.span.start >= start {
                break;
            }
            if (force_blank && !self.at_start) || self.blank_before(comment.span.start) {
                self.out.push('\n');
            }
            force_blank = false;
            self.push_indent(depth);
            self.out.push_str(comment.text.trim_end());
            self.out.push('\n');
            self.last_end = comment.span.end;
            self.at_start = false;
            self.next_comment += 1;
        }
        if (force_blank && !self.at_start) || self.blank_before(start) {
            self.out.push('\n');
        }
    }

    /// Prints one line of code whose source ends at `source_end`, with its trailing comment.
    fn line(&mut self, depth: usize, code: &str, source_end: usize) {
        let line_start = self.out.len();
        self.push_indent(depth);
        self.out.push_str(code);
        self.last_end = source_end;
        self.at_start = false;
        if let Some(comment) = self.comments.get(self.next_comment) {
            let same_line = comment.span.start >= source_end
                && crate::source::find_line_break(&self.text[source_end..comment.span.start]).is_none();
            if same_line {
                let width = self.out[line_start..].chars().count();
                let column = COMMENT_COLUMN.max(width + COMMENT_GAP);
                self.out.extend(std::iter::repeat_n(' ', column - width));
                self.out.push_str(comment.text.trim_end());
                self.last_end = comment.span.end;
                self.next_comment += 1;
            }
        }
        self.out.push('\n');
    }

    fn item(&mut self, item: &Item, depth: usize, width: usize, force_blank: bool) {
        self.leading_comments(item.span().start, depth, force_blank);
        match item {
            Item::Use(u) => {
                let (target, end) = match &u.target {
                    UseTarget::Path(p) => (p.to_text(), p.span.end),
                    UseTarget::File(s) => (quote(&s.value), s.span.end),
                };
                self.line(depth, &format!("use {target}"), end);
            }
            Item::Entry(entry) => self.entry(entry, depth, width),
            // Only reached through format_file on a tree with syntax errors: keep the text.
            Item::Error { span, .. } => {
                let raw = self.text[span.start..span.end].trim_end().to_string();
                self.line(depth, &raw, span.end);
            }
        }
    }

    fn entry(&mut self, entry: &Entry, depth: usize, width: usize) {
        let name = entry_name(entry);
        if let Some(body) = &entry.body {
            self.line(depth, &format!("{name} {{"), body.open.end);
            self.body_rest(body, depth);
            return;
        }
        let pad = width.saturating_sub(name.chars().count());
        let head = format!("{name}{} = ", " ".repeat(pad));
        match &entry.value {
            Some(Value {
                kind: ValueKind::Preset { base, overrides },
                span,
            }) => {
                if inline_overrides(overrides, self.comments) {
                    self.line(
                        depth,
                        &format!("{head}{}", value_text(entry.value.as_ref().unwrap())),
                        span.end,
                    );
                } else {
                    self.line(
                        depth,
                        &format!("{head}{} with {{", base.to_text()),
                        overrides.open.end,
                    );
                    self.body_rest(overrides, depth);
                }
            }
            Some(value) => self.line(depth, &format!("{head}{}", value_text(value)), value.span.end),
            None => self.line(depth, head.trim_end(), entry.span.end),
        }
    }

    /// The items of a body after its `{` line, and the closing `}` line.
    fn body_rest(&mut self, body: &Body, depth: usize) {
        self.at_start = true;
        let widths = name_widths(&body.items, self.text, self.comments);
        for (item, width) in body.items.iter().zip(widths) {
            self.item(item, depth + 1, width, false);
        }
        let close = body.close.map_or(self.text.len(), |c| c.start);
        let before = self.out.len();
        self.leading_comments(close, depth + 1, false);
        // No blank line before the closing brace.
        if self.out.len() > before && self.out.ends_with("\n\n") {
            self.out.pop();
        }
        self.line(depth, "}", body.close.map_or(close, |c| c.end));
    }
}

pub(crate) fn quote(text: &str) -> String {
    format!("\"{}\"", text.replace('\\', "\\\\").replace('"', "\\\""))
}

/// A value in canonical form, on one line.
pub fn value_text(value: &Value) -> String {
    match &value.kind {
        ValueKind::Quantity { number, unit } => match unit {
            Some(unit) => format!("{} {}", number.text, unit.text),
            None => number.text.to_string(),
        },
        ValueKind::Text(s) => quote(&s.value),
        ValueKind::Path(p) => p.to_text(),
        ValueKind::Size(parts) => parts.iter().map(value_text).collect::<Vec<_>>().join(" x "),
        ValueKind::Range(a, b) => format!("{} .. {}", value_text(a), value_text(b)),
        ValueKind::Preset { base, overrides } => {
            let inner: Vec<String> = overrides
                .entries()
                .map(|e| match &e.value {
                    Some(v) => format!("{} = {}", entry_name(e), value_text(v)),
                    None => entry_name(e),
                })
                .collect();
            format!("{} with {{ {} }}", base.to_text(), inner.join(" "))
        }
        ValueKind::Error => String::new(),
    }
}

/// A length in mm as the formatter writes it (`193.675 mm`), or as a small fraction where its
/// decimal runs on (`71/3 mm`, a third of an NF unit's height, not `23.666666666666668 mm`).
pub fn length(mm: f64) -> String {
    let Some(exact) = Rational::from_f64(mm) else {
        return format!("{mm} mm");
    };
    let decimals = exact.to_string().split_once('.').map_or(0, |(_, d)| d.len());
    match small_fraction(mm) {
        Some(fraction) if decimals > 6 => format!("{fraction} mm"),
        _ => format!("{exact} mm"),
    }
}

/// A ratio as a mason writes it: a small fraction when one is exactly this float (`1/3`).
pub fn ratio(value: f64) -> String {
    match small_fraction(value) {
        Some(r) if r.denom() == 1 => r.numer().to_string(),
        Some(r) => format!("{}/{}", r.numer(), r.denom()),
        None => Rational::from_f64(value).map_or_else(|| value.to_string(), |r| r.to_string()),
    }
}

/// The fraction with the smallest denominator up to 16 whose float is exactly `value`.
fn small_fraction(value: f64) -> Option<Rational> {
    (1..=16).find_map(|den| {
        let r = Rational::new((value * den as f64).round() as i128, den)?;
        (r.to_f64() == value).then_some(r)
    })
}

fn range(r: &LengthRange) -> String {
    format!("{} .. {}", length(r.min), length(r.max))
}

pub(crate) fn enum_text<T: serde::Serialize>(value: &T) -> String {
    match serde_json::to_value(value) {
        Ok(serde_json::Value::String(s)) => s,
        _ => String::new(),
    }
}

fn is_identifier(name: &str) -> bool {
    let tokens = super::lexer::lex(name).tokens;
    matches!(tokens.as_slice(), [(super::lexer::Token::Ident(s), _)] if *s == name)
}

/// Turns an AsmRep (e.g. from a structured-output model) into a formatted `.asm` file that
/// lowers back to the same AsmRep: every value written out, defaults included. A block
/// format is kept as a local definition of that name (`block NF { size = … }`), so that the
/// file does not depend on the stdlib agreeing with the JSON.
pub fn format_asmrep(rep: &AsmRep) -> String {
    let b = &rep.block;
    let size = format!(
        "{} x {} x {}",
        length(b.length),
        length(b.width),
        length(b.height)
    );
    let mut text = format!("asmrep {LANGUAGE_VERSION}\n\n");
    let unit_line = match &b.format {
        Some(name) if is_identifier(name) => {
            text.push_str(&format!("block {name} {{\n    size = {size}\n}}\n\n"));
            format!("unit = {name}")
        }
        _ => format!("size = {size}"),
    };
    text.push_str(&format!("block {{\n    {unit_line}\n"));
    if let Some(material) = &b.material {
        text.push_str(&format!("    material = {}\n", quote(material)));
    }
    let p = &rep.pattern;
    text.push_str(&format!("}}\n\npattern {{\n    bond = {}\n", enum_text(&p.bond)));
    if !goes_without_saying(rep, "offset", p.offset) {
        text.push_str(&format!("    offset = {}\n", ratio(p.offset)));
    }
    text.push_str(&format!(
        "    head_joint = {}\n    bed_joint = {}\n",
        length(p.head_joint),
        length(p.bed_joint)
    ));
    if !goes_without_saying(rep, "overlap", p.overlap) {
        text.push_str(&format!("    overlap = {}\n", length(p.overlap)));
    }
    if let Some(collar_joint) = p.collar_joint {
        text.push_str(&format!("    collar_joint = {}\n", length(collar_joint)));
    }
    for course in &p.courses {
        text.push_str(&course_section(course, INDENT));
    }
    text.push_str("}\n\n");
    let l = &rep.layout;
    text.push_str(&format!("layout {{\n    align = {}\n", enum_text(&l.align)));
    if let Some(opening) = &l.opening {
        text.push_str(&format!("    opening = {}\n", quote(opening)));
    }
    text.push_str(&format!(
        "    anchor = {}\n    mode = {}\n    shift = {}\n",
        enum_text(&l.anchor),
        enum_text(&l.mode),
        length(l.shift),
    ));
    // Only walls of buildings meet others: written only when it is not the default.
    if !l.junction.is_bonded() {
        text.push_str(&format!("    junction = {}\n", enum_text(&l.junction)));
    }
    text.push_str(&format!(
        "    edge {{\n        min_cut = {}\n        joint_range = {}\n        absorb = {}\n        narrow_pier = {}\n    }}\n",
        length(l.edge.min_cut),
        range(&l.edge.joint_range),
        length(l.edge.absorb),
        enum_text(&l.edge.narrow_pier)
    ));
    let g = &l.gauge;
    text.push_str(&format!(
        "    gauge {{\n        bed_joint_range = {}\n        levelling = {}\n        levelling_min = {}\n        tolerance = {}\n        top = {}\n",
        range(&g.bed_joint_range),
        enum_text(&g.levelling),
        length(g.levelling_min),
        length(g.tolerance),
        enum_text(&g.top)
    ));
    // Only walls with a clipped top have a rake: written only when it is not the default.
    if !g.rake.is_cut() {
        text.push_str(&format!("        rake = {}\n", enum_text(&g.rake)));
    }
    text.push_str("    }\n}\n\n");
    let lintel = &rep.lintel;
    text.push_str(&format!(
        "lintel {{\n    courses = {}\n    bearing = {}\n",
        lintel.courses,
        length(lintel.bearing)
    ));
    if let Some(material) = &lintel.material {
        text.push_str(&format!("    material = {}\n", quote(material)));
    }
    text.push_str("}\n");
    // The laying order is not on a drawing: written only when it is not the paper's.
    let sequence = &rep.sequence;
    if *sequence != crate::asmrep::Sequence::default() {
        text.push_str(&format!(
            "\nsequence {{\n    strategy = {}\n    reach = {}\n    lead = {}\n}}\n",
            enum_text(&sequence.strategy),
            length(sequence.reach),
            sequence.lead
        ));
    }
    format(&text).unwrap_or(text)
}

/// Whether `field` of the pattern is `value`, what it lowers to unwritten, under a bond it
/// does not apply to (a stack bond's overlap, an English bond's offset): written out, it would
/// be warned of.
fn goes_without_saying(rep: &AsmRep, field: &str, value: f64) -> bool {
    let Some(bond) = schema::BOND.value(&enum_text(&rep.pattern.bond)) else {
        return false;
    };
    if !bond.excludes.iter().any(|(name, _)| *name == field) {
        return false;
    }
    let b = &rep.block;
    let size = [b.length, b.width, b.height].map(Rational::from_f64);
    let default = match (SectionKind::Pattern.field(field).map(|f| f.default), size) {
        (Some(schema::DefaultRule::Computed(rule)), [Some(l), Some(w), Some(h)]) => rule.of_unit([l, w, h]),
        (Some(schema::DefaultRule::FromEnum(_)), _) => bond
            .implies
            .iter()
            .find(|(name, _)| *name == field)
            .and_then(|(_, literal)| literal.rational()),
        _ => None,
    };
    default.is_some_and(|d| d.to_f64() == value)
}

/// A course of the AsmRep as its `course { … }` section, every field written, at `indent`.
pub(crate) fn course_section(course: &Course, indent: &str) -> String {
    format!(
        "{indent}course {{\n{indent}    lay = {}\n{indent}    shift = {}\n{indent}    closer = {}\n{indent}}}\n",
        enum_text(&course.lay),
        ratio(course.shift),
        enum_text(&course.closer)
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_design_sketch_is_already_canonical() {
        let text = include_str!("../../../examples/design_sketch.asm");
        assert_eq!(format(text).unwrap(), text);
    }

    #[test]
    fn messy_input_gets_the_canonical_layout() {
        let messy = "asmrep 1\n# rules\npattern{\nbond=running # b\n  head_joint=10mm\n\n\n\n}\nlayout {\nalign = wall_center\nanchor = unit_center\nedge = e with { min_cut = 5 mm }\n}\n";
        let want = "asmrep 1\n\n# rules\npattern {\n    bond       = running          # b\n    head_joint = 10 mm\n}\n\nlayout {\n    align  = wall_center\n    anchor = unit_center\n    edge   = e with { min_cut = 5 mm }\n}\n";
        let got = format(messy).unwrap();
        assert_eq!(got, want);
        assert_eq!(format(&got).unwrap(), got);
    }

    #[test]
    fn ratios_are_written_as_small_fractions() {
        assert_eq!(ratio(0.5), "1/2");
        assert_eq!(ratio(1.0 / 3.0), "1/3");
        assert_eq!(ratio(0.0), "0");
        assert_eq!(ratio(0.123), "0.123");
    }
}
