//! `textDocument/inlayHint`: the values in effect that the rules do not write — defaults and
//! what presets bring, the size behind `unit = NF`, the module m_x = l_u + j_h and the course
//! height h_u + j_b — shown where each section opens.

use super::lookup;
use crate::documents::Document;
use crate::position::{Encoding, PositionMap};
use asmrep::check::schema::{FieldType, SectionKind};
use asmrep::syntax::tree::{Entry, Value, ValueKind};
use tower_lsp_server::ls_types::{InlayHint, InlayHintKind, InlayHintLabel, Range};

pub fn inlay_hints(document: &Document, range: Range, encoding: Encoding) -> Vec<InlayHint> {
    let Some(rules) = lookup::rules_json(document) else {
        return Vec::new();
    };
    let map = PositionMap::new(document.text(), &document.line_index, encoding);
    let mut hints = Vec::new();
    let mut hint = |offset: usize, label: String| hints.push((offset, label));
    for entry in document.analysis.tree.entries().filter(|e| e.name.is_none()) {
        let Some(kind) = SectionKind::from_name(&entry.key.text) else {
            continue;
        };
        let at = opening(entry);
        for label in unwritten(&rules, kind, entry, "") {
            hint(at, label);
        }
        if let Some(rep) = &document.analysis.asmrep {
            if kind == SectionKind::Pattern {
                let (block, pattern) = (&rep.block, &rep.pattern);
                hint(
                    at,
                    format!("m_x = l_u + j_h = {}", lookup::mm(block.module_x(pattern))),
                );
                hint(
                    at,
                    format!(
                        "course height h_u + j_b = {}",
                        lookup::mm(block.module_z(pattern))
                    ),
                );
            }
        }
        for nested in written(entry) {
            let field = kind.field(&nested.key.text);
            match field.map(|f| f.ty) {
                Some(FieldType::Format) => {
                    if let (Some(value), Some(f)) = (&nested.value, field) {
                        if let Some(size) = lookup::in_effect(&rules, f) {
                            let size = size.split_once(": ").map_or(size.as_str(), |(_, s)| s);
                            hint(value.span.end, format!("= {size}"));
                        }
                    }
                }
                Some(FieldType::Section(inner)) => {
                    for label in unwritten(&rules, inner, nested, "") {
                        hint(opening(nested), label);
                    }
                }
                _ => {}
            }
        }
    }
    let wanted = map.span(range);
    hints
        .into_iter()
        .filter(|(offset, _)| wanted.start <= *offset && *offset <= wanted.end)
        .map(|(offset, label)| InlayHint {
            position: map.position(offset),
            label: InlayHintLabel::String(label),
            kind: Some(InlayHintKind::PARAMETER),
            text_edits: None,
            tooltip: None,
            padding_left: Some(true),
            padding_right: None,
            data: None,
        })
        .collect()
}

/// Where a section's hints go: after its `{`, else after its value (`pattern = NAME`).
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

/// `field = value` for each field of `kind` in effect but not written in `entry`.
fn unwritten(rules: &serde_json::Value, kind: SectionKind, entry: &Entry, prefix: &str) -> Vec<String> {
    let keys: Vec<&str> = written(entry).iter().map(|e| e.key.text.as_str()).collect();
    let gives_size = keys.contains(&"unit") || keys.contains(&"size");
    let mut labels = Vec::new();
    for field in kind.fields() {
        if keys.contains(&field.name) || (gives_size && matches!(field.name, "unit" | "size")) {
            continue;
        }
        match field.ty {
            FieldType::Section(inner) => {
                let nested = format!("{prefix}{}.", field.name);
                labels.extend(unwritten(rules, inner, &placeholder(), &nested));
            }
            // Without a written size, the format is the size's source; the size says it all.
            FieldType::Format => {}
            _ => {
                if let Some(value) = lookup::in_effect(rules, field).filter(|v| v != "none") {
                    labels.push(format!("{prefix}{} = {value}", field.name));
                }
            }
        }
    }
    labels
}

/// An entry that writes nothing, for sections not written at all.
fn placeholder() -> Entry {
    let span = asmrep::Span::default();
    Entry {
        span,
        key: asmrep::syntax::tree::Ident {
            span,
            text: String::new(),
        },
        name: None,
        eq: None,
        value: None,
        body: None,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::features::tests::doc;
    use tower_lsp_server::ls_types::Position;

    fn hints(text: &str) -> Vec<(u32, String)> {
        let everything = Range {
            start: Position::new(0, 0),
            end: Position::new(u32::MAX, 0),
        };
        inlay_hints(&doc(text), everything, Encoding::Utf16)
            .into_iter()
            .map(|h| match h.label {
                InlayHintLabel::String(s) => (h.position.line, s),
                _ => unreachable!(),
            })
            .collect()
    }

    #[test]
    fn defaults_presets_module_and_course_height() {
        let text = "asmrep 1\nuse std::formats::NF\nblock {\n    unit = NF\n}\npattern = std::bonds::running with { head_joint = 12 mm }\nlayout {\n    align  = finish_face\n    anchor = unit_edge\n    edge {\n        absorb = 2 mm\n    }\n}\n";
        let hints = hints(text);
        let expected: Vec<(u32, String)> = [
            (3, "= 240 mm x 115 mm x 71 mm"),
            (5, "bond = running"),
            (5, "offset = 0.5"),
            (5, "bed_joint = 12 mm"),
            (5, "m_x = l_u + j_h = 252 mm"),
            (5, "course height h_u + j_b = 83 mm"),
            (6, "mode = linear"),
            (6, "shift = 0 mm"),
            (9, "min_cut = 60 mm"),
            (9, "joint_range = 10 mm .. 16 mm"),
        ]
        .into_iter()
        .map(|(l, s)| (l, s.to_string()))
        .collect();
        assert_eq!(hints, expected);
    }

    #[test]
    fn an_unwritten_edge_is_hinted_at_its_layout_and_errors_give_no_hints() {
        let text = "block {\n    size = 200 mm x 100 mm x 50 mm\n}\npattern {\n    bond = stack\n}\nlayout {\n    align = wall_center\n    anchor = unit_center\n}\n";
        let labels: Vec<String> = hints(text)
            .into_iter()
            .filter(|h| h.0 == 6)
            .map(|h| h.1)
            .collect();
        assert_eq!(
            labels,
            [
                "mode = grid",
                "shift = 0 mm",
                "edge.min_cut = 50 mm",
                "edge.joint_range = 8 mm .. 14 mm",
                "edge.absorb = 5 mm"
            ]
        );
        assert!(hints("pattern {\n    bond = stak\n}\n").is_empty());
    }
}
