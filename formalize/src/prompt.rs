//! The messages sent to the model: the system prompt, the drawing request and the repair
//! request.
//!
//! The system prompt is generated from the checker's own tables — sections and fields with
//! their types, units, defaults and meanings (`check::schema`), the units the checker accepts,
//! the standard library's files and the design's example — so it cannot drift from the
//! language: a new field or enum value reaches the model with the next build.

use super::client::{Message, Part, Role};
use asmrep::check::schema::{DefaultRule, FieldSpec, FieldType, SECTIONS};
use asmrep::check::UNITS;
use asmrep::diagnostic::Diagnostic;
use asmrep::report;
use asmrep::source::SourceFile;
use asmrep::stdlib;
use std::fmt::Write as _;

/// How the model is asked to answer.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum AnswerForm {
    /// The rule file, in a fenced block.
    Text,
    /// One AsmRep JSON object, constrained by the AsmRep JSON Schema.
    JsonSchema,
    /// The rule file alone, constrained by the language's grammar.
    Grammar,
}

impl AnswerForm {
    /// As `--mode` names it.
    pub fn name(self) -> &'static str {
        match self {
            AnswerForm::Text => "text",
            AnswerForm::JsonSchema => "json-schema",
            AnswerForm::Grammar => "grammar",
        }
    }
}

const EXAMPLE: &str = include_str!("../../examples/design_sketch.asm");

/// The system prompt for `form`.
pub fn system_prompt(form: AnswerForm) -> String {
    let mut p = String::new();
    p.push_str(
        "You read shop drawings of brick walls and write down the bricklaying rules they show, \
         so that a robot can lay the wall. The rules are written in `.asm`, a small typed rule \
         language, and checked by a type checker; if the checker finds problems you will be \
         shown them and asked for a corrected file.\n\n\
         Read the whole drawing: the elevation (how the units and joints are drawn), the \
         dimension lines and callouts, the symbols on it (layout line, anchor mark, hatched \
         structures) and the title block with its notes. Whole units are drawn as outlines, cut \
         units shaded; openings are crossed; the structure the wall is laid against is hatched; \
         a detail may show one unit in front and end view with its dimensions. Write what the \
         drawing shows. A fact \
         that the drawing shows only as a picture (the bond, the layout line) counts as much as \
         one written in words. Leave out a field that the drawing does not give: its default \
         then applies. Never invent a value.\n\n\
         Enlarged details beside the elevation show what is small on it: the foot of the layout \
         line LL with the anchor mark drawn large and the line's shift from its face or centre \
         line dimensioned, and the perpends of a few courses with the step from each course's \
         perpend to the next one to its right above it: that step is the row offset times the \
         module (unit length plus head joint), so a step of a third of the module is an offset \
         of `1/3`, two thirds `2/3`.\n\n\
         Drawings come from sites: the notes may be in German or Dutch, with a decimal comma \
         (`82,9` is 82.9); a sheet in feet and inches writes `20'-4 3/8\"` for 20 ft 4-3/8 in and \
         `3/8\"` for 3/8 in. Write each length in the unit the sheet gives it (`7-5/8 in`, `240 mm`). A \
         scanned or hand-drawn sheet may be turned, grainy or cut off at an edge: read what is \
         there.\n\n",
    );
    language_section(&mut p);
    fields_section(&mut p);
    stdlib_section(&mut p);
    let _ = write!(p, "## Example\n\n```asm\n{EXAMPLE}```\n\n");
    p.push_str(match form {
        AnswerForm::Text => {
            "## Your answer\n\nAnswer with the complete rule file in one fenced block that starts \
             with ```asm and ends with ```. Nothing after the block.\n"
        }
        AnswerForm::JsonSchema => {
            "## Your answer\n\nAnswer with one JSON object in the AsmRep form that the response \
             schema describes: `\"format\": \"asmrep/1\"`, `\"length_unit\": \"mm\"`, every length a \
             number of millimetres, every field present; a field the drawing does not give takes \
             the default listed above (an optional text is `null`).\n"
        }
        AnswerForm::Grammar => {
            "## Your answer\n\nAnswer with the complete rule file and nothing else: no prose, no \
             code fence.\n"
        }
    });
    p
}

fn language_section(p: &mut String) {
    let units: Vec<String> = UNITS.iter().map(|(name, ..)| format!("`{name}`")).collect();
    let _ = write!(
        p,
        "## The language\n\n\
         * The first line is `asmrep 1`.\n\
         * `# …` starts a comment, to the end of the line.\n\
         * `use std::formats::NF` makes a unit format of the standard library usable by its name.\n\
         * Three sections: `block {{ … }}`, `pattern {{ … }}` and `layout {{ … }}`, which holds an \
         `edge {{ … }}` and a `gauge {{ … }}` section; two more, `lintel {{ … }}` and `sequence {{ … }}` \
         (the laying order, not on a drawing), may be left out. \
         One `field = value` per line.\n\
         * A section may start from a preset and change some fields: \
         `pattern = std::bonds::running with {{ head_joint = 12 mm }}`.\n\
         * Every length carries its unit: {}. Fractions are exact: `1/2`, `7-5/8 in`.\n\
         * Ratios and counts have no unit: `1/2`, `0.5`, `2`. Texts are in double quotes.\n\n",
        units.join(", ")
    );
}

fn fields_section(p: &mut String) {
    p.push_str("## Sections and fields\n\n");
    for section in SECTIONS {
        let place = match section.parent {
            Some(parent) => format!(" (inside `{}`)", parent.name()),
            None => String::new(),
        };
        let _ = writeln!(p, "### `{}`{place}: {}\n", section.name, section.meaning);
        for field in section.kind.fields() {
            field_entry(p, field);
        }
        p.push('\n');
    }
}

fn field_entry(p: &mut String, field: &FieldSpec) {
    let symbol = if field.symbol.is_empty() {
        String::new()
    } else {
        format!(" ({})", field.symbol)
    };
    let default = match field.default {
        DefaultRule::Section => String::new(),
        rule => format!(" Default: {}.", rule.describe()),
    };
    let _ = writeln!(
        p,
        "* `{}`{symbol}: {}. Write {}.{default} On a drawing: {}.",
        field.name,
        field.meaning,
        field.ty.expectation(),
        field.drawn_as
    );
    if let FieldType::Enum(values) = field.ty {
        for value in values.values {
            let _ = writeln!(
                p,
                "  * `{}`: {}. On a drawing: {}.",
                value.name, value.meaning, value.drawn_as
            );
        }
    }
}

fn stdlib_section(p: &mut String) {
    p.push_str("## The standard library\n\n");
    for module in stdlib::MODULES {
        let _ = write!(p, "`{}`:\n\n```asm\n{}```\n\n", module.path(), module.text);
    }
}

/// The first user message: the instruction and the drawing.
pub fn drawing_request(drawing_name: &str, image_data_url: String) -> Message {
    Message {
        role: Role::User,
        parts: vec![
            Part::Text(format!(
                "Here is the shop drawing `{drawing_name}`. Write its rule file."
            )),
            Part::Image(image_data_url),
        ],
    }
}

/// The repair request: the checker's diagnostics on `file` (the model's last answer as we read
/// it), in the JSON form of `asmc check --format json` with the offending line of each. When
/// the model did not write `file` itself (a JSON answer written as `.asm`), it is shown too, so
/// that the lines the diagnostics name can be found.
pub fn repair_request(file: &SourceFile, diagnostics: &[Diagnostic], converted: bool) -> Message {
    let report = report::to_json(file, diagnostics);
    let lines: Vec<&str> = file.text.lines().collect();
    let entries: Vec<serde_json::Value> = report
        .diagnostics
        .iter()
        .map(|d| {
            let mut entry = serde_json::to_value(d).expect("a diagnostic is plain JSON");
            if let Some(line) = d.line.checked_sub(1).and_then(|i| lines.get(i)) {
                entry["source_line"] = serde_json::Value::String(line.to_string());
            }
            entry
        })
        .collect();
    let json = serde_json::to_string_pretty(&entries).expect("plain JSON");
    let shown = if converted {
        format!(
            "Your answer, written as a rule file:\n\n```asm\n{}```\n\n",
            file.text
        )
    } else {
        String::new()
    };
    Message::text(
        Role::User,
        format!(
            "{shown}The checker found {} problem(s) in your answer (lines and columns count from 1):\n\n\
             ```json\n{json}\n```\n\n\
             Look at the drawing again where it helps, and answer with the whole corrected file.",
            entries.len()
        ),
    )
}

/// The AsmRep JSON Schema in the subset that OpenAI's strict structured output accepts (and
/// that vLLM, llama.cpp and Ollama read the same way): every property required (optional ones
/// may be `null`), no extra properties, `anyOf` for `oneOf`, no number formats.
pub fn strict_asmrep_schema() -> serde_json::Value {
    let mut schema = asmrep::asmrep::json_schema();
    if let Some(object) = schema.as_object_mut() {
        object.remove("$schema");
    }
    make_strict(&mut schema);
    schema
}

fn make_strict(schema: &mut serde_json::Value) {
    use serde_json::Value;
    match schema {
        Value::Object(object) => {
            if let Some(one_of) = object.remove("oneOf") {
                object.insert("anyOf".into(), one_of);
            }
            let numeric =
                matches!(object.get("type"), Some(Value::String(t)) if t == "number" || t == "integer");
            if numeric {
                object.remove("format");
            }
            if let Some(Value::Object(properties)) = object.get("properties") {
                let all: Vec<Value> = properties.keys().cloned().map(Value::String).collect();
                object.insert("required".into(), Value::Array(all));
                object.insert("additionalProperties".into(), Value::Bool(false));
            }
            object.values_mut().for_each(make_strict);
        }
        Value::Array(items) => items.iter_mut().for_each(make_strict),
        _ => {}
    }
}
