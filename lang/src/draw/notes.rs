//! The notes: the facts of the rules in a drafter's words, each only when it is stated.

use super::elevation::Picture;
use super::sheet::{BAND, BOTTOM, LEFT, NOTES_RIGHT};
use super::svg::{text_width, Align, Svg, Text};
use super::{Note, Notes};
use crate::asmrep::{Align as Line, Anchor, Levelling, Mode, NarrowPier, Top};
use crate::format_length::{figure_on_drawing, on_drawing};
use crate::syntax::format::ratio;

pub(super) fn anchor_words(anchor: Anchor) -> &'static str {
    match anchor {
        Anchor::UnitCenter => "unit centre",
        Anchor::UnitEdge => "unit edge",
        Anchor::JointCenter => "head joint centre",
    }
}

/// What the layout line is set on, with its shift: `centre of the wall`,
/// `10 mm from the finish face of the column`.
pub(super) fn line_reference(picture: &Picture) -> String {
    let layout = &picture.rules.layout;
    let shift = layout.shift;
    // Elevations are drawn with the wall's x to the right.
    let shifted = |what: String| match shift {
        s if s > 0.0 => format!("{what}, shifted {} to the right", on_drawing(s)),
        s if s < 0.0 => format!("{what}, shifted {} to the left", on_drawing(-s)),
        _ => what,
    };
    match layout.align {
        Line::WallCenter => shifted("centre of the wall".into()),
        Line::OpeningCenter => shifted(match picture.line_opening() {
            Some(o) => format!("centre of opening {}", o.label),
            None => "centre of the opening".into(),
        }),
        Line::FinishFace => {
            let face = format!(
                "finish face of the {}",
                picture
                    .structure
                    .as_ref()
                    .map_or("structure", |s| s.kind.as_str())
            );
            match shift {
                s if s > 0.0 => format!("{} from the {face}, into the wall", on_drawing(s)),
                s if s < 0.0 => format!("{} behind the {face}", on_drawing(-s)),
                _ => face,
            }
        }
    }
}

/// The numbered notes, without their numbers.
pub(super) fn notes(rules: &crate::asmrep::AsmRep, picture: &Picture, stated: Notes) -> Vec<String> {
    let mut notes = vec!["Dimensions in mm.".to_string()];
    let block = &rules.block;
    let material = block.material.as_deref();
    if stated.contains(Note::Unit) {
        let format = block.format.as_deref().map_or(String::new(), |f| format!("{f} "));
        let material = material.map_or(String::new(), |m| format!(", {m}"));
        notes.push(format!(
            "Units: {format}{} × {} × {} mm{material}.",
            figure_on_drawing(block.length),
            figure_on_drawing(block.width),
            figure_on_drawing(block.height)
        ));
    } else {
        // The material has no picture: it stays, the size is left to the detail.
        notes.push(match material {
            Some(m) => format!("Units: {m}, size see detail A."),
            None => "Units: see detail A.".into(),
        });
    }
    let pattern = &rules.pattern;
    let offset = if pattern.offset == 0.0 {
        "no offset".to_string()
    } else {
        format!("{} offset", ratio(pattern.offset))
    };
    // A stack bond's head joints line up by design: it has no overlap to state.
    let overlap = if pattern.bond.keeps_overlap() {
        format!(", overlap min. {}", on_drawing(pattern.overlap))
    } else {
        String::new()
    };
    match (stated.contains(Note::Bond), stated.contains(Note::Offset)) {
        (true, true) => notes.push(format!("Bond: {}, {offset}{overlap}.", pattern.bond.words())),
        (true, false) => notes.push(format!("Bond: {}{overlap}.", pattern.bond.words())),
        (false, true) => notes.push(format!("Courses: {offset} between courses.")),
        (false, false) => {}
    }
    let layout = &rules.layout;
    if stated.contains(Note::Joints) {
        notes.push(format!(
            "Joints: head joints {}, bed joints {}.",
            on_drawing(pattern.head_joint),
            on_drawing(pattern.bed_joint)
        ));
        let gauge = &layout.gauge;
        let place = match gauge.levelling {
            Levelling::Base => "at the base",
            Levelling::Top => "at the top",
        };
        let top = match gauge.top {
            Top::Closed => "",
            Top::Open => "; the top is left open",
        };
        notes.push(format!(
            "Gauge rod: bed joints {}–{}, else a levelling course (min. {}) {place}; tolerance {} at sills and heads{top}.",
            figure_on_drawing(gauge.bed_joint_range.min),
            on_drawing(gauge.bed_joint_range.max),
            on_drawing(gauge.levelling_min),
            on_drawing(gauge.tolerance)
        ));
    }
    if stated.contains(Note::Layout) {
        let mode = match layout.mode {
            Mode::Grid => "units set out both ways from LL",
            Mode::Linear if layout.align == Line::FinishFace => {
                "units set out from LL in one direction, away from the face"
            }
            Mode::Linear => "units set out from LL in one direction",
        };
        notes.push(format!("Layout line LL: {}; {mode}.", line_reference(picture)));
    }
    if stated.contains(Note::Anchor) {
        notes.push(format!("Anchor: a {} on LL.", anchor_words(layout.anchor)));
    }
    if stated.contains(Note::Edge) {
        let edge = &layout.edge;
        notes.push(format!(
            "Edge: min. cut {}, joint tolerance {}–{}, remainders up to {} taken up by the joints at the wall ends.",
            on_drawing(edge.min_cut),
            figure_on_drawing(edge.joint_range.min),
            on_drawing(edge.joint_range.max),
            on_drawing(edge.absorb)
        ));
        let pier = match edge.narrow_pier {
            NarrowPier::Fill => "filled with a short cut",
            NarrowPier::Leave => "left for in-situ work",
        };
        notes.push(format!("Piers narrower than the min. cut: {pier}."));
        let lintel = &rules.lintel;
        let courses = match lintel.courses {
            1 => "1 course".to_string(),
            n => format!("{n} courses"),
        };
        let material = lintel
            .material
            .as_deref()
            .map_or(String::new(), |m| format!(", {m}"));
        notes.push(format!(
            "Lintels: {courses} high{material}, bearing {} at each jamb.",
            on_drawing(lintel.bearing)
        ));
    }
    notes
}

/// Text size of the notes, and the smaller size used when they would not fit, mm.
const NOTE_TEXT: [f64; 2] = [3.0, 2.5];

/// The notes, numbered and wrapped, in the notes box.
pub(super) fn draw(svg: &mut Svg, notes: &[String]) {
    let (x, top) = (LEFT + 3.0, BAND + 5.5);
    let indent = 5.0;
    let width = NOTES_RIGHT - x - indent - 2.0;
    let (size, lines) = NOTE_TEXT
        .iter()
        .map(|&size| (size, numbered_lines(notes, width, size)))
        .find(|(size, lines)| top + 2.0 * size + lines.len() as f64 * size * 1.5 <= BOTTOM)
        .unwrap_or_else(|| (NOTE_TEXT[1], numbered_lines(notes, width, NOTE_TEXT[1])));
    svg.text_group("notes");
    svg.text(Text::at(x, top, 2.8, Align::Start), "NOTES");
    for (i, (number, line)) in lines.iter().enumerate() {
        let y = top + 2.0 * size + i as f64 * size * 1.5;
        if let Some(number) = number {
            svg.text(Text::at(x, y, size, Align::Start), number);
        }
        svg.text(Text::at(x + indent, y, size, Align::Start), line);
    }
    svg.end();
}

/// The notes as lines of at most `width` mm: the first line of each carries its number.
fn numbered_lines(notes: &[String], width: f64, size: f64) -> Vec<(Option<String>, String)> {
    let mut lines = Vec::new();
    for (i, note) in notes.iter().enumerate() {
        for (j, line) in wrap(note, width, size).into_iter().enumerate() {
            lines.push(((j == 0).then(|| format!("{}.", i + 1)), line));
        }
    }
    lines
}

/// Breaks `text` at spaces into lines of at most `width` mm (a longer word stands alone).
fn wrap(text: &str, width: f64, size: f64) -> Vec<String> {
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in text.split(' ') {
        let candidate = if line.is_empty() {
            word.to_string()
        } else {
            format!("{line} {word}")
        };
        if text_width(&candidate, size) > width && !line.is_empty() {
            lines.push(std::mem::replace(&mut line, word.to_string()));
        } else {
            line = candidate;
        }
    }
    lines.push(line);
    lines
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn wrapping_keeps_every_word_and_each_line_inside_the_width() {
        let text = "Edge: min. cut 60 mm, joint tolerance 8–14 mm, remainders up to 5 mm taken up";
        let lines = wrap(text, 60.0, 3.0);
        assert!(lines.len() > 1);
        assert_eq!(lines.join(" "), text);
        assert!(lines.iter().all(|l| text_width(l, 3.0) <= 60.0));
        assert_eq!(wrap("short", 60.0, 3.0), ["short"]);
    }

    #[test]
    fn only_the_first_line_of_a_note_is_numbered() {
        let notes = ["one".to_string(), "two words that wrap".to_string()];
        let lines = numbered_lines(&notes, 12.0, 3.0);
        let numbers: Vec<_> = lines.iter().map(|(n, _)| n.as_deref()).collect();
        assert_eq!(numbers[..2], [Some("1."), Some("2.")]);
        assert!(numbers[2..].iter().all(Option::is_none));
    }
}
