//! Every diagnostic code of asmrep, by the stage that reports it, with a one-line title: for
//! the docs and for `asmc explain CODE`. Codes are stable: a code is never reused for another
//! problem. A stage owns a range: `E04xx` errors and `W04xx` warnings are IFC reading's.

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

    fn listed() -> BTreeSet<&'static str> {
        STAGES.iter().flat_map(|s| s.codes).map(|c| c.code).collect()
    }

    /// Every code written in the language's sources is listed, and every listed code is used.
    #[test]
    fn the_list_matches_the_sources() {
        let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("src");
        let mut used = BTreeSet::new();
        for dir in ["syntax", "check"] {
            for entry in std::fs::read_dir(root.join(dir)).unwrap() {
                let text = std::fs::read_to_string(entry.unwrap().path()).unwrap();
                for (i, _) in text.match_indices("\"E0").chain(text.match_indices("\"W0")) {
                    used.insert(text[i + 1..i + 6].to_string());
                }
            }
        }
        let listed: BTreeSet<String> = listed().into_iter().map(String::from).collect();
        assert_eq!(used, listed);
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
