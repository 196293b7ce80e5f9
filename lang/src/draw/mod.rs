//! Shop drawings of rules (the paper's Figure 2): what a vision-language model reads to write
//! the `.asm` file back. `asmc draw` makes them; the benchmark draws ground-truth rules and
//! grades what a model extracts.
//!
//! One A3 sheet: the wall's elevation with the bond drawn as the compiler lays it (units as
//! outlines, cut units grey), the openings (crossed), the reference structure (hatched 45°), the
//! layout line (dash-dot, with its `LL` tag), the anchor mark, dimension chains, joint callouts
//! with leaders, lintels (dark grey, their bearings dimensioned, labelled with the bearing the
//! rules ask when the edge note is stated, as that note states the lintel rules) and, right of
//! the wall, the gauge rod: the course lines chained up from the base, equal courses grouped
//! (`10 × 82.9 = 829`), with the levels of sills, heads, the top and the levelling courses beside
//! it; a unit detail with the unit's three dimensions; for a bond with headers, the plan of a
//! course of each kind (which leaves, which headers through the wall); notes; a legend and a
//! title block. Every
//! fact of the rules is on the sheet, in words or as picture:
//!
//! | fact (`Note`) | in words (a note)                     | in the picture                         |
//! |---------------|---------------------------------------|----------------------------------------|
//! | `unit`        | format, size, material                | detail A (length, width, height)       |
//! | `bond`        | "running bond", "stack bond"          | the courses as laid                    |
//! | `offset`      | "1/2 offset"                          | the shift between courses              |
//! | `joints`      | head and bed joint, the gauge         | the joint callouts, the gauge rod      |
//! | `layout`      | the line's reference, shift and mode  | the `LL` line, dimensioned in the chain|
//! | `anchor`      | what sits on the line                 | the anchor mark (see below)            |
//! | `edge`        | min. cut, joint tolerance, absorption, lintels | the lintels' bearings (cut units show only the rest's effect) |
//!
//! [`DrawOptions::notes`] chooses the facts written out; the others are left to the picture, so
//! drawings of graded difficulty can be made. The material has no picture and stays in the unit
//! note when `unit` is hidden; a hidden `edge` note removes the edge policy from the drawing.
//! [`DrawOptions::look`] makes a sheet harder to read still, as a scan, drawn by hand, or with a
//! corner lost ([`Look`], seeded).
//!
//! The anchor mark, on the bottom course where the layout line crosses it (a filled triangle
//! under the wall marks the line's foot): a circle on the line for a unit centre, two arrowheads
//! meeting on the line for a head joint's centre, a bracket whose back is on the line and which
//! opens towards the unit for a unit edge.
//!
//! The sheet speaks the site's language and measures in its units ([`DrawOptions::language`],
//! [`DrawOptions::units`]): English, German or Dutch words, millimetres or feet and inches;
//! `locale.rs` holds every word and number format, so the other modules write none themselves.
//!
//! Pure and deterministic: the SVG is built as a string with fixed number formatting. `asmc`
//! rasterises it to PNG with the one font the drawings name, [`FONT_FAMILY`], embedded (and the
//! hand-drawn look's [`HAND_FONT_FAMILY`]).

mod detail;
mod dimension;
mod elevation;
mod line_detail;
mod locale;
mod look;
mod notes;
mod plan;
mod sheet;
mod svg;

/// The font family the drawings name; `asmc` embeds it to rasterise them, so that the same SVG
/// gives the same pixels everywhere.
pub const FONT_FAMILY: &str = "DejaVu Sans";

pub use look::{Degradation, Look, HAND_FONT_FAMILY};

use crate::asmrep::AsmRep;
use crate::compile::WallLayout;
use crate::elem::ElemRep;
pub use crate::syntax::tree::UnitSystem;
pub use locale::{Language, Locale};

/// A fact of the rules that a note can state in words.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum Note {
    /// The unit: format, length × width × height, material.
    Unit,
    /// The bond type.
    Bond,
    /// The row offset ratio α.
    Offset,
    /// The head and bed joints.
    Joints,
    /// The layout line: its reference (wall centre, opening centre, finish face), shift, mode.
    Layout,
    /// The anchor: what lies on the layout line.
    Anchor,
    /// The edge policy: minimum cut, joint range, absorption.
    Edge,
}

impl Note {
    pub const ALL: [Note; 7] = [
        Note::Unit,
        Note::Bond,
        Note::Offset,
        Note::Joints,
        Note::Layout,
        Note::Anchor,
        Note::Edge,
    ];

    /// The name on the command line (`--hide-note bond,offset`).
    pub fn name(self) -> &'static str {
        match self {
            Note::Unit => "unit",
            Note::Bond => "bond",
            Note::Offset => "offset",
            Note::Joints => "joints",
            Note::Layout => "layout",
            Note::Anchor => "anchor",
            Note::Edge => "edge",
        }
    }

    fn bit(self) -> u8 {
        1 << self as u8
    }
}

impl std::str::FromStr for Note {
    type Err = String;

    fn from_str(s: &str) -> Result<Note, String> {
        Note::ALL.into_iter().find(|n| n.name() == s).ok_or_else(|| {
            format!(
                "unknown note `{s}`: expected one of {}",
                names(&Note::ALL.map(Note::name))
            )
        })
    }
}

fn names(names: &[&str]) -> String {
    names.join(", ")
}

/// A set of [`Note`]s.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Notes(u8);

impl Notes {
    pub const NONE: Notes = Notes(0);
    pub const ALL: Notes = Notes((1 << Note::ALL.len()) - 1);

    pub fn contains(self, note: Note) -> bool {
        self.0 & note.bit() != 0
    }

    pub fn with(self, note: Note) -> Notes {
        Notes(self.0 | note.bit())
    }

    pub fn without(self, note: Note) -> Notes {
        Notes(self.0 & !note.bit())
    }
}

impl FromIterator<Note> for Notes {
    fn from_iter<I: IntoIterator<Item = Note>>(notes: I) -> Notes {
        notes.into_iter().fold(Notes::NONE, Notes::with)
    }
}

/// Presets of [`Notes`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Difficulty {
    /// Every fact in words.
    Easy,
    /// The bond and its offset only from the picture (the visual conventions the paper found
    /// models to miss); everything else in words.
    Medium,
    /// Only the edge policy, which no picture shows, in words: the bond from the courses, the
    /// layout line and the anchor from their symbols, the unit from its detail, the joints from
    /// their callouts.
    Hard,
}

impl Difficulty {
    pub const ALL: [Difficulty; 3] = [Difficulty::Easy, Difficulty::Medium, Difficulty::Hard];

    pub fn name(self) -> &'static str {
        match self {
            Difficulty::Easy => "easy",
            Difficulty::Medium => "medium",
            Difficulty::Hard => "hard",
        }
    }

    /// The facts stated in words at this difficulty.
    pub fn notes(self) -> Notes {
        match self {
            Difficulty::Easy => Notes::ALL,
            Difficulty::Medium => Notes::ALL.without(Note::Bond).without(Note::Offset),
            Difficulty::Hard => Notes::NONE.with(Note::Edge),
        }
    }
}

impl std::str::FromStr for Difficulty {
    type Err = String;

    fn from_str(s: &str) -> Result<Difficulty, String> {
        Difficulty::ALL
            .into_iter()
            .find(|d| d.name() == s)
            .ok_or_else(|| {
                format!(
                    "unknown difficulty `{s}`: expected one of {}",
                    names(&Difficulty::ALL.map(Difficulty::name))
                )
            })
    }
}

/// What the drawing states in words, and its title block.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct DrawOptions {
    /// The facts written out; the others are only drawn.
    pub notes: Notes,
    /// The project, in the title block.
    pub project: String,
    /// The drawing number, in the title block.
    pub drawing_number: String,
    /// What the lengths are written in: millimetres, or feet and inches.
    pub units: UnitSystem,
    /// The language of every word on the sheet.
    pub language: Language,
    /// How the sheet looks: plain, or scanned, hand-drawn, clipped (see [`Look`]).
    pub look: Look,
}

impl DrawOptions {
    pub fn new(difficulty: Difficulty) -> DrawOptions {
        DrawOptions {
            notes: difficulty.notes(),
            project: "asmrep".into(),
            drawing_number: "A-101".into(),
            units: UnitSystem::Metric,
            language: Language::En,
            look: Look::default(),
        }
    }

    pub fn locale(&self) -> Locale {
        Locale {
            units: self.units,
            language: self.language,
        }
    }
}

impl Default for DrawOptions {
    fn default() -> DrawOptions {
        DrawOptions::new(Difficulty::Medium)
    }
}

/// The shop drawing of `rules` on the wall `elem`, as `layout` (the compiler's result for the
/// two) lays it: an SVG sheet, A3 landscape, in millimetres.
pub fn drawing_svg(rules: &AsmRep, elem: &ElemRep, layout: &WallLayout, options: &DrawOptions) -> String {
    let wall_name = elem.wall.name.as_deref().unwrap_or(&elem.wall.id);
    let locale = options.locale();
    let words = locale.words();
    let picture = elevation::Picture::new(rules, elem, layout, locale);
    let plans = plan::Plans::new(rules, layout, locale);
    let view = sheet::elevation_view(picture.extent(), if plans.is_some() { plan::STRIP } else { 0.0 });
    let unit = detail::UnitDetail::new(&rules.block);
    // Lettered after detail A (the unit) and B (the plans, when drawn).
    let details = line_detail::details(&picture, if plans.is_some() { 'C' } else { 'B' });
    let mut svg = svg::Svg::new(
        sheet::WIDTH,
        sheet::HEIGHT,
        &locale::fill(words.sheet_title, &[&options.project, wall_name]),
        options.look,
        unit.width_dimension(),
    );
    sheet::frame(&mut svg, if plans.is_some() { plan::STRIP } else { 0.0 });
    picture.draw(&mut svg, &view, options.notes, wall_name, &details);
    for detail in &details {
        detail.draw(&mut svg, &picture);
    }
    if let Some(plans) = &plans {
        plans.draw(&mut svg, sheet::BAND - plan::STRIP);
    }
    notes::draw(
        &mut svg,
        words.notes,
        &notes::notes(rules, &picture, options.notes),
    );
    unit.draw(&mut svg, locale);
    sheet::legend(&mut svg, locale);
    sheet::title_block(
        &mut svg,
        &sheet::Title {
            project: &options.project,
            wall: wall_name,
            drawing_number: &options.drawing_number,
            scale: view.scale,
            detail_scale: unit.scale(),
            enlarged: details.iter().map(|d| (d.letter, d.scale)).collect(),
            locale,
        },
    );
    svg.finish()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn notes_and_difficulties_parse_from_their_names() {
        for note in Note::ALL {
            assert_eq!(note.name().parse::<Note>(), Ok(note));
        }
        for difficulty in Difficulty::ALL {
            assert_eq!(difficulty.name().parse::<Difficulty>(), Ok(difficulty));
        }
        let err = "bonds".parse::<Note>().unwrap_err();
        assert!(
            err.contains("unit, bond, offset, joints, layout, anchor, edge"),
            "{err}"
        );
        assert!("extreme"
            .parse::<Difficulty>()
            .unwrap_err()
            .contains("easy, medium, hard"));
    }

    #[test]
    fn a_set_holds_exactly_the_notes_put_in() {
        let set: Notes = [Note::Bond, Note::Edge].into_iter().collect();
        for note in Note::ALL {
            assert_eq!(
                set.contains(note),
                matches!(note, Note::Bond | Note::Edge),
                "{note:?}"
            );
        }
        assert!(Note::ALL
            .iter()
            .all(|&n| Notes::ALL.contains(n) && !Notes::NONE.contains(n)));
        assert_eq!(Notes::ALL.without(Note::Unit).with(Note::Unit), Notes::ALL);
    }

    #[test]
    fn each_harder_preset_states_fewer_facts() {
        let stated = |d: Difficulty| Note::ALL.iter().filter(|&&n| d.notes().contains(n)).count();
        assert_eq!(stated(Difficulty::Easy), Note::ALL.len());
        assert!(stated(Difficulty::Medium) < stated(Difficulty::Easy));
        assert!(stated(Difficulty::Hard) < stated(Difficulty::Medium));
        let medium = Difficulty::Medium.notes();
        assert!(!medium.contains(Note::Bond) && !medium.contains(Note::Offset));
        assert!(
            Difficulty::Hard.notes().contains(Note::Edge),
            "no picture shows the edge policy"
        );
    }
}
