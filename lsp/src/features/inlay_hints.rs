//! `textDocument/inlayHint`: the values in effect that the rules do not write — defaults and
//! what presets bring, the size behind `unit = NF`, the module m_x = l_u + j_h and the course
//! height h_u + j_b — shown where each section opens.

use crate::documents::Document;
use crate::position::{Encoding, PositionMap};
use asmrep::check::query;
use tower_lsp_server::ls_types::{InlayHint, InlayHintKind, InlayHintLabel, Range};

pub fn inlay_hints(document: &Document, range: Range, encoding: Encoding) -> Vec<InlayHint> {
    let map = PositionMap::new(document.text(), &document.line_index, encoding);
    let wanted = map.span(range);
    query::unwritten(&document.analysis)
        .into_iter()
        .filter(|u| wanted.start <= u.at && u.at <= wanted.end)
        .map(|u| InlayHint {
            position: map.position(u.at),
            label: InlayHintLabel::String(u.what.to_string()),
            kind: Some(InlayHintKind::PARAMETER),
            text_edits: None,
            tooltip: None,
            padding_left: Some(true),
            padding_right: None,
            data: None,
        })
        .collect()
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
            (5, "offset = 1/2"),
            (5, "bed_joint = 12 mm"),
            (5, "overlap = 40 mm"),
            (5, "m_x = l_u + j_h = 252 mm"),
            (5, "course height h_u + j_b = 83 mm"),
            (6, "mode = linear"),
            (6, "shift = 0 mm"),
            (6, "junction = bonded"),
            (6, "gauge.bed_joint_range = 10 mm .. 16 mm"),
            (6, "gauge.levelling = base"),
            (6, "gauge.levelling_min = 71/3 mm"),
            (6, "gauge.tolerance = 3 mm"),
            (6, "gauge.top = closed"),
            (6, "gauge.rake = cut"),
            (9, "min_cut = 60 mm"),
            (9, "joint_range = 10 mm .. 16 mm"),
            (9, "narrow_pier = fill"),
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
        assert!(hints("pattern {\n    bond = stak\n}\n").is_empty());
    }
}
