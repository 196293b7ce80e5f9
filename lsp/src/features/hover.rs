//! `textDocument/hover`: what a field means, its type, unit and default, the value in effect;
//! what an enum value means; a definition's documentation and text (the stdlib's included).

use super::Files;
use crate::documents::Document;
use crate::position::{Encoding, PositionMap};
use asmrep::check::query::{self, FieldValue, Symbol};
use asmrep::check::schema::{DefaultRule, FieldType, SectionKind};
use asmrep::syntax::format::length;
use asmrep::Span;
use std::borrow::Cow;
use tower_lsp_server::ls_types::{Hover, HoverContents, MarkupContent, MarkupKind};

pub fn hover(document: &Document, offset: usize, files: &dyn Files, encoding: Encoding) -> Option<Hover> {
    let analysis = &document.analysis;
    // A definition (here or in another file) by its doc comment and its text.
    let definition = |kind: SectionKind, name: &str, file: &str, target: Span, entry: Span| {
        let mut doc = format!("**{} {name}** in `{file}`", kind.name());
        let text = if file == document.source.name {
            Some(Cow::Borrowed(document.text()))
        } else {
            files.text(file).map(Cow::Owned)
        };
        if let Some(text) = text {
            let comment = query::doc_comment(&text, target.start);
            if !comment.is_empty() {
                doc.push_str(&format!("\n\n{comment}"));
            }
            if let Some(source) = query::definition_source(&text, entry) {
                doc.push_str(&format!("\n\n```asmrep\n{source}\n```"));
            }
        }
        doc
    };
    let symbol = query::symbol_at(analysis, offset)?;
    let courses = query::bond_courses(&symbol);
    let (span, mut markdown) = match symbol {
        Symbol::Field(span, field) => {
            let symbol = if field.symbol.is_empty() {
                String::new()
            } else {
                format!(" ({})", field.symbol)
            };
            let mut text = format!(
                "**{}**{symbol}: {}\n\n`{}.{}`: {}",
                field.name,
                field.meaning,
                field.section.name(),
                field.name,
                field.ty.expectation()
            );
            if field.ty == FieldType::Length || field.ty == FieldType::LengthRange {
                text.push_str("; lengths are lowered to mm");
            }
            if !matches!(field.default, DefaultRule::Section) {
                text.push_str(&format!("\n\ndefault: {}", field.default.describe()));
            }
            match query::field_value(analysis, span, field) {
                Some(FieldValue::InEffect(value)) => text.push_str(&format!("\n\nin effect: `{value}`")),
                Some(FieldValue::Written(mm)) => {
                    text.push_str(&format!("\n\nwritten: `{}`", length(mm.to_f64())))
                }
                None => {}
            }
            (span, text)
        }
        Symbol::EnumValue(span, value) => {
            let mut text = format!("**{}**: {}", value.name, value.meaning);
            for (field, literal) in value.implies {
                match value.excludes.iter().find(|(name, _)| name == field) {
                    Some((_, why)) => text.push_str(&format!(
                        "\n\n`{field}` does not apply ({why}): it is {}",
                        literal.to_asm()
                    )),
                    None => text.push_str(&format!(
                        "\n\nimplies `{field} = {}` unless written",
                        literal.to_asm()
                    )),
                }
            }
            (span, text)
        }
        Symbol::Reference(r) => (r.span, definition(r.kind, &r.name, &r.file, r.target, r.entry)),
        Symbol::Definition(d) => (
            d.span,
            definition(d.kind, &d.name, &document.source.name, d.span, d.entry_span),
        ),
        Symbol::Section(span, kind) => {
            let fields: Vec<String> = kind.fields().map(|f| format!("`{}`", f.name)).collect();
            let spec = kind.spec();
            (
                span,
                format!(
                    "**{}**: {}\n\nfields: {}",
                    spec.name,
                    spec.meaning,
                    fields.join(", ")
                ),
            )
        }
        Symbol::Import(path) => (
            path.span,
            format!("imports the named definitions of `{}`", path.value),
        ),
        Symbol::StdModule(span, module) => (
            span,
            format!("**std::{}**\n\n{}", module.name, query::module_doc(module)),
        ),
        Symbol::Quantity(value) => {
            let mm = query::quantity_mm(value)?;
            (value.span, format!("= {}", length(mm.to_f64())))
        }
    };
    if !courses.is_empty() {
        markdown.push_str("\n\ncourses:\n");
        for line in courses {
            markdown.push_str(&format!("\n* {line}"));
        }
    }
    let map = PositionMap::new(document.text(), &document.line_index, encoding);
    Some(Hover {
        contents: HoverContents::Markup(MarkupContent {
            kind: MarkupKind::Markdown,
            value: markdown,
        }),
        range: Some(map.range(span)),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::features::tests::{doc, NoFiles};

    fn hover_text(text: &str, at: &str, nth: usize) -> String {
        let document = doc(text);
        let offset = text.match_indices(at).nth(nth).expect("marker").0 + 1;
        let hover = hover(&document, offset, &NoFiles, Encoding::Utf16).expect("a hover");
        match hover.contents {
            HoverContents::Markup(m) => m.value,
            _ => unreachable!(),
        }
    }

    const RULES: &str = "asmrep 1\nuse std::formats::NF\nblock {\n    unit = NF\n}\npattern = std::bonds::running with { bed_joint = 1/2 in }\nlayout {\n    align  = wall_center\n    anchor = unit_center\n}\n";

    #[test]
    fn field_hover_shows_meaning_type_default_and_value_in_effect() {
        let text = hover_text(RULES, "bed_joint", 0);
        assert!(text.contains("**bed_joint** (j_b)"), "{text}");
        assert!(text.contains("a length with its unit"), "{text}");
        assert!(text.contains("default: 12 mm"), "{text}");
        assert!(text.contains("in effect: `12.7 mm`"), "{text}");
        let unit = hover_text(RULES, "unit", 0);
        assert!(
            unit.contains("in effect: `NF: 240 mm x 115 mm x 71 mm`"),
            "{unit}"
        );
    }

    #[test]
    fn enum_value_hover_shows_meaning_and_implied_defaults() {
        let text = hover_text(RULES, "wall_center", 0);
        assert!(
            text.starts_with("**wall_center**: the layout line is the wall's centre line"),
            "{text}"
        );
        assert!(text.contains("implies `mode = grid`"), "{text}");
    }

    #[test]
    fn stdlib_reference_hover_shows_its_documentation_and_definition() {
        let text = hover_text(RULES, "NF", 1);
        assert!(text.starts_with("**block NF** in `std::formats`"), "{text}");
        assert!(text.contains("DIN 105-100 Normalformat"), "{text}");
        assert!(text.contains("size = 240 mm x 115 mm x 71 mm"), "{text}");
        let preset = hover_text(RULES, "running", 0);
        assert!(preset.contains("Running bond, half bond"), "{preset}");
    }

    #[test]
    fn a_bond_lists_its_courses() {
        let text = "asmrep 1\npattern p {\n    bond = english\n}\npattern q = std::bonds::english\n";
        for nth in [0, 1] {
            let hover = hover_text(text, "english", nth);
            assert!(
                hover.contains("* course 0: stretchers, shift 0\n* course 1: headers, shift 1/4, queen closer after the quoin header"),
                "{hover}"
            );
        }
        let value = hover_text(text, "english", 0);
        assert!(value.contains("`offset` does not apply"), "{value}");
    }

    #[test]
    fn inches_show_in_mm_and_sections_list_their_fields() {
        assert_eq!(hover_text(RULES, "in }", 0), "= 12.7 mm");
        let section = hover_text(RULES, "layout", 0);
        assert!(
            section.contains("fields: `align`, `opening`, `anchor`"),
            "{section}"
        );
    }

    #[test]
    fn values_in_a_definition_show_as_written_in_mm() {
        let text = "asmrep 1\npattern p {\n    bond = stack\n    head_joint = 3/8 in\n}\n";
        let hover = hover_text(text, "head_joint", 0);
        assert!(hover.contains("written: `9.525 mm`"), "{hover}");
        assert!(!hover.contains("in effect"), "{hover}");
    }
}
