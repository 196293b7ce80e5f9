//! Every diagnostic code of asmrep, by the stage that reports it, with a one-line title: for
//! the docs and for `asmc explain CODE`. Codes are stable: a code is never reused for another
//! problem. A stage owns a range: `E04xx` errors and `W04xx` warnings are IFC reading's.
//!
//! The one table below makes [`Code`] and [`STAGES`]: a code used anywhere must be listed here
//! (or it does not compile), and a code listed twice is a duplicate variant (which does not
//! compile either).

use serde::{Serialize, Serializer};

/// One stage of the pipeline and the codes it reports.
#[derive(Debug)]
pub struct Stage {
    /// As the listing heads it.
    pub name: &'static str,
    /// The two digits after the letter that all its codes share: `04` for `E04xx` and `W04xx`.
    pub range: &'static str,
    /// Errors first, then warnings, each in order.
    pub codes: &'static [Code],
}

/// Each stage with its range, and each of its codes with its title.
macro_rules! codes {
    ($(stage $name:literal, $range:literal { $($code:ident: $title:literal,)* })*) => {
        /// A stable diagnostic code: `E…` for errors, `W…` for warnings.
        #[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
        pub enum Code {
            $($(#[doc = $title] $code,)*)*
        }

        impl Code {
            /// As it is written: `"E0601"`.
            pub const fn as_str(self) -> &'static str {
                match self {
                    $($(Code::$code => stringify!($code),)*)*
                }
            }

            /// What it reports, in one line.
            pub const fn title(self) -> &'static str {
                match self {
                    $($(Code::$code => $title,)*)*
                }
            }
        }

        pub static STAGES: &[Stage] = &[
            $(Stage {
                name: $name,
                range: $range,
                codes: &[$(Code::$code),*],
            },)*
        ];
    };
}

codes! {
    stage "rule language — syntax", "00" {
        E0001: "unexpected token: the line does not read as `name = value` or a section",
        E0002: "a text has no closing quote",
        E0003: "a `{` is never closed",
        E0004: "a fact is missing its `=`",
        E0005: "a fact has no value",
        E0006: "a `}` closes nothing",
        E0007: "a number that cannot be used (zero denominator, or far too large)",
        E0008: "the `asmrep` header names a version that does not exist, or none",
        E0009: "a character that is not part of the rule language",
        E0010: "the file ends in the middle of a fact (it looks cut off)",
        E0011: "sections nested far deeper than the language needs",
        W0001: "the file does not start with the `asmrep 1` header",
    }
    stage "rule language — names and imports", "01" {
        E0101: "unknown section (not `block`, `pattern`, `layout` or `lintel`)",
        E0102: "unknown field for this section",
        E0103: "unknown value for this field",
        E0104: "unknown name: no definition or format of that name is visible",
        E0105: "a `use` or `std::` path that names no module of the standard library",
        E0106: "an imported file cannot be read",
        E0107: "imports form a cycle",
        E0108: "two definitions have the same name",
        E0109: "a definition is built from itself",
        E0110: "a definition of the wrong kind (a pattern where a unit format is expected, …)",
        E0111: "an imported file has errors",
        E0112: "a section is given twice",
        E0113: "a named definition inside a section (definitions go at the top level)",
        E0114: "a section where a value is expected, or a value where a section is expected",
        E0115: "`use` inside a section (imports go at the top level)",
        W0101: "an import that is never used",
        W0102: "the rules of an imported file are not used, only its definitions",
    }
    stage "rule language — types and units", "02" {
        E0201: "a length without its unit",
        E0202: "unknown unit of length",
        E0203: "a value of the wrong type",
        E0204: "a ratio or a count written with a unit",
        E0205: "a size that is not three lengths `l x w x h`",
        E0206: "a range whose minimum is larger than its maximum",
    }
    stage "rule language — rules", "03" {
        E0301: "a required section or field is missing",
        E0302: "a field is set twice in the same section",
        E0303: "the offset ratio is outside [0, 1)",
        E0304: "a value out of range (a negative joint, a unit dimension of zero, a lintel of 0 courses)",
        E0305: "a value that contradicts the bond (a stack bond with an offset)",
        E0306: "the head joint lies outside the joint range",
        E0307: "the minimum cut is longer than the unit",
        E0308: "`absorb` is more than the joint range lets the head joints take",
        E0309: "both `unit` and `size` in one block",
        E0310: "a running bond whose offset cannot give the overlap",
        E0311: "the bed joint lies outside the bed-joint range",
        E0312: "the lowest levelling course is higher than the unit",
        E0313: "a custom bond without `course` sections",
        E0314: "`course` sections in a stack or running bond, whose courses are all stretchers shifted by `offset`",
        W0301: "`opening` is given but the layout is not `opening_center`",
        W0302: "a legal value that is almost certainly a slip (a running bond with offset 0)",
        W0303: "a field that does not apply with its section's other values (`overlap` with a stack bond, `offset` with a bond of courses)",
    }
    stage "IFC reading", "04" {
        E0401: "the model is not IFC in STEP text (.ifcXML, .ifcZIP, …), or is over 4 GiB",
        E0402: "the model ends inside a comment, string, instance or section (it looks cut off)",
        E0403: "malformed STEP text (an entity number defined twice, a bad parameter list)",
        E0404: "the header names no schema, or one that is not IFC2X3, IFC4 or IFC4X3",
        E0405: "a reference to an entity `#n` that is not in the file",
        E0406: "an attribute holds the wrong kind of value, or refers to a complex instance",
        E0407: "placements form a cycle: each is placed relative to the next",
        E0408: "a wall or opening has no body this reader can use, so its size cannot be known",
        E0409: "a profile or curve of a type this reader does not support",
        E0410: "an ElemRep JSON file that does not parse or describes an impossible wall",
        E0411: "a wall in the model that cannot be laid (a size not positive, a number not finite or beyond 1,000 km): it is left out",
        E0412: "a shape's items contain themselves (a boolean or mapped item in a cycle), or nest too deep",
        W0401: "complex instances `#n=(A(…)B(…))` were skipped",
        W0402: "a wall is not a straight box: its axis, body and quantities disagree on the length",
        W0403: "a wall's body is cut in a way not read as clip planes (a solid cut out, a bounded half-space short of the wall): its box is used there",
        W0404: "a wall's axis is not a straight line: the frame follows its chord",
        W0405: "a wall's material layers and its body disagree on the thickness: the layers are used",
        W0406: "an opening lies outside the wall (left out), or does not pass through it (a recess)",
        W0407: "the model has no length unit: lengths are read as metres",
        W0408: "the reference chosen with `--reference` does not touch an end of the wall",
        W0409: "a wall has no usable axis: the frame follows its placement, the length its body",
        W0410: "a representation item that is not read: that part of the shape is ignored",
    }
    stage "compiler", "05" {
        E0501: "a wall's axes are not a right-handed orthonormal frame (or not finite numbers)",
        E0502: "a rule value the compiler cannot lay out (a unit dimension of 0, an offset of 1, …)",
        E0503: "a wall whose length, height or thickness is not a positive length",
        E0504: "`align = opening_center` on a wall without an opening",
        E0505: "`opening` names an opening the wall does not have",
        E0507: "`align = finish_face` on a wall without a reference structure",
        E0508: "the unit is wider than the wall",
        E0510: "no course fits: the unit is taller than the wall",
        E0511: "the courses cannot reach the wall's top: a gap wider than a bed joint would be left under it",
        E0512: "the sill of an opening cannot be put on a course line: a gap wider than a bed joint would be left under it",
        E0513: "the head of an opening cannot be put on a course line: a gap wider than a bed joint would be left over it",
        E0514: "units would bear on less than half their length: the layout cannot be built",
        E0515: "a bond with headers in a wall it cannot fill: not one brick thick, leaves and collar joint that are not one brick, or no course with headers",
        E0517: "an opening with impossible bounds (x_min ≥ x_max or z_min ≥ z_max)",
        E0520: "a wall that would take more units than the compiler lays (are its lengths in mm?)",
        E0530: "the rules given as JSON are not an AsmRep document",
        E0541: "no layout of a stretch keeps its head joints the overlap from those of the courses next to it",
        E0542: "`finish_face` in linear mode with the reference face inside the wall, not at an end",
        W0506: "several openings and none named in the layout: the first along the wall is used",
        W0509: "the unit is narrower than the wall: one leaf is laid, centred in the thickness",
        W0518: "an opening lies outside the wall and is ignored",
        W0521: "(report) the gauge rod spreads bed joints inside `bed_joint_range` to put a course line on a sill, head or the top",
        W0522: "(report) the gauge rod lays levelling courses, units cut to height, to put a course line on a sill, head or the top",
        W0523: "the gauge rod cannot put a sill or head on a course line: the courses are cut around the opening there",
        W0524: "(report) the top is left open, as the rules ask (`top = open`)",
        W0531: "a lintel's bearing is cut short by the wall's end or another opening",
        W0540: "a pier too narrow for cuts of `min_cut`: filled with short cuts, or left for in-situ work",
    }
    stage "verifier", "06" {
        E0601: "the spec's header is wrong (`format`, `length_unit`, `quaternion` or `source.wall_id`)",
        E0602: "the wall's axes are not a right-handed orthonormal frame, or its size is not positive",
        E0603: "two units have the same id",
        E0604: "a unit sticks out of the wall, or its box is empty",
        E0605: "a unit lies in an opening",
        E0606: "a unit's size, position or orientation does not match its box and the wall",
        E0607: "a unit that does not match the unit size (too long, wrong width or height, whole but cut)",
        E0608: "a cut unit is a sliver, shorter than `min_cut` (a closer: than the queen closer, where that is less)",
        E0609: "a course off the gauge: its units at different heights, a bed joint outside `bed_joint_range`, or courses the wall cannot hold",
        E0610: "units overlap in a course",
        E0611: "a gap that could hold a unit, or is not what its kind allows",
        E0612: "a head joint outside `joint_range`",
        E0613: "part of a course is empty and not declared as a gap",
        E0614: "units, joints, openings and gaps do not add up to the course or to the wall face",
        E0615: "a unit's `supports` is not what is under it",
        E0616: "the sequence lays a unit twice, never, or one that does not exist",
        E0617: "the sequence lays a unit before one that carries it",
        E0618: "the `courses` records are not the wall's courses (numbered in order from the base, inside the wall, as high as their kind allows)",
        E0619: "a head joint closer than `pattern.overlap` to one in the course below or above (a straight joint)",
        E0620: "a hole: a gap wider than J_range's maximum that is not an opening, a lintel or a declared `shift` or `pier` gap",
        E0621: "a bed joint outside `layout.gauge.bed_joint_range`",
        E0622: "a gap under a sill wider than the bed-joint range's maximum (and the gauge tolerance)",
        E0623: "a gap over a head wider than the bed-joint range's maximum (and the gauge tolerance)",
        E0624: "a gap at the top wider than the bed-joint range's maximum, the top not left open",
        E0625: "an opening below the wall's top that no lintel carries",
        E0626: "a lintel bears less than `lintel.bearing` past a jamb",
        E0627: "a lintel not at its openings' head, not `lintel.courses` high or not the wall's thickness, or a unit listing openings that is not a lintel",
        E0628: "a unit bears on less than half its length",
        E0629: "a unit over an opening does not rest on a lintel",
        E0630: "the rules the spec carries do not check (a negative joint, a range upside down): no rule file gives them",
        E0631: "a collar joint (between the leaves of a wall) runs through more courses than the bond's courses allow: the leaves are not bonded",
        E0632: "a closer (a header cut along the wall) away from a stopped end, or shorter than a queen closer",
        E0633: "a course of a bond with headers whose rows leave part of the wall's thickness empty (a leaf missing)",
        E0634: "the precedence graph leaves out what carries a unit, names a unit that does not exist, or the sequence lays a unit before one that must come first",
        E0635: "the `laying` report is not what the sequence asks (its strategy, travel, stations or lead)",
        E0636: "a unit reaches beyond the wall's clipped top (a gable, a sloped top) and is not cut to it",
        E0637: "a raked unit's cut planes are not the wall's clips, do not cross its box, or its cut is not `rake`",
        E0640: "the building document is not what its walls' specs say (a wall or spec missing, a junction naming a wall it does not have)",
        E0641: "units of two walls overlap",
        E0642: "a junction is not laid as the building declares it: a bonded one without the walls taking the shared square in turns, a butt joint with a wall bonded into the other or without ties, or a wall leaving part of a course to a lower wall that has no such course",
        E0643: "what carries what across walls (`carried_across`) is not what is under the units",
        E0644: "the building's sequence lays a course twice, never, or before a course of another wall that carries it",
    }
    stage "formalization", "07" {
        E0701: "the model's answer is not valid JSON",
        E0702: "the model's answer is JSON but not an AsmRep (a field missing or of the wrong type)",
    }
    stage "re-planning", "08" {
        E0801: "the as-built file is not an as-built document (malformed JSON, an unknown field, the wrong `format`)",
        E0802: "the task spec is not what its rules lay (edited, corrupted, or re-planned already): re-plan the compiled spec",
        E0803: "the as-built file names a unit or a course the spec does not have, or one twice",
        E0804: "a unit measured as built rests on one that is not listed: what is built must be closed downwards",
        E0805: "a measured pose that cannot be the unit's: a position without an orientation, a quaternion not of unit length, a place far from its plan",
        E0806: "a course measured off the gauge rod that the bed joints cannot bring back by a course line carrying a sill, a head, a lintel or the top",
        E0807: "a deviation along the wall that the head joints in `joint_range` and a re-cut within `min_cut` .. a whole unit cannot absorb",
        W0821: "(report) planned units moved, re-cut or raised to meet what was built",
    }
    stage "IFC export", "09" {
        E0901: "the model cannot take the units: a schema the export does not write, no DATA section, `--tasks` for IFC2X3, a wall without placement or context",
        E0902: "the spec's wall (its GlobalId) is not in the model, could not be read, or is given by two specs",
        E0903: "the model's wall is not the spec's: its origin, axes or size differ (another model, or the model changed since the spec was compiled)",
        E0904: "a unit's `local` box disagrees with its position, orientation or size (a spec edited by hand)",
    }
    stage "building — the wall graph", "10" {
        W1001: "two walls meet at an angle other than 90°: the junction will be laid as a butt joint",
        W1002: "two walls meet at right angles but cannot be bonded (their courses differ, their bases differ, a lower wall's top is not level or not on the higher one's course lines, or one has no rules): laid as a butt joint",
        W1003: "the model connects two walls at an end or along a path where their geometry meets otherwise: the geometry is laid",
        W1004: "the model connects two walls that are farther apart than a wall is thick: no junction is laid there",
        W1005: "the model connects two walls that do not meet within the tolerance but are nearer than a wall is thick: the junction is laid as declared, the gap closed",
    }
    stage "project file", "11" {
        E1101: "the project file `asmrep.toml` is not TOML (a syntax error)",
        E1102: "an unknown key in the project file",
        E1103: "a value of the project file of the wrong type: a number for a path, an empty text, `walls` not `[[walls]]` tables",
        E1104: "a `thickness` in a `match` that is not a length with its unit (`\"300 mm\"`)",
        E1105: "a `class` in a `match` that is not an IFC wall class",
        E1106: "a `[[walls]]` without `rules`: no rule file for the walls it matches",
        W1101: "a `[[walls]]` without `match`, or with an empty one: it applies to every wall",
        W1102: "a `[[walls]]` that never applies: an earlier one matches every wall it does",
    }
}

impl Code {
    /// The stage that reports it.
    pub fn stage(self) -> &'static Stage {
        STAGES
            .iter()
            .find(|stage| stage.codes.contains(&self))
            .expect("the table puts every code in a stage")
    }

    /// The code written `text`, in any case.
    pub fn parse(text: &str) -> Option<Code> {
        STAGES
            .iter()
            .flat_map(|stage| stage.codes)
            .copied()
            .find(|code| code.as_str().eq_ignore_ascii_case(text))
    }
}

/// In the order of their text (every error before every warning), as diagnostics at one place
/// are listed.
impl Ord for Code {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.as_str().cmp(other.as_str())
    }
}

impl PartialOrd for Code {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}

impl std::fmt::Display for Code {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// As the string, which is what tools key on.
impl Serialize for Code {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        serializer.serialize_str(self.as_str())
    }
}

impl Stage {
    /// `IFC reading (E04xx, W04xx)`: its name and the ranges it has codes in.
    pub fn heading(&self) -> String {
        let ranges: Vec<String> = ['E', 'W']
            .into_iter()
            .filter(|&letter| self.codes.iter().any(|c| c.as_str().starts_with(letter)))
            .map(|letter| format!("{letter}{}xx", self.range))
            .collect();
        format!("{} ({})", self.name, ranges.join(", "))
    }
}

/// The code (in any case) and the stage that reports it.
pub fn explain(text: &str) -> Option<(&'static Stage, Code)> {
    let code = Code::parse(text)?;
    Some((code.stage(), code))
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::path::Path;

    /// Adds the text of every source file under `dir` but this one to `sources`.
    fn read_sources(dir: &Path, sources: &mut String) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                read_sources(&path, sources);
            } else if path.extension().is_some_and(|e| e == "rs") && !path.ends_with("src/codes.rs") {
                sources.push_str(&std::fs::read_to_string(&path).unwrap());
            }
        }
    }

    /// Every listed code is reported somewhere (as `Code::E0601`, or through a named constant
    /// that is): a title left behind after its check was removed fails.
    #[test]
    fn every_listed_code_is_used() {
        let mut sources = String::new();
        let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
        // Formalization reports its codes from its own crate.
        for dir in [manifest.join("src"), manifest.join("../formalize/src")] {
            read_sources(&dir, &mut sources);
        }
        let unused: Vec<Code> = STAGES
            .iter()
            .flat_map(|stage| stage.codes)
            .copied()
            .filter(|code| !sources.contains(&format!("Code::{code}")))
            .collect();
        assert!(
            unused.is_empty(),
            "codes listed here that no source reports: {unused:?}"
        );
    }

    /// Each stage keeps to its range, the ranges and each stage's codes are in order: the
    /// listing reads in order.
    #[test]
    fn stages_are_ordered_and_keep_to_their_ranges() {
        for pair in STAGES.windows(2) {
            assert!(
                pair[0].range < pair[1].range,
                "{} before {}",
                pair[0].name,
                pair[1].name
            );
        }
        for stage in STAGES {
            for code in stage.codes {
                let text = code.as_str();
                assert!(
                    text.len() == 5
                        && matches!(text.as_bytes()[0], b'E' | b'W')
                        && &text[1..3] == stage.range
                        && text[3..].bytes().all(|b| b.is_ascii_digit()),
                    "{code} is not a code of {}",
                    stage.name
                );
            }
            // Errors before warnings, each ascending: the order of the strings.
            for pair in stage.codes.windows(2) {
                assert!(
                    pair[0].as_str() < pair[1].as_str(),
                    "{} before {}",
                    pair[0],
                    pair[1]
                );
            }
        }
    }

    #[test]
    fn explain_finds_a_code_in_any_case_with_its_stage() {
        let (stage, code) = explain("e0201").unwrap();
        assert_eq!((stage.range, code), ("02", Code::E0201));
        assert_eq!(code.title(), "a length without its unit");
        assert_eq!(stage.heading(), "rule language — types and units (E02xx)");
        assert!(explain("E0299").is_none());
    }

    #[test]
    fn a_code_serializes_as_its_string() {
        assert_eq!(serde_json::to_string(&Code::W0531).unwrap(), "\"W0531\"");
    }
}
