//! The sheet's language and units: every word the drawing writes, in English, German and
//! Dutch as masons on site say it, and every number, as the site measures (millimetres with a
//! decimal point or comma, or feet and inches to 1/16 in). The other draw modules write no word
//! or number of their own: they take it from here.
//!
//! A sentence with values is a template whose `{}` are filled in order ([`fill`]); each
//! language's templates take the same values in the same order.

use super::UnitSystem;
use crate::asmrep::{Anchor, Bond, CourseLay, Levelling, Mode, NarrowPier, Top};
use crate::format_length::{feet_inches, figure_on_drawing, on_drawing};
use crate::syntax::format::ratio;

/// The language of the sheet's words.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Language {
    #[default]
    En,
    De,
    Nl,
}

impl Language {
    pub const ALL: [Language; 3] = [Language::En, Language::De, Language::Nl];

    /// The name on the command line (`--language de`), the ISO 639-1 code.
    pub fn name(self) -> &'static str {
        match self {
            Language::En => "en",
            Language::De => "de",
            Language::Nl => "nl",
        }
    }

    pub(super) fn words(self) -> &'static Words {
        match self {
            Language::En => &EN,
            Language::De => &DE,
            Language::Nl => &NL,
        }
    }
}

impl std::str::FromStr for Language {
    type Err = String;

    fn from_str(s: &str) -> Result<Language, String> {
        Language::ALL.into_iter().find(|l| l.name() == s).ok_or_else(|| {
            format!(
                "unknown language `{s}`: expected one of {}",
                super::names(&Language::ALL.map(Language::name))
            )
        })
    }
}

/// How a sheet writes: its words and its numbers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Locale {
    pub units: UnitSystem,
    pub language: Language,
}

impl Locale {
    pub(super) fn words(self) -> &'static Words {
        self.language.words()
    }

    /// A drawn length whose unit the sheet states once (dimension chains, detail A, levels):
    /// `82.9`, `82,9`; in feet and inches always with its marks, `2'-2 1/4"`.
    pub fn figure(self, mm: f64) -> String {
        match self.units {
            UnitSystem::Metric => self.decimal_mark(figure_on_drawing(mm)),
            UnitSystem::Imperial => feet_inches(mm),
        }
    }

    /// A length with its unit, in a note or label: `12.5 mm`, `12,5 mm`, `1/2"`.
    pub fn length(self, mm: f64) -> String {
        match self.units {
            UnitSystem::Metric => self.decimal_mark(on_drawing(mm)),
            UnitSystem::Imperial => feet_inches(mm),
        }
    }

    /// `8–14 mm`, `1/4"–1/2"`.
    pub fn range(self, min: f64, max: f64) -> String {
        format!("{}–{}", self.figure(min), self.length(max))
    }

    /// A unit's size, length × width × height: `240 × 115 × 71 mm`, `7 5/8" × 3 5/8" × 2 1/4"`.
    pub fn size(self, length: f64, width: f64, height: f64) -> String {
        format!(
            "{} × {} × {}",
            self.figure(length),
            self.figure(width),
            self.length(height)
        )
    }

    /// A ratio, as the rules write it: `1/3`, or a decimal with the language's mark.
    pub fn ratio(self, value: f64) -> String {
        self.decimal_mark(ratio(value))
    }

    /// The title block's "Dimensions" field: `mm`, or `ft-in (1/16")`.
    pub(super) fn dimensions(self) -> &'static str {
        match self.units {
            UnitSystem::Metric => "mm",
            UnitSystem::Imperial => "ft-in (1/16\")",
        }
    }

    /// Note 1: which units the sheet's lengths are in.
    pub(super) fn dimensions_note(self) -> &'static str {
        let words = self.words();
        match self.units {
            UnitSystem::Metric => words.dimensions_metric,
            UnitSystem::Imperial => words.dimensions_imperial,
        }
    }

    /// German and Dutch write a decimal comma.
    fn decimal_mark(self, number: String) -> String {
        match self.language {
            Language::En => number,
            Language::De | Language::Nl => number.replace('.', ","),
        }
    }
}

/// `template` with its `{}` replaced by `values`, in order.
pub(super) fn fill(template: &str, values: &[&str]) -> String {
    let mut out = String::with_capacity(template.len() + 16);
    let mut values = values.iter();
    let mut parts = template.split("{}");
    out.push_str(parts.next().unwrap_or_default());
    for part in parts {
        out.push_str(values.next().copied().unwrap_or_default());
        out.push_str(part);
    }
    debug_assert!(values.next().is_none(), "more values than slots in {template:?}");
    out
}

/// Every word of the sheet in one language. Templates (`{}`) are noted with what fills them.
pub(super) struct Words {
    // Sheet and title block.
    /// The SVG's title: project, wall.
    pub sheet_title: &'static str,
    pub project: &'static str,
    pub title: &'static str,
    /// The drawing's title: wall.
    pub drawing_title: &'static str,
    pub drawing_contents: &'static str,
    pub drawing_number: &'static str,
    pub scale: &'static str,
    pub sheet: &'static str,
    pub dimensions: &'static str,
    // Legend.
    pub legend: &'static str,
    pub whole_unit: &'static str,
    pub cut_unit: &'static str,
    pub opening: &'static str,
    pub existing_structure: &'static str,
    pub layout_line_ll: &'static str,
    pub lintel: &'static str,
    // Views.
    /// Wall.
    pub elevation_title: &'static str,
    pub detail_unit: &'static str,
    /// Plan number, course number, the course's words, scale.
    pub plan_title: &'static str,
    /// The enlarged details (letter): the foot of the layout line, the perpends of three
    /// courses; and the tag of a centre line the layout line is shifted from.
    pub detail_foot: &'static str,
    pub detail_perpends: &'static str,
    pub centre_line: &'static str,
    pub stretcher_course: &'static str,
    pub header_course: &'static str,
    pub flemish_course: &'static str,
    // The elevation's labels.
    /// Its height.
    pub levelling_course: &'static str,
    pub sill: &'static str,
    pub head: &'static str,
    pub top: &'static str,
    pub gauge_rod: &'static str,
    /// The bearing.
    pub lintel_bearing: &'static str,
    /// What the line is set on.
    pub layout_line_label: &'static str,
    /// What lies on the line.
    pub anchor_label: &'static str,
    /// The joint's width.
    pub head_joint: &'static str,
    pub bed_joint: &'static str,
    /// A reference structure's words by its IFC class (without `Ifc` and a `StandardCase` or
    /// `ElementedCase`), and the words for any other; `None`: the class's own words.
    pub structures: &'static [(&'static str, &'static str)],
    pub structure: Option<&'static str>,
    // The layout line's reference.
    pub wall_centre: &'static str,
    /// The reference, the shift.
    pub shifted_right: &'static str,
    pub shifted_left: &'static str,
    /// The opening's label.
    pub opening_centre: &'static str,
    pub an_opening_centre: &'static str,
    /// The structure's words.
    pub finish_face: &'static str,
    /// The shift, the face.
    pub from_face: &'static str,
    pub behind_face: &'static str,
    pub unit_centre: &'static str,
    pub unit_edge: &'static str,
    pub joint_centre: &'static str,
    // Notes.
    pub notes: &'static str,
    pub dimensions_metric: &'static str,
    pub dimensions_imperial: &'static str,
    /// `NF ` or nothing, the size, `, clay brick` or nothing.
    pub units_note: &'static str,
    /// The material.
    pub units_material_only: &'static str,
    pub units_see_detail: &'static str,
    pub no_offset: &'static str,
    /// The ratio.
    pub offset: &'static str,
    /// The overlap.
    pub overlap: &'static str,
    /// The bond, the offset, the overlap or nothing.
    pub bond_note: &'static str,
    /// The bond, the overlap or nothing.
    pub bond_only_note: &'static str,
    /// The offset.
    pub courses_note: &'static str,
    pub bond: fn(Bond) -> &'static str,
    /// The head joint, the bed joint.
    pub joints_note: &'static str,
    /// The range, the least levelling course, where it goes, the tolerance, the top or
    /// nothing.
    pub gauge_note: &'static str,
    pub at_the_base: &'static str,
    pub at_the_top: &'static str,
    pub top_open: &'static str,
    pub both_ways: &'static str,
    pub one_way_from_face: &'static str,
    pub one_way: &'static str,
    /// The reference, the mode.
    pub layout_note: &'static str,
    /// The anchor's words.
    pub anchor_note: &'static str,
    /// The least cut, the joint range, the remainder absorbed.
    pub edge_note: &'static str,
    /// What is done with a narrow pier.
    pub pier_note: &'static str,
    pub pier_filled: &'static str,
    pub pier_left: &'static str,
    pub one_course: &'static str,
    /// The number of courses.
    pub courses: &'static str,
    /// The courses, `, material` or nothing, the bearing.
    pub lintel_note: &'static str,
}

impl Words {
    pub(super) fn anchor(&self, anchor: Anchor) -> &'static str {
        match anchor {
            Anchor::UnitCenter => self.unit_centre,
            Anchor::UnitEdge => self.unit_edge,
            Anchor::JointCenter => self.joint_centre,
        }
    }

    pub(super) fn course(&self, lay: CourseLay) -> &'static str {
        match lay {
            CourseLay::Stretcher => self.stretcher_course,
            CourseLay::Header => self.header_course,
            CourseLay::Flemish => self.flemish_course,
        }
    }

    pub(super) fn levelling(&self, levelling: Levelling) -> &'static str {
        match levelling {
            Levelling::Base => self.at_the_base,
            Levelling::Top => self.at_the_top,
        }
    }

    pub(super) fn top(&self, top: Top) -> &'static str {
        match top {
            Top::Closed => "",
            Top::Open => self.top_open,
        }
    }

    /// How units are set out from the line; `from_face` when the line is a finish face.
    pub(super) fn mode(&self, mode: Mode, from_face: bool) -> &'static str {
        match mode {
            Mode::Grid => self.both_ways,
            Mode::Linear if from_face => self.one_way_from_face,
            Mode::Linear => self.one_way,
        }
    }

    pub(super) fn pier(&self, pier: NarrowPier) -> &'static str {
        match pier {
            NarrowPier::Fill => self.pier_filled,
            NarrowPier::Leave => self.pier_left,
        }
    }

    pub(super) fn lintel_courses(&self, courses: u32) -> String {
        match courses {
            1 => self.one_course.to_string(),
            n => fill(self.courses, &[&n.to_string()]),
        }
    }

    /// A reference structure by its IFC class: `IfcColumn` → `column`, `Stütze`.
    pub(super) fn structure(&self, class: &str) -> String {
        let name = class.strip_prefix("Ifc").unwrap_or(class);
        let Some(other) = self.structure else {
            return words_of_class(name);
        };
        let base = ["StandardCase", "ElementedCase"]
            .iter()
            .find_map(|case| name.strip_suffix(case))
            .unwrap_or(name);
        self.structures
            .iter()
            .find(|(class, _)| *class == base)
            .map_or(other, |(_, words)| words)
            .to_string()
    }
}

/// `CurtainWall` → `curtain wall`; `structure` for no name.
fn words_of_class(name: &str) -> String {
    let mut words = String::with_capacity(name.len() + 4);
    for (i, c) in name.chars().enumerate() {
        if c.is_uppercase() && i > 0 {
            words.push(' ');
        }
        words.extend(c.to_lowercase());
    }
    if words.is_empty() {
        "structure".into()
    } else {
        words
    }
}

const EN: Words = Words {
    sheet_title: "{} — brickwork layout, wall {}",
    project: "Project",
    title: "Title",
    drawing_title: "Brickwork layout — wall {}",
    drawing_contents: "elevation, unit detail, notes",
    drawing_number: "Drawing no.",
    scale: "Scale",
    sheet: "Sheet",
    dimensions: "Dimensions",
    legend: "LEGEND",
    whole_unit: "whole unit",
    cut_unit: "cut unit",
    opening: "opening",
    existing_structure: "existing structure",
    layout_line_ll: "layout line LL",
    lintel: "lintel",
    elevation_title: "ELEVATION — WALL {}",
    detail_unit: "DETAIL A — UNIT",
    plan_title: "DETAIL B{} — PLAN, COURSE {} ({}), {}",
    detail_foot: "DETAIL {} — FOOT OF LL",
    detail_perpends: "DETAIL {} — PERPENDS",
    centre_line: "CL",
    stretcher_course: "stretcher course",
    header_course: "header course",
    flemish_course: "Flemish course",
    levelling_course: "levelling course {}",
    sill: "sill",
    head: "head",
    top: "top",
    gauge_rod: "gauge rod",
    lintel_bearing: "lintel, bearing {}",
    layout_line_label: "layout line: {}",
    anchor_label: "anchor: {} on LL",
    head_joint: "head joint {}",
    bed_joint: "bed joint {}",
    structures: &[],
    structure: None,
    wall_centre: "centre of the wall",
    shifted_right: "{}, shifted {} to the right",
    shifted_left: "{}, shifted {} to the left",
    opening_centre: "centre of opening {}",
    an_opening_centre: "centre of the opening",
    finish_face: "finish face of the {}",
    from_face: "{} from the {}, into the wall",
    behind_face: "{} behind the {}",
    unit_centre: "unit centre",
    unit_edge: "unit edge",
    joint_centre: "head joint centre",
    notes: "NOTES",
    dimensions_metric: "Dimensions in mm.",
    dimensions_imperial: "Dimensions in feet and inches, to the nearest 1/16\".",
    units_note: "Units: {}{}{}.",
    units_material_only: "Units: {}, size see detail A.",
    units_see_detail: "Units: see detail A.",
    no_offset: "no offset",
    offset: "{} offset",
    overlap: ", overlap min. {}",
    bond_note: "Bond: {}, {}{}.",
    bond_only_note: "Bond: {}{}.",
    courses_note: "Courses: {} between courses.",
    bond: Bond::words,
    joints_note: "Joints: head joints {}, bed joints {}.",
    gauge_note:
        "Gauge rod: bed joints {}, else a levelling course (min. {}) {}; tolerance {} at sills and heads{}.",
    at_the_base: "at the base",
    at_the_top: "at the top",
    top_open: "; the top is left open",
    both_ways: "units set out both ways from LL",
    one_way_from_face: "units set out from LL in one direction, away from the face",
    one_way: "units set out from LL in one direction",
    layout_note: "Layout line LL: {}; {}.",
    anchor_note: "Anchor: a {} on LL.",
    edge_note:
        "Edge: min. cut {}, joint tolerance {}, remainders up to {} taken up by the joints at the wall ends.",
    pier_note: "Piers narrower than the min. cut: {}.",
    pier_filled: "filled with a short cut",
    pier_left: "left for in-situ work",
    one_course: "1 course",
    courses: "{} courses",
    lintel_note: "Lintels: {} high{}, bearing {} at each jamb.",
};

/// German, as on a Polier's drawing (DIN 1053 / EN 1996 terms).
const DE: Words = Words {
    sheet_title: "{} — Verlegeplan Mauerwerk, Wand {}",
    project: "Projekt",
    title: "Titel",
    drawing_title: "Verlegeplan Mauerwerk — Wand {}",
    drawing_contents: "Ansicht, Steindetail, Hinweise",
    drawing_number: "Zeichnungsnr.",
    scale: "Maßstab",
    sheet: "Blatt",
    dimensions: "Maße",
    legend: "LEGENDE",
    whole_unit: "ganzer Stein",
    cut_unit: "geschnittener Stein",
    opening: "Öffnung",
    existing_structure: "bestehendes Bauteil",
    layout_line_ll: "Achse LL",
    lintel: "Sturz",
    elevation_title: "ANSICHT — WAND {}",
    detail_unit: "DETAIL A — STEIN",
    plan_title: "DETAIL B{} — GRUNDRISS, SCHICHT {} ({}), {}",
    detail_foot: "DETAIL {} — FUSSPUNKT ACHSE LL",
    detail_perpends: "DETAIL {} — STOSSFUGEN",
    centre_line: "Mitte",
    stretcher_course: "Läuferschicht",
    header_course: "Binderschicht",
    flemish_course: "flämische Schicht",
    levelling_course: "Ausgleichsschicht {}",
    sill: "Brüstungshöhe",
    head: "Sturzhöhe",
    top: "Mauerkrone",
    gauge_rod: "Höhenlatte",
    lintel_bearing: "Sturz, Auflager {}",
    layout_line_label: "Achse: {}",
    anchor_label: "Bezugspunkt: {} auf LL",
    head_joint: "Stoßfuge {}",
    bed_joint: "Lagerfuge {}",
    structures: &[
        ("Column", "Stütze"),
        ("Slab", "Decke"),
        ("Member", "Stab"),
        ("Wall", "Wand"),
        ("CurtainWall", "Vorhangfassade"),
        ("Beam", "Träger"),
    ],
    structure: Some("Bauteil"),
    wall_centre: "Wandmitte",
    shifted_right: "{}, um {} nach rechts versetzt",
    shifted_left: "{}, um {} nach links versetzt",
    opening_centre: "Mitte Öffnung {}",
    an_opening_centre: "Mitte der Öffnung",
    finish_face: "Vorderkante {}",
    from_face: "{} von {}, in die Wand hinein",
    behind_face: "{} hinter {}",
    unit_centre: "Steinmitte",
    unit_edge: "Steinkante",
    joint_centre: "Stoßfugenmitte",
    notes: "HINWEISE",
    dimensions_metric: "Maße in mm.",
    dimensions_imperial: "Maße in Fuß und Zoll, auf 1/16\" gerundet.",
    units_note: "Steine: {}{}{}.",
    units_material_only: "Steine: {}, Format siehe Detail A.",
    units_see_detail: "Steine: siehe Detail A.",
    no_offset: "kein Versatz",
    offset: "Versatz {}",
    overlap: ", Überbindemaß min. {}",
    bond_note: "Verband: {}, {}{}.",
    bond_only_note: "Verband: {}{}.",
    courses_note: "Schichten: {} von Schicht zu Schicht.",
    bond: german_bond,
    joints_note: "Fugen: Stoßfugen {}, Lagerfugen {}.",
    gauge_note: "Schichtenmaß: Lagerfugen {}, sonst eine Ausgleichsschicht (min. {}) {}; Toleranz {} an Brüstung und Sturz{}.",
    at_the_base: "am Wandfuß",
    at_the_top: "unter der Mauerkrone",
    top_open: "; die Mauerkrone bleibt offen",
    both_ways: "Steine von LL aus nach beiden Seiten eingeteilt",
    one_way_from_face: "Steine von LL aus in eine Richtung eingeteilt, von der Vorderkante weg",
    one_way: "Steine von LL aus in eine Richtung eingeteilt",
    layout_note: "Achse LL: {}; {}.",
    anchor_note: "Bezugspunkt: {} auf LL.",
    edge_note: "Rand: Passstücke min. {}, Fugentoleranz {}, Reste bis {} in den Fugen an den Wandenden aufgenommen.",
    pier_note: "Pfeiler schmaler als die Mindestlänge: {}.",
    pier_filled: "mit einem kurzen Passstück geschlossen",
    pier_left: "für Ortarbeiten freigelassen",
    one_course: "1 Schicht",
    courses: "{} Schichten",
    lintel_note: "Stürze: {} hoch{}, Auflager {} je Seite.",
};

fn german_bond(bond: Bond) -> &'static str {
    match bond {
        Bond::Stack => "Stapelverband",
        Bond::Running => "Läuferverband",
        Bond::Header => "Binderverband",
        Bond::English => "Blockverband",
        Bond::EnglishCross => "Kreuzverband",
        Bond::Dutch => "Holländischer Verband",
        Bond::Flemish => "Flämischer Verband",
        Bond::Custom => "Verband nach den angegebenen Schichten",
    }
}

/// Dutch, as a metselaar reads a werktekening.
const NL: Words = Words {
    sheet_title: "{} — metselwerktekening, muur {}",
    project: "Project",
    title: "Titel",
    drawing_title: "Metselwerktekening — muur {}",
    drawing_contents: "aanzicht, steendetail, opmerkingen",
    drawing_number: "Tekeningnr.",
    scale: "Schaal",
    sheet: "Blad",
    dimensions: "Maten",
    legend: "LEGENDA",
    whole_unit: "hele steen",
    cut_unit: "gezaagde steen",
    opening: "sparing",
    existing_structure: "bestaande constructie",
    layout_line_ll: "uitzetlijn LL",
    lintel: "latei",
    elevation_title: "AANZICHT — MUUR {}",
    detail_unit: "DETAIL A — STEEN",
    plan_title: "DETAIL B{} — PLATTEGROND, LAAG {} ({}), {}",
    detail_foot: "DETAIL {} — VOET UITZETLIJN LL",
    detail_perpends: "DETAIL {} — STOOTVOEGEN",
    centre_line: "hart",
    stretcher_course: "streklaag",
    header_course: "koppenlaag",
    flemish_course: "Vlaamse laag",
    levelling_course: "vereffeningslaag {}",
    sill: "borstwering",
    head: "bovenkant sparing",
    top: "bovenkant muur",
    gauge_rod: "maatlat",
    lintel_bearing: "latei, oplegging {}",
    layout_line_label: "uitzetlijn: {}",
    anchor_label: "uitgangspunt: {} op LL",
    head_joint: "stootvoeg {}",
    bed_joint: "lintvoeg {}",
    structures: &[
        ("Column", "kolom"),
        ("Slab", "vloer"),
        ("Member", "staaf"),
        ("Wall", "muur"),
        ("CurtainWall", "vliesgevel"),
        ("Beam", "balk"),
    ],
    structure: Some("constructie"),
    wall_centre: "midden van de muur",
    shifted_right: "{}, {} naar rechts verschoven",
    shifted_left: "{}, {} naar links verschoven",
    opening_centre: "midden van sparing {}",
    an_opening_centre: "midden van de sparing",
    finish_face: "afwerkvlak van de {}",
    from_face: "{} vanaf het {}, de muur in",
    behind_face: "{} achter het {}",
    unit_centre: "midden van een steen",
    unit_edge: "kant van een steen",
    joint_centre: "midden van een stootvoeg",
    notes: "OPMERKINGEN",
    dimensions_metric: "Maten in mm.",
    dimensions_imperial: "Maten in feet en inches, op 1/16\" afgerond.",
    units_note: "Stenen: {}{}{}.",
    units_material_only: "Stenen: {}, formaat zie detail A.",
    units_see_detail: "Stenen: zie detail A.",
    no_offset: "geen verspringing",
    offset: "verspringing {}",
    overlap: ", overlapping min. {}",
    bond_note: "Verband: {}, {}{}.",
    bond_only_note: "Verband: {}{}.",
    courses_note: "Lagen: {} per laag.",
    bond: dutch_bond,
    joints_note: "Voegen: stootvoegen {}, lintvoegen {}.",
    gauge_note: "Lagenmaat: lintvoegen {}, anders een vereffeningslaag (min. {}) {}; tolerantie {} bij borstwering en latei{}.",
    at_the_base: "onderaan",
    at_the_top: "bovenaan",
    top_open: "; de bovenkant blijft open",
    both_ways: "stenen vanaf LL naar beide kanten uitgezet",
    one_way_from_face: "stenen vanaf LL in één richting uitgezet, van het afwerkvlak af",
    one_way: "stenen vanaf LL in één richting uitgezet",
    layout_note: "Uitzetlijn LL: {}; {}.",
    anchor_note: "Uitgangspunt: {} op LL.",
    edge_note: "Rand: passtukken min. {}, voegtolerantie {}, resten tot {} opgenomen in de voegen aan de muureinden.",
    pier_note: "Penanten smaller dan het kleinste passtuk: {}.",
    pier_filled: "gedicht met een kort passtuk",
    pier_left: "opengelaten voor werk ter plaatse",
    one_course: "1 laag",
    courses: "{} lagen",
    lintel_note: "Lateien: {} hoog{}, oplegging {} aan elke zijde.",
};

fn dutch_bond(bond: Bond) -> &'static str {
    match bond {
        Bond::Stack => "stapelverband",
        // Not halfsteensverband, which names the 1/2 offset only: the offset is a note of its own.
        Bond::Running => "strekkend verband",
        Bond::Header => "koppenverband",
        Bond::English => "staand verband",
        Bond::EnglishCross => "kruisverband",
        Bond::Dutch => "Hollands verband",
        Bond::Flemish => "Vlaams verband",
        Bond::Custom => "verband volgens de opgegeven lagen",
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn languages_parse_from_their_names() {
        for language in Language::ALL {
            assert_eq!(language.name().parse::<Language>(), Ok(language));
        }
        assert!("fr".parse::<Language>().unwrap_err().contains("en, de, nl"));
    }

    #[test]
    fn templates_fill_in_order() {
        assert_eq!(fill("{} — wall {}", &["p", "W1"]), "p — wall W1");
        assert_eq!(fill("no slots", &[]), "no slots");
        assert_eq!(fill("{}{}{}.", &["a", "", "c"]), "ac.");
    }

    #[test]
    fn every_language_has_the_slots_of_english() {
        let slots = |t: &str| t.matches("{}").count();
        for language in [Language::De, Language::Nl] {
            let (en, other) = (&EN, language.words());
            for (a, b) in [
                (en.sheet_title, other.sheet_title),
                (en.drawing_title, other.drawing_title),
                (en.elevation_title, other.elevation_title),
                (en.plan_title, other.plan_title),
                (en.detail_foot, other.detail_foot),
                (en.detail_perpends, other.detail_perpends),
                (en.levelling_course, other.levelling_course),
                (en.lintel_bearing, other.lintel_bearing),
                (en.layout_line_label, other.layout_line_label),
                (en.anchor_label, other.anchor_label),
                (en.head_joint, other.head_joint),
                (en.bed_joint, other.bed_joint),
                (en.shifted_right, other.shifted_right),
                (en.shifted_left, other.shifted_left),
                (en.opening_centre, other.opening_centre),
                (en.finish_face, other.finish_face),
                (en.from_face, other.from_face),
                (en.behind_face, other.behind_face),
                (en.units_note, other.units_note),
                (en.units_material_only, other.units_material_only),
                (en.offset, other.offset),
                (en.overlap, other.overlap),
                (en.bond_note, other.bond_note),
                (en.bond_only_note, other.bond_only_note),
                (en.courses_note, other.courses_note),
                (en.joints_note, other.joints_note),
                (en.gauge_note, other.gauge_note),
                (en.layout_note, other.layout_note),
                (en.anchor_note, other.anchor_note),
                (en.edge_note, other.edge_note),
                (en.pier_note, other.pier_note),
                (en.courses, other.courses),
                (en.lintel_note, other.lintel_note),
            ] {
                assert_eq!(slots(a), slots(b), "{language:?}: {b:?} for {a:?}");
            }
        }
    }

    #[test]
    fn numbers_follow_the_language_and_the_units() {
        let metric = |language| Locale {
            units: UnitSystem::Metric,
            language,
        };
        assert_eq!(metric(Language::En).length(12.5), "12.5 mm");
        assert_eq!(metric(Language::De).length(12.5), "12,5 mm");
        assert_eq!(metric(Language::Nl).figure(82.94), "82,9");
        assert_eq!(metric(Language::De).range(10.0, 14.0), "10–14 mm");
        assert_eq!(metric(Language::En).size(240.0, 115.0, 71.0), "240 × 115 × 71 mm");
        assert_eq!(metric(Language::De).ratio(0.25), "1/4");
        let imperial = Locale {
            units: UnitSystem::Imperial,
            language: Language::De,
        };
        assert_eq!(
            imperial.size(193.675, 92.075, 57.15),
            "7 5/8\" × 3 5/8\" × 2 1/4\""
        );
        assert_eq!(imperial.range(6.35, 12.7), "1/4\"–1/2\"");
        assert_eq!(imperial.dimensions(), "ft-in (1/16\")");
    }

    #[test]
    fn structures_read_as_words_of_the_language() {
        assert_eq!(EN.structure("IfcColumn"), "column");
        assert_eq!(EN.structure("IfcCurtainWall"), "curtain wall");
        assert_eq!(EN.structure("Ifc"), "structure");
        assert_eq!(DE.structure("IfcColumnStandardCase"), "Stütze");
        assert_eq!(NL.structure("IfcSlab"), "vloer");
        assert_eq!(DE.structure("IfcFooting"), "Bauteil");
    }
}
