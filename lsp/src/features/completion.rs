//! `textDocument/completion`, from the cursor's line and the section around it: the fields
//! allowed in the enclosing block, the values after `=` (enum values, formats, presets), the
//! units after a number, and the stdlib's modules and names after `std::`.

use crate::documents::Document;
use asmrep::check::query;
use asmrep::check::schema::{self, FieldSpec, FieldType, SectionKind};
use asmrep::check::{unit_mm, UNITS};
use asmrep::syntax::tree::ValueKind;
use tower_lsp_server::ls_types::{
    CompletionItem, CompletionItemKind, Documentation, MarkupContent, MarkupKind,
};

pub fn completion(document: &Document, offset: usize) -> Vec<CompletionItem> {
    let text = document.text();
    let offset = offset.min(text.len());
    if !text.is_char_boundary(offset) {
        return Vec::new();
    }
    let line = &text[text[..offset].rfind('\n').map_or(0, |i| i + 1)..offset];
    if line.contains('#') || line.matches('"').count() % 2 == 1 {
        return Vec::new();
    }
    // The word being typed is the client's to filter on; what comes before it decides, from
    // the last `{` on (`pattern = p with { head_joint = `).
    let fact = line.rsplit('{').next().unwrap_or(line);
    let before = fact.trim_end_matches(|c: char| c.is_ascii_alphanumeric() || c == '_');
    let frames = query::frames_at(&document.analysis.tree, offset);
    let section = frames.last().and_then(|f| f.kind);

    if let Some(path) = before.trim_start().strip_prefix("use ") {
        return std_paths(path.trim_start(), None);
    }
    if let Some((key, value)) = before.split_once('=') {
        let key = key.split_whitespace().last().unwrap_or("");
        let field = section.and_then(|kind| kind.field(key));
        if ends_with_number(value) {
            let unitless = field.is_some_and(|f| matches!(f.ty, FieldType::Ratio | FieldType::Count));
            return if unitless { Vec::new() } else { units() };
        }
        let value = value.trim_start();
        let wanted = match field.map(|f| f.ty) {
            Some(FieldType::Format) => Some(SectionKind::Block),
            Some(FieldType::Section(kind)) => Some(kind),
            _ if section.is_none() => SectionKind::from_name(key),
            _ => None,
        };
        if value.starts_with("std::") {
            return std_paths(value, wanted);
        }
        if !value.is_empty() {
            return Vec::new();
        }
        return match (field.map(|f| f.ty), wanted) {
            (Some(FieldType::Enum(spec)), _) => spec
                .values
                .iter()
                .map(|v| {
                    item(
                        v.name,
                        CompletionItemKind::ENUM_MEMBER,
                        spec.name,
                        v.meaning.to_string(),
                    )
                })
                .collect(),
            (_, Some(kind)) => definitions(document, kind),
            _ => Vec::new(),
        };
    }
    if !before.trim().is_empty() {
        return Vec::new();
    }
    match (frames.last(), section) {
        (Some(frame), Some(kind)) => {
            let written: Vec<&str> = frame.body.entries().map(|e| e.key.text.as_str()).collect();
            // Nor what a value written here excludes (`overlap` under `bond = stack`).
            let excluded: Vec<&str> = frame
                .body
                .entries()
                .filter_map(|e| match (kind.field(&e.key.text)?.ty, &e.value.as_ref()?.kind) {
                    (FieldType::Enum(spec), ValueKind::Path(path)) => spec.value(&path.to_text()),
                    _ => None,
                })
                .flat_map(|value| value.excludes.iter().map(|(name, _)| *name))
                .collect();
            kind.fields()
                .filter(|f| (f.repeats() || !written.contains(&f.name)) && !excluded.contains(&f.name))
                .map(field_item)
                .collect()
        }
        (Some(_), None) => Vec::new(),
        (None, _) => {
            let present: Vec<&str> = document
                .analysis
                .tree
                .entries()
                .filter(|e| e.name.is_none())
                .map(|e| e.key.text.as_str())
                .collect();
            schema::SECTIONS
                .iter()
                .filter(|s| s.parent.is_none() && !present.contains(&s.name))
                .map(|s| item(s.name, CompletionItemKind::MODULE, "section", s.meaning.to_string()))
                .chain([item(
                    "use",
                    CompletionItemKind::KEYWORD,
                    "import",
                    "imports a stdlib definition (`use std::formats::NF`) or a file's definitions (`use \"common.asm\"`)"
                        .into(),
                )])
                .collect()
        }
    }
}

/// Whether `value` ends with a number, so that a unit comes next (`10 `, `7-5/8`, `240 mm x 115 `).
fn ends_with_number(value: &str) -> bool {
    value.split_whitespace().last().is_some_and(|word| {
        word.starts_with(|c: char| c.is_ascii_digit() || c == '-')
            && word.chars().all(|c| c.is_ascii_digit() || "./-".contains(c))
    })
}

fn units() -> Vec<CompletionItem> {
    UNITS
        .iter()
        .map(|&(name, ..)| {
            let per = unit_mm(name).map_or_else(String::new, |r| r.to_string());
            item(
                name,
                CompletionItemKind::UNIT,
                "unit",
                format!("1 {name} = {per} mm"),
            )
        })
        .collect()
}

/// After `std::`: the modules; after `std::MODULE::`: its definitions (of `wanted` kind).
fn std_paths(path: &str, wanted: Option<SectionKind>) -> Vec<CompletionItem> {
    let Some(rest) = path.strip_prefix("std::") else {
        return if path.is_empty() {
            vec![item(
                "std",
                CompletionItemKind::MODULE,
                "module",
                "the standard library".into(),
            )]
        } else {
            Vec::new()
        };
    };
    match rest.split_once("::") {
        None => asmrep::stdlib::MODULES
            .iter()
            .map(|m| {
                item(
                    m.name,
                    CompletionItemKind::MODULE,
                    "stdlib module",
                    format!("`std::{}`", m.name),
                )
            })
            .collect(),
        Some((module, _)) => match asmrep::stdlib::module(module) {
            Some(m) => query::std_definitions(m, wanted)
                .into_iter()
                .map(|d| item(&d.name, CompletionItemKind::CONSTANT, d.kind.name(), d.doc))
                .collect(),
            None => Vec::new(),
        },
    }
}

/// Definitions of `kind` usable here: this file's, the ones imported, and the stdlib's by path.
fn definitions(document: &Document, kind: SectionKind) -> Vec<CompletionItem> {
    let symbols = &document.analysis.symbols;
    let mut names: Vec<(String, String)> = symbols
        .definitions
        .iter()
        .filter(|d| d.kind == kind)
        .map(|d| (d.name.clone(), query::doc_comment(document.text(), d.span.start)))
        .collect();
    for r in symbols.references.iter().filter(|r| r.kind == kind) {
        let imported_here = document
            .analysis
            .tree
            .uses()
            .any(|u| u.span.start <= r.span.start && r.span.end <= u.span.end);
        if imported_here && !names.iter().any(|(n, _)| *n == r.name) {
            let doc =
                super::std_text(&r.file).map_or_else(String::new, |t| query::doc_comment(t, r.target.start));
            names.push((r.name.clone(), doc));
        }
    }
    for module in asmrep::stdlib::MODULES {
        for d in query::std_definitions(module, Some(kind)) {
            names.push((format!("std::{}::{}", module.name, d.name), d.doc));
        }
    }
    names
        .into_iter()
        .map(|(name, doc)| item(&name, CompletionItemKind::CONSTANT, kind.name(), doc))
        .collect()
}

fn field_item(field: &'static FieldSpec) -> CompletionItem {
    let doc = format!(
        "{}\n\n{}; default: {}",
        field.meaning,
        field.ty.expectation(),
        field.default.describe()
    );
    let mut item = item(field.name, CompletionItemKind::FIELD, field.section.name(), doc);
    item.insert_text = Some(match field.ty {
        FieldType::Section(_) => format!("{} {{", field.name),
        _ => format!("{} = ", field.name),
    });
    item
}

pub(crate) fn item(label: &str, kind: CompletionItemKind, detail: &str, doc: String) -> CompletionItem {
    CompletionItem {
        label: label.to_string(),
        kind: Some(kind),
        detail: Some(detail.to_string()),
        documentation: (!doc.is_empty()).then_some(Documentation::MarkupContent(MarkupContent {
            kind: MarkupKind::Markdown,
            value: doc,
        })),
        ..CompletionItem::default()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::features::tests::doc;

    /// The labels offered where `|` is.
    fn labels(marked: &str) -> Vec<String> {
        let offset = marked.find('|').expect("a cursor");
        let text = marked.replace('|', "");
        completion(&doc(&text), offset)
            .into_iter()
            .map(|i| i.label)
            .collect()
    }

    #[test]
    fn fields_of_the_enclosing_block_not_yet_written() {
        assert_eq!(
            labels("pattern {\n    bond = stack\n    |\n}\n"),
            ["offset", "head_joint", "bed_joint", "course"]
        );
        // A repeated section is offered again; what a bond excludes is not.
        assert_eq!(
            labels("pattern {\n    bond = custom\n    course {\n        lay = header\n    }\n    |\n}\n"),
            ["head_joint", "bed_joint", "overlap", "collar_joint", "course"]
        );
        assert_eq!(
            labels("layout {\n    edge {\n        min_|\n    }\n}\n"),
            ["min_cut", "joint_range", "absorb", "narrow_pier"]
        );
        assert_eq!(
            labels("pattern = std::bonds::running with {\n    he|\n}\n"),
            [
                "bond",
                "offset",
                "head_joint",
                "bed_joint",
                "overlap",
                "collar_joint",
                "course"
            ]
        );
        assert_eq!(
            labels("pattern = std::bonds::running with { he| }\n"),
            [
                "bond",
                "offset",
                "head_joint",
                "bed_joint",
                "overlap",
                "collar_joint",
                "course"
            ]
        );
        assert_eq!(
            labels("pattern = std::bonds::running with { bond = | }\n"),
            [
                "stack",
                "running",
                "header",
                "english",
                "english_cross",
                "dutch",
                "flemish",
                "custom"
            ]
        );
    }

    #[test]
    fn top_level_offers_the_missing_sections_and_use() {
        assert_eq!(
            labels("asmrep 1\nblock {\n}\n|"),
            ["pattern", "layout", "lintel", "sequence", "use"]
        );
    }

    #[test]
    fn enum_values_after_eq_with_their_meaning() {
        let text = "pattern {\n    bond = \n}\n";
        let items = completion(&doc(text), text.find("= ").unwrap() + 2);
        let names: Vec<&str> = items.iter().map(|i| i.label.as_str()).collect();
        assert_eq!(
            names,
            [
                "stack",
                "running",
                "header",
                "english",
                "english_cross",
                "dutch",
                "flemish",
                "custom"
            ]
        );
        let Some(Documentation::MarkupContent(doc)) = &items[1].documentation else {
            panic!("documented")
        };
        assert!(doc.value.contains("shifted by α"), "{}", doc.value);
        assert_eq!(
            labels("layout {\n    anchor = un|\n}\n"),
            ["unit_center", "unit_edge", "joint_center"]
        );
    }

    #[test]
    fn units_after_a_number() {
        let units = ["mm", "cm", "m", "in", "ft"];
        assert_eq!(labels("pattern {\n    head_joint = 10 |\n}\n"), units);
        assert_eq!(labels("block {\n    size = 7-5/8 in x 3-5/8 i|\n}\n"), units);
        assert!(labels("pattern {\n    offset = 1/2 # |\n}\n").is_empty());
    }

    /// The definitions of `std::bonds`, in order.
    const BONDS: [&str; 10] = [
        "stack",
        "running",
        "third_running",
        "quarter_running",
        "stretcher",
        "header",
        "english",
        "english_cross",
        "dutch",
        "flemish",
    ];

    #[test]
    fn stdlib_names_after_use_std() {
        assert_eq!(labels("use std::|"), ["formats", "bonds"]);
        let formats = labels("use std::formats::|");
        assert_eq!(formats[..3], ["DF", "NF", "2DF"]);
        assert_eq!(labels("use std::bonds::q|"), BONDS);
    }

    #[test]
    fn formats_and_presets_after_eq() {
        let units = labels("use std::formats::NF\nblock {\n    unit = |\n}\n");
        assert_eq!(units[0], "NF");
        assert!(
            units.contains(&"std::formats::US_modular".to_string()),
            "{units:?}"
        );
        let presets = labels("pattern p {\n    bond = stack\n}\npattern = |\n");
        assert_eq!(presets[0], "p");
        assert!(
            presets.contains(&"std::bonds::running".to_string()),
            "{presets:?}"
        );
        assert_eq!(labels("pattern = std::bonds::|"), BONDS);
    }
}
