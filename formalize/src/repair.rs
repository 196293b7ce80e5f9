//! Checker-guided repair: ask the model for the rules, check its answer, and while the checker
//! finds errors and rounds are left, send the diagnostics back and ask for the corrected file.
//! Warnings do not hold a file back; they are reported with it.

use super::client::{ChatModel, Message, ModelError, ResponseFormat, Role};
use super::extract::{json_text, rules_text};
use super::prompt::{drawing_request, repair_request, system_prompt, AnswerForm};
use asmrep::asmrep::AsmRep;
use asmrep::check::{analyze, StdlibOnly};
use asmrep::codes::Code;
use asmrep::diagnostic::{Diagnostic, Span};
use asmrep::source::{LineCol, LineIndex, SourceFile};
use asmrep::syntax::format_asmrep;

/// The answer is not JSON at all.
pub const INVALID_JSON: Code = Code::E0701;
/// The answer is JSON but not an AsmRep (a field missing, a value of the wrong type).
pub const NOT_AN_ASMREP: Code = Code::E0702;

/// A drawing, ready to send.
#[derive(Debug, Clone)]
pub struct Drawing {
    /// How the drawing is named to the model and in the written file's header (its file name).
    pub name: String,
    /// The image as a `data:` URL.
    pub image_data_url: String,
}

#[derive(Debug, Clone)]
pub struct Request {
    pub form: AnswerForm,
    /// What constrains the answer: must match `form`.
    pub response_format: ResponseFormat,
    /// Repair rounds allowed after the first answer.
    pub max_repairs: u32,
}

/// What formalization ended with.
#[derive(Debug, Clone)]
pub struct Outcome {
    /// The last answer as a rule file (in JSON mode, the AsmRep written as `.asm`; if even that
    /// failed, the JSON answer itself).
    pub file: SourceFile,
    /// The checker's findings on `file`; no errors means the file is clean.
    pub diagnostics: Vec<Diagnostic>,
    /// The lowered rules, when the file is clean.
    pub asmrep: Option<AsmRep>,
    /// Repair rounds used (model answers − 1).
    pub repairs: u32,
    /// The whole conversation, answers included.
    pub transcript: Vec<Message>,
}

impl Outcome {
    pub fn is_clean(&self) -> bool {
        !self.diagnostics.iter().any(Diagnostic::is_error)
    }
}

/// Runs the conversation. A model call that fails (after the client's own retries) ends it
/// with that error: a transport failure is not something the model can repair.
pub fn formalize(model: &dyn ChatModel, drawing: &Drawing, request: &Request) -> Result<Outcome, ModelError> {
    let mut transcript = vec![
        Message::text(Role::System, system_prompt(request.form)),
        drawing_request(&drawing.name, drawing.image_data_url.clone()),
    ];
    let mut repairs = 0;
    loop {
        let answer = model.complete(&transcript, &request.response_format)?;
        transcript.push(Message::text(Role::Assistant, answer.clone()));
        let read = read_answer(&answer, request.form, repairs);
        if read.diagnostics.iter().any(Diagnostic::is_error) && repairs < request.max_repairs {
            transcript.push(repair_request(&read.file, &read.diagnostics, read.converted));
            repairs += 1;
            continue;
        }
        return Ok(Outcome {
            file: read.file,
            diagnostics: read.diagnostics,
            asmrep: read.asmrep,
            repairs,
            transcript,
        });
    }
}

struct ReadAnswer {
    file: SourceFile,
    /// `file` is the model's JSON answer written as `.asm`, not its own text.
    converted: bool,
    diagnostics: Vec<Diagnostic>,
    asmrep: Option<AsmRep>,
}

/// The rule file in one answer, and what the checker says of it. Imports can only come from
/// the standard library: a file read off a drawing has no neighbours to import.
fn read_answer(answer: &str, form: AnswerForm, round: u32) -> ReadAnswer {
    let name = format!("answer {}", round + 1);
    let text = match form {
        AnswerForm::Text | AnswerForm::Grammar => rules_text(answer),
        AnswerForm::JsonSchema => {
            let json = SourceFile::new(format!("{name} (JSON)"), json_text(answer));
            match parse_asmrep(&json) {
                Ok(rep) => format_asmrep(&rep),
                Err(diagnostic) => {
                    return ReadAnswer {
                        file: json,
                        converted: false,
                        diagnostics: vec![*diagnostic],
                        asmrep: None,
                    }
                }
            }
        }
    };
    let file = SourceFile::new(format!("{name}.asm"), text);
    let analysis = analyze(&file, &StdlibOnly);
    ReadAnswer {
        file,
        converted: form == AnswerForm::JsonSchema,
        diagnostics: analysis.diagnostics,
        asmrep: analysis.asmrep,
    }
}

/// An AsmRep out of a JSON answer, or a diagnostic at the place serde gave up that names the
/// field (`pattern.offset`), so that the model knows which value to fix.
fn parse_asmrep(json: &SourceFile) -> Result<AsmRep, Box<Diagnostic>> {
    let mut deserializer = serde_json::Deserializer::from_str(&json.text);
    let parsed = match serde_path_to_error::deserialize::<_, AsmRep>(&mut deserializer) {
        Ok(rep) => deserializer.end().map(|()| rep).map_err(|e| (String::new(), e)),
        Err(error) => Err((error.path().to_string(), error.into_inner())),
    };
    parsed.map_err(|(path, e)| {
        let index = LineIndex::new(&json.text);
        let at = index.offset(
            &json.text,
            LineCol {
                line: e.line(),
                column: e.column(),
            },
        );
        // The character serde stopped at, whole (a span must not end inside one).
        let at = at.min(json.text.len());
        let width = json.text[at..].chars().next().map_or(0, char::len_utf8);
        let span = Span::new(at, at + width);
        let detail = e.to_string();
        let detail = detail
            .strip_suffix(&format!(" at line {} column {}", e.line(), e.column()))
            .unwrap_or(&detail);
        let (code, message) = match e.classify() {
            serde_json::error::Category::Data if path != "." => (
                NOT_AN_ASMREP,
                format!("the answer is not an AsmRep: `{path}`: {detail}"),
            ),
            serde_json::error::Category::Data => {
                (NOT_AN_ASMREP, format!("the answer is not an AsmRep: {detail}"))
            }
            _ => (INVALID_JSON, format!("the answer is not valid JSON: {detail}")),
        };
        Box::new(
            Diagnostic::error(code, span, message)
                .with_hint("answer with one JSON object of the AsmRep schema (`asmc schema asmrep`)"),
        )
    })
}

/// The file as written: a header naming where it came from, then the rules, in the canonical
/// layout of `asmc fmt` (the model's comments kept) when they parse.
pub fn written_text(outcome: &Outcome, drawing: &str, model: &str, form: AnswerForm) -> String {
    let mode = form.name();
    let rounds = repairs_text(outcome.repairs);
    let errors = outcome.diagnostics.iter().filter(|d| d.is_error()).count();
    let state = if errors == 0 {
        "checks clean".to_string()
    } else {
        format!("STILL HAS {errors} ERROR(S): run `asmc check` on it")
    };
    let rules = asmrep::syntax::format(&outcome.file.text).unwrap_or_else(|_| outcome.file.text.clone());
    format!(
        "# Formalized by `asmc formalize` from the drawing `{drawing}` with the model `{model}`\n\
         # ({mode} mode, {rounds}); {state}.\n{rules}"
    )
}

/// `1 repair round`, `3 repair rounds`.
pub fn repairs_text(repairs: u32) -> String {
    match repairs {
        1 => "1 repair round".to_string(),
        n => format!("{n} repair rounds"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_json_error_at_a_multibyte_character_spans_the_whole_character() {
        let json = SourceFile::new("answer.json", "{\"format\": ü}");
        let diagnostic = parse_asmrep(&json).unwrap_err();
        assert_eq!(diagnostic.code, INVALID_JSON);
        let span = diagnostic.span.expect("a JSON error has its place");
        let text = &json.text[span.start..span.end];
        assert_eq!(text, "ü");
        // And it renders.
        assert!(asmrep::report::render_human(&json, &[*diagnostic], false).contains("not valid JSON"));
    }
}
