//! The notes: the facts of the rules in a drafter's words, each only when it is stated.

use super::elevation::Picture;
use super::locale::fill;
use super::sheet::{BAND, BOTTOM, LEFT, NOTES_RIGHT};
use super::svg::{text_width, Align, Svg, Text};
use super::{Note, Notes};
use crate::asmrep::Align as Line;

/// What the layout line is set on, with its shift: `centre of the wall`,
/// `10 mm from the finish face of the column`.
pub(super) fn line_reference(picture: &Picture) -> String {
    let (locale, words) = (picture.locale, picture.locale.words());
    let layout = &picture.rules.layout;
    let shift = layout.shift;
    // Elevations are drawn with the wall's x to the right.
    let shifted = |what: String| match shift {
        s if s > 0.0 => fill(words.shifted_right, &[&what, &locale.length(s)]),
        s if s < 0.0 => fill(words.shifted_left, &[&what, &locale.length(-s)]),
        _ => what,
    };
    match layout.align {
        Line::WallCenter => shifted(words.wall_centre.into()),
        Line::OpeningCenter => shifted(match picture.line_opening() {
            Some(o) => fill(words.opening_centre, &[&o.label]),
            None => words.an_opening_centre.into(),
        }),
        Line::FinishFace => {
            let structure = picture.structure.as_ref();
            let face = fill(
                words.finish_face,
                &[structure.map_or(words.structure(""), |s| s.kind.clone()).as_str()],
            );
            match shift {
                s if s > 0.0 => fill(words.from_face, &[&locale.length(s), &face]),
                s if s < 0.0 => fill(words.behind_face, &[&locale.length(-s), &face]),
                _ => face,
            }
        }
    }
}

/// The numbered notes, without their numbers.
pub(super) fn notes(rules: &crate::asmrep::AsmRep, picture: &Picture, stated: Notes) -> Vec<String> {
    let (locale, words) = (picture.locale, picture.locale.words());
    let mut notes = vec![locale.dimensions_note().to_string()];
    let block = &rules.block;
    let material = block.material.as_deref();
    if stated.contains(Note::Unit) {
        let format = block.format.as_deref().map_or(String::new(), |f| format!("{f} "));
        let material = material.map_or(String::new(), |m| format!(", {m}"));
        let size = locale.size(block.length, block.width, block.height);
        notes.push(fill(words.units_note, &[&format, &size, &material]));
    } else {
        // The material has no picture: it stays, the size is left to the detail.
        notes.push(match material {
            Some(m) => fill(words.units_material_only, &[m]),
            None => words.units_see_detail.into(),
        });
    }
    let pattern = &rules.pattern;
    let offset = if pattern.offset == 0.0 {
        words.no_offset.to_string()
    } else {
        fill(words.offset, &[&locale.ratio(pattern.offset)])
    };
    // A stack bond's head joints line up by design: it has no overlap to state.
    let overlap = if pattern.bond.keeps_overlap() {
        fill(words.overlap, &[&locale.length(pattern.overlap)])
    } else {
        String::new()
    };
    let bond = (words.bond)(pattern.bond);
    match (stated.contains(Note::Bond), stated.contains(Note::Offset)) {
        (true, true) => notes.push(fill(words.bond_note, &[bond, &offset, &overlap])),
        (true, false) => notes.push(fill(words.bond_only_note, &[bond, &overlap])),
        (false, true) => notes.push(fill(words.courses_note, &[&offset])),
        (false, false) => {}
    }
    let layout = &rules.layout;
    if stated.contains(Note::Joints) {
        notes.push(fill(
            words.joints_note,
            &[
                &locale.length(pattern.head_joint),
                &locale.length(pattern.bed_joint),
            ],
        ));
        let gauge = &layout.gauge;
        notes.push(fill(
            words.gauge_note,
            &[
                &locale.range(gauge.bed_joint_range.min, gauge.bed_joint_range.max),
                &locale.length(gauge.levelling_min),
                words.levelling(gauge.levelling),
                &locale.length(gauge.tolerance),
                words.top(gauge.top),
            ],
        ));
    }
    if stated.contains(Note::Layout) {
        let mode = words.mode(layout.mode, layout.align == Line::FinishFace);
        notes.push(fill(words.layout_note, &[&line_reference(picture), mode]));
    }
    if stated.contains(Note::Anchor) {
        notes.push(fill(words.anchor_note, &[words.anchor(layout.anchor)]));
    }
    if stated.contains(Note::Edge) {
        let edge = &layout.edge;
        notes.push(fill(
            words.edge_note,
            &[
                &locale.length(edge.min_cut),
                &locale.range(edge.joint_range.min, edge.joint_range.max),
                &locale.length(edge.absorb),
            ],
        ));
        notes.push(fill(words.pier_note, &[words.pier(edge.narrow_pier)]));
        let lintel = &rules.lintel;
        let material = lintel
            .material
            .as_deref()
            .map_or(String::new(), |m| format!(", {m}"));
        notes.push(fill(
            words.lintel_note,
            &[
                &words.lintel_courses(lintel.courses),
                &material,
                &locale.length(lintel.bearing),
            ],
        ));
    }
    notes
}

/// Text size of the notes, and the smaller size used when they would not fit, mm.
const NOTE_TEXT: [f64; 2] = [3.0, 2.5];

/// The notes, numbered and wrapped, in the notes box.
pub(super) fn draw(svg: &mut Svg, title: &str, notes: &[String]) {
    let (x, top) = (LEFT + 3.0, BAND + 5.5);
    let indent = 5.0;
    let width = NOTES_RIGHT - x - indent - 2.0;
    let (size, lines) = NOTE_TEXT
        .iter()
        .map(|&size| (size, numbered_lines(notes, width, size)))
        .find(|(size, lines)| top + 2.0 * size + lines.len() as f64 * size * 1.5 <= BOTTOM)
        .unwrap_or_else(|| (NOTE_TEXT[1], numbered_lines(notes, width, NOTE_TEXT[1])));
    svg.text_group("notes");
    svg.text(Text::at(x, top, 2.8, Align::Start), title);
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

/// Breaks `text` at spaces into lines of at most `width` mm (a longer word stands alone); a
/// length stays whole (`23,7 mm`, never `23,7` at a line's end and `mm` at the next one's start).
fn wrap(text: &str, width: f64, size: f64) -> Vec<String> {
    let mut words: Vec<String> = Vec::new();
    for word in text.split(' ') {
        match words.last_mut() {
            Some(number) if word.starts_with("mm") && number.ends_with(|c: char| c.is_ascii_digit()) => {
                number.push(' ');
                number.push_str(word);
            }
            _ => words.push(word.to_string()),
        }
    }
    let mut lines: Vec<String> = Vec::new();
    let mut line = String::new();
    for word in words {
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
        let width = text_width("a levelling course (min. 23,7", 3.0);
        assert_eq!(
            wrap("a levelling course (min. 23,7 mm) at the base", width, 3.0),
            ["a levelling course (min.", "23,7 mm) at the base"],
            "a length is not parted from its unit"
        );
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
