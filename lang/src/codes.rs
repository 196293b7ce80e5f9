//! Every diagnostic code of asmrep, by the stage that reports it, with a one-line title: for
//! the docs and for `asmc explain CODE`. Codes are stable: a code is never reused for another
//! problem. A stage owns a range: `E04xx` errors and `W04xx` warnings are IFC reading's.
//! Codes a stage names as constants (`elem::codes`) are listed by those constants.

use crate::elem;

/// One stage of the pipeline and the codes it reports.
pub struct Stage {
    /// As the listing heads it.
    pub name: &'static str,
    /// The two digits after the letter that all its codes share: `04` for `E04xx` and `W04xx`.
    pub range: &'static str,
    /// Errors first, then warnings, each in order.
    pub codes: &'static [CodeInfo],
}

pub struct CodeInfo {
    pub code: &'static str,
    pub title: &'static str,
}

pub static STAGES: &[Stage] = &[
    Stage {
        name: "rule language — syntax",
        range: "00",
        codes: &[
            CodeInfo {
                code: "E0001",
                title: "unexpected token: the line does not read as `name = value` or a section",
            },
            CodeInfo {
                code: "E0002",
                title: "a text has no closing quote",
            },
            CodeInfo {
                code: "E0003",
                title: "a `{` is never closed",
            },
            CodeInfo {
                code: "E0004",
                title: "a fact is missing its `=`",
            },
            CodeInfo {
                code: "E0005",
                title: "a fact has no value",
            },
            CodeInfo {
                code: "E0006",
                title: "a `}` closes nothing",
            },
            CodeInfo {
                code: "E0007",
                title: "a number that cannot be used (zero denominator, or far too large)",
            },
            CodeInfo {
                code: "E0008",
                title: "the `asmrep` header names a version that does not exist, or none",
            },
            CodeInfo {
                code: "E0009",
                title: "a character that is not part of the rule language",
            },
            CodeInfo {
                code: "E0010",
                title: "the file ends in the middle of a fact (it looks cut off)",
            },
            CodeInfo {
                code: "E0011",
                title: "sections nested far deeper than the language needs",
            },
            CodeInfo {
                code: "W0001",
                title: "the file does not start with the `asmrep 1` header",
            },
        ],
    },
    Stage {
        name: "rule language — names and imports",
        range: "01",
        codes: &[
            CodeInfo {
                code: "E0101",
                title: "unknown section (not `block`, `pattern` or `layout`)",
            },
            CodeInfo {
                code: "E0102",
                title: "unknown field for this section",
            },
            CodeInfo {
                code: "E0103",
                title: "unknown value for this field",
            },
            CodeInfo {
                code: "E0104",
                title: "unknown name: no definition or format of that name is visible",
            },
            CodeInfo {
                code: "E0105",
                title: "a `use` or `std::` path that names no module of the standard library",
            },
            CodeInfo {
                code: "E0106",
                title: "an imported file cannot be read",
            },
            CodeInfo {
                code: "E0107",
                title: "imports form a cycle",
            },
            CodeInfo {
                code: "E0108",
                title: "two definitions have the same name",
            },
            CodeInfo {
                code: "E0109",
                title: "a definition is built from itself",
            },
            CodeInfo {
                code: "E0110",
                title: "a definition of the wrong kind (a pattern where a unit format is expected, …)",
            },
            CodeInfo {
                code: "E0111",
                title: "an imported file has errors",
            },
            CodeInfo {
                code: "E0112",
                title: "a section is given twice",
            },
            CodeInfo {
                code: "E0113",
                title: "a named definition inside a section (definitions go at the top level)",
            },
            CodeInfo {
                code: "E0114",
                title: "a section where a value is expected, or a value where a section is expected",
            },
            CodeInfo {
                code: "E0115",
                title: "`use` inside a section (imports go at the top level)",
            },
            CodeInfo {
                code: "W0101",
                title: "an import that is never used",
            },
            CodeInfo {
                code: "W0102",
                title: "the rules of an imported file are not used, only its definitions",
            },
        ],
    },
    Stage {
        name: "rule language — types and units",
        range: "02",
        codes: &[
            CodeInfo {
                code: "E0201",
                title: "a length without its unit",
            },
            CodeInfo {
                code: "E0202",
                title: "unknown unit of length",
            },
            CodeInfo {
                code: "E0203",
                title: "a value of the wrong type",
            },
            CodeInfo {
                code: "E0204",
                title: "a ratio written with a unit",
            },
            CodeInfo {
                code: "E0205",
                title: "a size that is not three lengths `l x w x h`",
            },
            CodeInfo {
                code: "E0206",
                title: "a range whose minimum is larger than its maximum",
            },
        ],
    },
    Stage {
        name: "rule language — rules",
        range: "03",
        codes: &[
            CodeInfo {
                code: "E0301",
                title: "a required section or field is missing",
            },
            CodeInfo {
                code: "E0302",
                title: "a field is set twice in the same section",
            },
            CodeInfo {
                code: "E0303",
                title: "the offset ratio is outside [0, 1)",
            },
            CodeInfo {
                code: "E0304",
                title: "a length out of range (a negative joint, a unit dimension of zero)",
            },
            CodeInfo {
                code: "E0305",
                title: "a value that contradicts the bond (a stack bond with an offset)",
            },
            CodeInfo {
                code: "E0306",
                title: "the head joint lies outside the joint range",
            },
            CodeInfo {
                code: "E0307",
                title: "the minimum cut is longer than the unit",
            },
            CodeInfo {
                code: "E0308",
                title: "`absorb` is more than the joint range lets the head joints take",
            },
            CodeInfo {
                code: "E0309",
                title: "both `unit` and `size` in one block",
            },
            CodeInfo {
                code: "W0301",
                title: "`opening` is given but the layout is not `opening_center`",
            },
            CodeInfo {
                code: "W0302",
                title: "a legal value that is almost certainly a slip (a running bond with offset 0)",
            },
        ],
    },
    Stage {
        name: "IFC reading",
        range: "04",
        codes: &[
            CodeInfo {
                code: elem::codes::NOT_STEP,
                title: "the model is not IFC in STEP text (.ifcXML, .ifcZIP, …), or is over 4 GiB",
            },
            CodeInfo {
                code: elem::codes::TRUNCATED,
                title: "the model ends inside a comment, string, instance or section (it looks cut off)",
            },
            CodeInfo {
                code: elem::codes::SYNTAX,
                title: "malformed STEP text (an entity number defined twice, a bad parameter list)",
            },
            CodeInfo {
                code: elem::codes::UNKNOWN_SCHEMA,
                title: "the header names no schema, or one that is not IFC2X3, IFC4 or IFC4X3",
            },
            CodeInfo {
                code: elem::codes::DANGLING_REFERENCE,
                title: "a reference to an entity `#n` that is not in the file",
            },
            CodeInfo {
                code: elem::codes::BAD_ATTRIBUTE,
                title: "an attribute holds the wrong kind of value, or refers to a complex instance",
            },
            CodeInfo {
                code: elem::codes::PLACEMENT_CYCLE,
                title: "placements form a cycle: each is placed relative to the next",
            },
            CodeInfo {
                code: elem::codes::NO_BODY,
                title: "a wall or opening has no body this reader can use, so its size cannot be known",
            },
            CodeInfo {
                code: elem::codes::UNSUPPORTED_GEOMETRY,
                title: "a profile or curve of a type this reader does not support",
            },
            CodeInfo {
                code: elem::codes::BAD_ELEM_JSON,
                title: "an ElemRep JSON file that does not parse or describes an impossible wall",
            },
            CodeInfo {
                code: elem::codes::COMPLEX_SKIPPED,
                title: "complex instances `#n=(A(…)B(…))` were skipped",
            },
            CodeInfo {
                code: elem::codes::NOT_A_BOX,
                title: "a wall is not a straight box: its axis, body and quantities disagree on the length",
            },
            CodeInfo {
                code: elem::codes::CLIPPED_BODY,
                title: "a wall's body is clipped (a gable, a sloped top): the unclipped height is used",
            },
            CodeInfo {
                code: elem::codes::CURVED_AXIS,
                title: "a wall's axis is not a straight line: the frame follows its chord",
            },
            CodeInfo {
                code: elem::codes::THICKNESS_MISMATCH,
                title: "a wall's material layers and its body disagree on the thickness: the layers are used",
            },
            CodeInfo {
                code: elem::codes::PARTIAL_OPENING,
                title: "an opening lies outside the wall (left out), or does not pass through it (a recess)",
            },
            CodeInfo {
                code: elem::codes::NO_LENGTH_UNIT,
                title: "the model has no length unit: lengths are read as metres",
            },
            CodeInfo {
                code: elem::codes::REFERENCE_NOT_TOUCHING,
                title: "the reference chosen with `--reference` does not touch an end of the wall",
            },
            CodeInfo {
                code: elem::codes::NO_AXIS,
                title: "a wall has no usable axis: the frame follows its placement, the length its body",
            },
            CodeInfo {
                code: elem::codes::IGNORED_ITEM,
                title: "a representation item that is not read: that part of the shape is ignored",
            },
        ],
    },
    Stage {
        name: "compiler",
        range: "05",
        codes: &[
            CodeInfo {
                code: "E0501",
                title: "a wall's axes are not a right-handed orthonormal frame (or not finite numbers)",
            },
            CodeInfo {
                code: "E0502",
                title: "a rule value the compiler cannot lay out (a unit dimension of 0, an offset of 1, …)",
            },
            CodeInfo {
                code: "E0503",
                title: "a wall whose length, height or thickness is not a positive length",
            },
            CodeInfo {
                code: "E0504",
                title: "`align = opening_center` on a wall without an opening",
            },
            CodeInfo {
                code: "E0505",
                title: "`opening` names an opening the wall does not have",
            },
            CodeInfo {
                code: "E0507",
                title: "`align = finish_face` on a wall without a reference structure",
            },
            CodeInfo {
                code: "E0508",
                title: "the unit is wider than the wall",
            },
            CodeInfo {
                code: "E0510",
                title: "no course fits: the unit is taller than the wall",
            },
            CodeInfo {
                code: "E0517",
                title: "an opening with impossible bounds (x_min ≥ x_max or z_min ≥ z_max)",
            },
            CodeInfo {
                code: "E0520",
                title: "a wall that would take more units than the compiler lays (are its lengths in mm?)",
            },
            CodeInfo {
                code: "E0530",
                title: "the rules given as JSON are not an AsmRep document",
            },
            CodeInfo {
                code: "W0506",
                title: "several openings and none named in the layout: the first along the wall is used",
            },
            CodeInfo {
                code: "W0509",
                title: "the unit is narrower than the wall: one leaf is laid, centred in the thickness",
            },
            CodeInfo {
                code: "W0511",
                title: "the top course does not reach the top of the wall",
            },
            CodeInfo {
                code: "W0512",
                title: "the sill of an opening is not on a course line",
            },
            CodeInfo {
                code: "W0513",
                title: "the head of an opening is not on a course line: a gap is left over the lintel",
            },
            CodeInfo {
                code: "W0514",
                title: "pieces shorter than `min_cut` were dropped beside openings",
            },
            CodeInfo {
                code: "W0515",
                title: "a course too short for the edge policy is divided into equal cut units",
            },
            CodeInfo {
                code: "W0516",
                title: "no unit fits in a course: what is left to lay is shorter than `min_cut`",
            },
            CodeInfo {
                code: "W0518",
                title: "an opening lies outside the wall and is ignored",
            },
            CodeInfo {
                code: "W0519",
                title: "units rest on nothing (over a dropped sliver)",
            },
        ],
    },
    Stage {
        name: "verifier",
        range: "06",
        codes: &[
            CodeInfo {
                code: "E0601",
                title: "the spec's header is wrong (`format`, `length_unit`, `quaternion` or `source.wall_id`)",
            },
            CodeInfo {
                code: "E0602",
                title: "the wall's axes are not a right-handed orthonormal frame, or its size is not positive",
            },
            CodeInfo {
                code: "E0603",
                title: "two units have the same id",
            },
            CodeInfo {
                code: "E0604",
                title: "a unit sticks out of the wall, or its box is empty",
            },
            CodeInfo {
                code: "E0605",
                title: "a unit lies in an opening",
            },
            CodeInfo {
                code: "E0606",
                title: "a unit's size, position or orientation does not match its box and the wall",
            },
            CodeInfo {
                code: "E0607",
                title: "a unit that does not match the unit size (too long, wrong width or height, whole but cut)",
            },
            CodeInfo {
                code: "E0608",
                title: "a cut unit is a sliver, shorter than `min_cut`",
            },
            CodeInfo {
                code: "E0609",
                title: "a unit or gap in a course the wall cannot hold, or a unit off its course's height",
            },
            CodeInfo {
                code: "E0610",
                title: "units overlap in a course",
            },
            CodeInfo {
                code: "E0611",
                title: "a gap that could hold a unit, or is not what its kind allows",
            },
            CodeInfo {
                code: "E0612",
                title: "a head joint outside `joint_range`",
            },
            CodeInfo {
                code: "E0613",
                title: "part of a course is empty and not declared as a gap",
            },
            CodeInfo {
                code: "E0614",
                title: "units, joints, openings and gaps do not add up to the course or to the wall face",
            },
            CodeInfo {
                code: "E0615",
                title: "a unit's `supports` or `lintel` is not what is under it",
            },
            CodeInfo {
                code: "E0616",
                title: "the sequence lays a unit twice, never, or one that does not exist",
            },
            CodeInfo {
                code: "E0617",
                title: "the sequence lays a unit before one that carries it",
            },
        ],
    },
    Stage {
        name: "formalization",
        range: "07",
        codes: &[
            CodeInfo {
                code: "E0701",
                title: "the model's answer is not valid JSON",
            },
            CodeInfo {
                code: "E0702",
                title: "the model's answer is JSON but not an AsmRep (a field missing or of the wrong type)",
            },
        ],
    },
];

impl Stage {
    /// `IFC reading (E04xx, W04xx)`: its name and the ranges it has codes in.
    pub fn heading(&self) -> String {
        let ranges: Vec<String> = ['E', 'W']
            .into_iter()
            .filter(|&letter| self.codes.iter().any(|c| c.code.starts_with(letter)))
            .map(|letter| format!("{letter}{}xx", self.range))
            .collect();
        format!("{} ({})", self.name, ranges.join(", "))
    }
}

/// The code (in any case) and the stage that reports it.
pub fn explain(code: &str) -> Option<(&'static Stage, &'static CodeInfo)> {
    STAGES.iter().find_map(|stage| {
        let info = stage.codes.iter().find(|c| c.code.eq_ignore_ascii_case(code))?;
        Some((stage, info))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::BTreeSet;
    use std::path::Path;

    fn listed() -> BTreeSet<&'static str> {
        STAGES.iter().flat_map(|s| s.codes).map(|c| c.code).collect()
    }

    /// Adds the code literals (`"E0201"`, constants' values included) of every source file under
    /// `dir` but this one to `used`.
    fn codes_in_sources(dir: &Path, used: &mut BTreeSet<String>) {
        for entry in std::fs::read_dir(dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                codes_in_sources(&path, used);
            } else if path.extension().is_some_and(|e| e == "rs") && !path.ends_with("src/codes.rs") {
                let text = std::fs::read_to_string(&path).unwrap();
                for w in text.as_bytes().windows(7) {
                    if w[0] == b'"'
                        && matches!(w[1], b'E' | b'W')
                        && w[2..6].iter().all(u8::is_ascii_digit)
                        && w[6] == b'"'
                    {
                        used.insert(String::from_utf8(w[1..6].to_vec()).unwrap());
                    }
                }
            }
        }
    }

    /// Every code written anywhere in the sources has a title here, and every listed code is
    /// written somewhere: a new code without a title, or a title left behind, fails.
    #[test]
    fn the_list_matches_the_sources() {
        let mut used = BTreeSet::new();
        let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
        // Formalization reports its codes from its own crate.
        for dir in [manifest.join("src"), manifest.join("../formalize/src")] {
            codes_in_sources(&dir, &mut used);
        }
        let listed: BTreeSet<String> = listed().into_iter().map(String::from).collect();
        let untitled: Vec<&String> = used.difference(&listed).collect();
        let unused: Vec<&String> = listed.difference(&used).collect();
        assert!(
            untitled.is_empty(),
            "codes in the sources without a title here: {untitled:?}"
        );
        assert!(
            unused.is_empty(),
            "codes listed here that no source writes: {unused:?}"
        );
    }

    /// Each stage keeps to its range, the ranges and each stage's codes are in order, and no code
    /// is listed twice: the listing reads in order and `explain` finds one answer.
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
            for info in stage.codes {
                let code = info.code.as_bytes();
                assert!(
                    code.len() == 5
                        && matches!(code[0], b'E' | b'W')
                        && &info.code[1..3] == stage.range
                        && code[3..].iter().all(u8::is_ascii_digit),
                    "{} is not a code of {}",
                    info.code,
                    stage.name
                );
            }
            for pair in stage.codes.windows(2) {
                assert!(
                    pair[0].code < pair[1].code,
                    "{} before {}",
                    pair[0].code,
                    pair[1].code
                );
            }
        }
    }

    #[test]
    fn explain_finds_a_code_in_any_case_with_its_stage() {
        let (stage, info) = explain("e0201").unwrap();
        assert_eq!((stage.range, info.code), ("02", "E0201"));
        assert_eq!(stage.heading(), "rule language — types and units (E02xx)");
        assert!(explain("E0299").is_none());
    }
}
