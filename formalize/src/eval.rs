//! The extraction benchmark (paper §4.1, Table 1): formalize each drawing several times with
//! each model and count, field by field, how many of the valid runs recovered the ground truth.

use super::client::{ChatModel, ModelError};
use super::repair::{formalize, Drawing, Request};
use asmrep::asmrep::AsmRep;
use std::fmt::Write as _;

/// Whether a field is a category or a number (the paper's "Type" column).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FieldKind {
    Categorical,
    Numeric,
}

/// One row of the table: a field of the AsmRep, under the paper's name where it has one.
pub struct ScoredField {
    pub name: &'static str,
    pub kind: FieldKind,
    /// Whether `got` holds the value of `truth` (numbers to a micrometre).
    pub matches: fn(&AsmRep, &AsmRep) -> bool,
}

fn same(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-6
}

/// The rows, in the paper's order, then the fields the paper does not score.
pub static FIELDS: &[ScoredField] = &[
    ScoredField {
        name: "bond_type",
        kind: FieldKind::Categorical,
        matches: |t, g| t.pattern.bond == g.pattern.bond,
    },
    ScoredField {
        name: "offset_ratio",
        kind: FieldKind::Numeric,
        matches: |t, g| same(t.pattern.offset, g.pattern.offset),
    },
    ScoredField {
        name: "head_joint",
        kind: FieldKind::Numeric,
        matches: |t, g| same(t.pattern.head_joint, g.pattern.head_joint),
    },
    ScoredField {
        name: "bed_joint",
        kind: FieldKind::Numeric,
        matches: |t, g| same(t.pattern.bed_joint, g.pattern.bed_joint),
    },
    ScoredField {
        name: "layout_line",
        kind: FieldKind::Categorical,
        matches: |t, g| t.layout.align == g.layout.align,
    },
    ScoredField {
        name: "anchor_type",
        kind: FieldKind::Categorical,
        matches: |t, g| t.layout.anchor == g.layout.anchor,
    },
    ScoredField {
        name: "brick_dims",
        kind: FieldKind::Numeric,
        matches: |t, g| {
            same(t.block.length, g.block.length)
                && same(t.block.width, g.block.width)
                && same(t.block.height, g.block.height)
        },
    },
    ScoredField {
        name: "min_brick_size",
        kind: FieldKind::Numeric,
        matches: |t, g| same(t.layout.edge.min_cut, g.layout.edge.min_cut),
    },
    ScoredField {
        name: "joint_threshold",
        kind: FieldKind::Numeric,
        matches: |t, g| {
            same(t.layout.edge.joint_range.min, g.layout.edge.joint_range.min)
                && same(t.layout.edge.joint_range.max, g.layout.edge.joint_range.max)
        },
    },
    ScoredField {
        name: "offset_distance",
        kind: FieldKind::Numeric,
        matches: |t, g| same(t.layout.shift, g.layout.shift),
    },
    ScoredField {
        name: "absorb",
        kind: FieldKind::Numeric,
        matches: |t, g| same(t.layout.edge.absorb, g.layout.edge.absorb),
    },
    ScoredField {
        name: "layout_mode",
        kind: FieldKind::Categorical,
        matches: |t, g| t.layout.mode == g.layout.mode,
    },
    ScoredField {
        name: "material",
        kind: FieldKind::Categorical,
        matches: |t, g| t.block.material == g.block.material,
    },
    ScoredField {
        name: "overlap",
        kind: FieldKind::Numeric,
        matches: |t, g| same(t.pattern.overlap, g.pattern.overlap),
    },
    ScoredField {
        name: "narrow_pier",
        kind: FieldKind::Categorical,
        matches: |t, g| t.layout.edge.narrow_pier == g.layout.edge.narrow_pier,
    },
    ScoredField {
        name: "bed_joint_range",
        kind: FieldKind::Numeric,
        matches: |t, g| {
            let (t, g) = (&t.layout.gauge.bed_joint_range, &g.layout.gauge.bed_joint_range);
            same(t.min, g.min) && same(t.max, g.max)
        },
    },
    ScoredField {
        name: "levelling",
        kind: FieldKind::Categorical,
        matches: |t, g| t.layout.gauge.levelling == g.layout.gauge.levelling,
    },
    ScoredField {
        name: "levelling_min",
        kind: FieldKind::Numeric,
        matches: |t, g| same(t.layout.gauge.levelling_min, g.layout.gauge.levelling_min),
    },
    ScoredField {
        name: "gauge_tolerance",
        kind: FieldKind::Numeric,
        matches: |t, g| same(t.layout.gauge.tolerance, g.layout.gauge.tolerance),
    },
    ScoredField {
        name: "top",
        kind: FieldKind::Categorical,
        matches: |t, g| t.layout.gauge.top == g.layout.gauge.top,
    },
    ScoredField {
        name: "lintel_courses",
        kind: FieldKind::Numeric,
        matches: |t, g| t.lintel.courses == g.lintel.courses,
    },
    ScoredField {
        name: "lintel_bearing",
        kind: FieldKind::Numeric,
        matches: |t, g| same(t.lintel.bearing, g.lintel.bearing),
    },
    ScoredField {
        name: "lintel_material",
        kind: FieldKind::Categorical,
        matches: |t, g| t.lintel.material == g.lintel.material,
    },
];

pub fn field(name: &str) -> Option<&'static ScoredField> {
    FIELDS.iter().find(|f| f.name == name)
}

/// One drawing of the benchmark with its ground truth.
pub struct Case {
    /// The case's folder name.
    pub name: String,
    /// The column heading (`(a) stack`).
    pub label: String,
    pub truth: AsmRep,
    pub drawing: Drawing,
    /// The rows this drawing is scored on (the others show `—`), in [`FIELDS`] order.
    pub scored: Vec<&'static ScoredField>,
}

/// One formalization run.
#[derive(Debug, Clone)]
pub struct Run {
    pub case: usize,
    pub model: usize,
    /// 1-based.
    pub index: u32,
    /// The rules, when the run ended with a file that checks clean.
    pub rules: Option<AsmRep>,
    /// The rule file of the run's last answer (clean or not); empty if the endpoint failed.
    pub text: String,
    pub repairs: u32,
    /// Why the endpoint failed, for a run that got no answer.
    pub error: Option<String>,
}

pub struct Results {
    pub models: Vec<String>,
    pub runs_per_case: u32,
    pub runs: Vec<Run>,
}

/// Consecutive endpoint failures after which the benchmark stops: the endpoint is down, and
/// waiting out every remaining run's retries would tell nothing more.
pub const MAX_FAILURES_IN_A_ROW: usize = 3;

/// Runs every case `runs` times with every model, in a fixed order (case, model, run), so that
/// a scripted endpoint answers each request as planned. `progress` hears of each finished run.
pub fn evaluate(
    cases: &[Case],
    models: &[(String, &dyn ChatModel)],
    runs: u32,
    request: &Request,
    progress: &mut dyn FnMut(&Case, &str, &Run),
) -> Result<Results, ModelError> {
    let mut done = Vec::new();
    let mut failures_in_a_row = 0;
    for (c, case) in cases.iter().enumerate() {
        for (m, (model_name, model)) in models.iter().enumerate() {
            for index in 1..=runs {
                let run = match formalize(*model, &case.drawing, request) {
                    Ok(outcome) => {
                        failures_in_a_row = 0;
                        Run {
                            case: c,
                            model: m,
                            index,
                            // The checker lowers a file only when it has no error.
                            rules: outcome.asmrep,
                            text: outcome.file.text,
                            repairs: outcome.repairs,
                            error: None,
                        }
                    }
                    Err(error) => {
                        failures_in_a_row += 1;
                        if failures_in_a_row >= MAX_FAILURES_IN_A_ROW {
                            return Err(error);
                        }
                        Run {
                            case: c,
                            model: m,
                            index,
                            rules: None,
                            text: String::new(),
                            repairs: 0,
                            error: Some(error.to_string()),
                        }
                    }
                };
                progress(case, model_name, &run);
                done.push(run);
            }
        }
    }
    Ok(Results {
        models: models.iter().map(|(name, _)| name.clone()).collect(),
        runs_per_case: runs,
        runs: done,
    })
}

impl Results {
    fn runs_of(&self, case: usize, model: usize) -> impl Iterator<Item = &Run> {
        self.runs
            .iter()
            .filter(move |r| r.case == case && r.model == model)
    }

    /// `k/n`: runs that got `field` right of the valid runs, or `—` if the case does not score it.
    fn cell(&self, cases: &[Case], case: usize, model: usize, field: &ScoredField) -> String {
        if !cases[case].scored.iter().any(|f| std::ptr::eq(*f, field)) {
            return "—".into();
        }
        let valid: Vec<&AsmRep> = self
            .runs_of(case, model)
            .filter_map(|r| r.rules.as_ref())
            .collect();
        let correct = valid
            .iter()
            .filter(|got| (field.matches)(&cases[case].truth, got))
            .count();
        format!("{correct}/{}", valid.len())
    }

    /// The paper's Table 1: a row per field, a column per drawing and model, `k/n` in each
    /// cell; then the valid runs and the repair rounds they needed.
    pub fn markdown(&self, cases: &[Case]) -> String {
        let columns: Vec<(usize, usize)> = (0..cases.len())
            .flat_map(|c| (0..self.models.len()).map(move |m| (c, m)))
            .collect();
        let mut out = String::from("| Field | Type |");
        for &(c, m) in &columns {
            let _ = write!(out, " {} · {} |", cases[c].label, self.models[m]);
        }
        out.push_str("\n|---|---|");
        out.push_str(&"---|".repeat(columns.len()));
        out.push('\n');
        for field in FIELDS.iter().filter(|f| {
            cases
                .iter()
                .any(|c| c.scored.iter().any(|s| std::ptr::eq(*s, *f)))
        }) {
            let kind = match field.kind {
                FieldKind::Categorical => "Cat.",
                FieldKind::Numeric => "Num.",
            };
            let _ = write!(out, "| {} | {kind} |", field.name);
            for &(c, m) in &columns {
                let _ = write!(out, " {} |", self.cell(cases, c, m, field));
            }
            out.push('\n');
        }
        out.push_str("| valid runs | |");
        for &(c, m) in &columns {
            let valid = self.runs_of(c, m).filter(|r| r.rules.is_some()).count();
            let _ = write!(out, " {valid}/{} |", self.runs_of(c, m).count());
        }
        out.push_str("\n| repair rounds (mean) | |");
        for &(c, m) in &columns {
            let rounds: Vec<u32> = self
                .runs_of(c, m)
                .filter(|r| r.error.is_none())
                .map(|r| r.repairs)
                .collect();
            let mean = if rounds.is_empty() {
                "—".to_string()
            } else {
                format!(
                    "{:.1}",
                    f64::from(rounds.iter().sum::<u32>()) / rounds.len() as f64
                )
            };
            let _ = write!(out, " {mean} |");
        }
        out.push('\n');
        out
    }

    /// One line per run: the case, the model, whether it was valid, its repair rounds, and
    /// 1/0 per scored field (empty where the case does not score it or the run is not valid).
    pub fn csv(&self, cases: &[Case]) -> String {
        let mut out = String::from("case,model,run,valid,repair_rounds,error");
        for field in FIELDS {
            let _ = write!(out, ",{}", field.name);
        }
        out.push('\n');
        for run in &self.runs {
            let case = &cases[run.case];
            let _ = write!(
                out,
                "{},{},{},{},{},{}",
                csv_field(&case.name),
                csv_field(&self.models[run.model]),
                run.index,
                u8::from(run.rules.is_some()),
                run.repairs,
                csv_field(run.error.as_deref().unwrap_or(""))
            );
            for field in FIELDS {
                let scored = case.scored.iter().any(|f| std::ptr::eq(*f, field));
                let cell = match (&run.rules, scored) {
                    (Some(got), true) => u8::from((field.matches)(&case.truth, got)).to_string(),
                    _ => String::new(),
                };
                let _ = write!(out, ",{cell}");
            }
            out.push('\n');
        }
        out
    }
}

/// RFC 4180: quoted when it holds a comma, a quote or a line break.
fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::client::{Message, ResponseFormat};
    use crate::prompt::AnswerForm;
    use asmrep::check::{analyze, StdlibOnly};
    use asmrep::source::SourceFile;
    use std::cell::RefCell;

    /// Answers from a script, in order.
    struct Scripted(RefCell<Vec<Result<String, ModelError>>>);

    impl ChatModel for Scripted {
        fn complete(&self, _: &[Message], _: &ResponseFormat) -> Result<String, ModelError> {
            self.0.borrow_mut().remove(0)
        }
    }

    const RUNNING: &str = "asmrep 1\nblock {\n    size = 240 mm x 115 mm x 71 mm\n}\npattern {\n    bond = running\n}\nlayout {\n    align = wall_center\n    anchor = unit_center\n}\n";

    fn rules(text: &str) -> AsmRep {
        analyze(&SourceFile::new("t.asm", text), &StdlibOnly)
            .asmrep
            .unwrap()
    }

    fn case(scored: &[&str]) -> Case {
        Case {
            name: "b".into(),
            label: "(b) running".into(),
            truth: rules(RUNNING),
            drawing: Drawing {
                name: "b.png".into(),
                image_data_url: "data:image/png;base64,AA==".into(),
            },
            scored: FIELDS.iter().filter(|f| scored.contains(&f.name)).collect(),
        }
    }

    fn request() -> Request {
        Request {
            form: AnswerForm::Text,
            response_format: ResponseFormat::Text,
            max_repairs: 1,
        }
    }

    #[test]
    fn counts_correct_fields_of_valid_runs_only() {
        let stack = RUNNING.replace("running", "stack");
        let model = Scripted(RefCell::new(vec![
            Ok(RUNNING.into()),
            // Misread as stack bond: valid but wrong bond and offset.
            Ok(stack),
            // Never valid: two answers with errors.
            Ok("asmrep 1\n".into()),
            Ok("asmrep 1\npattern {\n}\n".into()),
        ]));
        let cases = [case(&["bond_type", "offset_ratio", "layout_line"])];
        let results = evaluate(&cases, &[("m".into(), &model)], 3, &request(), &mut |_, _, _| {}).unwrap();
        let table = results.markdown(&cases);
        assert!(table.contains("| bond_type | Cat. | 1/2 |"), "{table}");
        assert!(table.contains("| offset_ratio | Num. | 1/2 |"), "{table}");
        assert!(table.contains("| layout_line | Cat. | 2/2 |"), "{table}");
        assert!(!table.contains("head_joint"), "unscored everywhere: no row");
        assert!(table.contains("| valid runs | | 2/3 |"));
        assert!(table.contains("| repair rounds (mean) | | 0.3 |"), "{table}");
        let csv = results.csv(&cases);
        let lines: Vec<&str> = csv.lines().collect();
        assert_eq!(lines.len(), 4);
        assert!(lines[2].starts_with("b,m,2,1,0,,0,0,,,1,"), "{}", lines[2]);
        assert!(lines[3].starts_with("b,m,3,0,1,,,,"), "{}", lines[3]);
    }

    #[test]
    fn an_endpoint_that_keeps_failing_stops_the_benchmark() {
        let down = || Err(ModelError::Timeout { attempts: 1 });
        let model = Scripted(RefCell::new(vec![Ok(RUNNING.into()), down(), down(), down()]));
        let cases = [case(&["bond_type"])];
        let mut seen = 0;
        let result = evaluate(&cases, &[("m".into(), &model)], 5, &request(), &mut |_, _, _| {
            seen += 1
        });
        assert_eq!(result.err(), Some(ModelError::Timeout { attempts: 1 }));
        assert_eq!(
            seen, 3,
            "the run that worked and the two failures before the third"
        );
    }

    #[test]
    fn csv_fields_are_quoted_when_needed() {
        assert_eq!(csv_field("a,b"), "\"a,b\"");
        assert_eq!(csv_field("say \"x\""), "\"say \"\"x\"\"\"");
        assert_eq!(csv_field("plain"), "plain");
    }
}
