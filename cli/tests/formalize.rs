//! End-to-end tests of `asmc formalize` against a local scripted model endpoint: one folder per
//! case under `tests/formalize/`. Its `case.json` gives the command's extra arguments, the
//! script of replies (answer files of the folder, error statuses, delays) and the exit code;
//! the harness runs the real binary and snapshots what was written, what the user saw and what
//! the model was sent. Every case also checks the invariants: the request shape, the key never
//! shown, nothing written unless clean or `--force`, a written clean file that checks clean.

mod support;

use asmrep_formalize::client::image_data_url;
use serde::Deserialize;
use std::path::{Path, PathBuf};
use std::process::Command;
use std::time::Duration;
use support::mock_model::{MockModel, Recorded, Reply};

const KEY: &str = "sk-formalize-test-key";

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Case {
    #[serde(default)]
    args: Vec<String>,
    replies: Vec<ScriptedReply>,
    /// A file already at the output path.
    #[serde(default)]
    existing_output: Option<String>,
    exit: i32,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ScriptedReply {
    /// An answer: the file of the case folder holding the model's text.
    #[serde(default)]
    answer: Option<String>,
    /// An error status instead, with this body.
    #[serde(default)]
    status: Option<u16>,
    #[serde(default)]
    body: Option<String>,
    #[serde(default)]
    retry_after: Option<String>,
    #[serde(default)]
    delay_ms: u64,
}

impl ScriptedReply {
    fn reply(&self, dir: &Path) -> Reply {
        let reply = match (&self.answer, self.status) {
            (Some(file), None) => Reply::answer(&std::fs::read_to_string(dir.join(file)).unwrap()),
            (None, Some(status)) => Reply::status(status, self.body.clone().unwrap_or_default()),
            _ => panic!("a reply is an `answer` file or a `status`"),
        };
        let reply = match &self.retry_after {
            Some(seconds) => reply.with_header("Retry-After", seconds),
            None => reply,
        };
        reply.delayed(Duration::from_millis(self.delay_ms))
    }
}

fn asmc(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_asmc"))
        .args(args)
        .env("ASMREP_API_KEY", KEY)
        .env_remove("ASMREP_ENDPOINT")
        .env_remove("ASMREP_MODEL")
        .output()
        .expect("asmc runs")
}

fn drawing() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/formalize/drawing.png")
}

fn run_case(dir: &Path) {
    let case: Case = serde_json::from_str(&std::fs::read_to_string(dir.join("case.json")).unwrap()).unwrap();
    let server = MockModel::start(case.replies.iter().map(|r| r.reply(dir)).collect());
    let scratch = std::env::temp_dir().join(format!(
        "asmrep-formalize-{}-{}",
        std::process::id(),
        dir.file_name().unwrap().to_string_lossy()
    ));
    let _ = std::fs::remove_dir_all(&scratch);
    std::fs::create_dir_all(&scratch).unwrap();
    let drawing_path = scratch.join("drawing.png");
    std::fs::copy(drawing(), &drawing_path).unwrap();
    let output_path = scratch.join("rules.asm");
    if let Some(existing) = &case.existing_output {
        std::fs::write(&output_path, existing).unwrap();
    }
    let mut args = vec![
        "formalize".to_string(),
        drawing_path.display().to_string(),
        "-o".into(),
        output_path.display().to_string(),
        "--endpoint".into(),
        server.base_url.clone(),
        "--model".into(),
        "mock-vlm".into(),
    ];
    args.extend(case.args.iter().cloned());
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let output = asmc(&args);
    let stdout = String::from_utf8(output.stdout).unwrap();
    let stderr = String::from_utf8(output.stderr).unwrap();
    assert_eq!(
        output.status.code(),
        Some(case.exit),
        "exit code; stderr:\n{stderr}"
    );
    let written = std::fs::read_to_string(&output_path).ok();
    let requests = server.requests();
    drop(server);

    for shown in [&stdout, &stderr, written.as_deref().unwrap_or("")] {
        assert!(!shown.contains(KEY), "the API key is never shown");
    }
    let forced = case.args.iter().any(|a| a == "--force");
    match (&case.existing_output, &written) {
        (Some(existing), Some(now)) if !forced => assert_eq!(existing, now, "an existing file is kept"),
        (None, Some(_)) if case.exit != 0 => {
            assert!(forced, "a file with errors is written only with --force")
        }
        _ => {}
    }
    if case.exit == 0 {
        let file = written.as_deref().expect("a clean run writes the rules");
        assert!(file.starts_with(
            "# Formalized by `asmc formalize` from the drawing `drawing.png` with the model `mock-vlm`"
        ));
        let check = asmc(&["check", &output_path.display().to_string()]);
        assert!(check.status.success(), "the written file checks clean");
        let fmt = asmc(&["fmt", "--check", &output_path.display().to_string()]);
        assert!(
            fmt.status.success(),
            "the written file is in the canonical layout"
        );
    }
    let mode = case
        .args
        .windows(2)
        .find(|w| w[0] == "--mode")
        .map_or("text", |w| w[1].as_str());
    check_requests(&requests, mode);

    let stable = |text: &str| text.replace(scratch.to_str().unwrap(), "<scratch>");
    insta::with_settings!({snapshot_path => dir, prepend_module_to_snapshot => false, omit_expression => true}, {
        insta::assert_snapshot!("written", written.as_deref().unwrap_or("(nothing written)"));
        insta::assert_snapshot!("stderr", stable(&stderr));
        insta::assert_snapshot!("conversation", conversation(&requests));
    });
    std::fs::remove_dir_all(&scratch).unwrap();
}

/// What every request must be: the OpenAI shape, temperature 0, the generated prompt, the
/// drawing as a data URL, the constraint of the mode; each one the previous conversation plus
/// the model's answer and the repair request.
fn check_requests(requests: &[Recorded], mode: &str) {
    let prompt = String::from_utf8(asmc(&["formalize", "--print-prompt", "--mode", mode]).stdout).unwrap();
    let image = image_data_url(&std::fs::read(drawing()).unwrap()).unwrap();
    for (i, request) in requests.iter().enumerate() {
        assert_eq!(request.method, "POST");
        assert_eq!(request.path, "/v1/chat/completions");
        assert_eq!(
            request.header("authorization"),
            Some(format!("Bearer {KEY}").as_str())
        );
        let body = &request.body;
        assert_eq!(body["model"], "mock-vlm");
        assert_eq!(body["temperature"], 0);
        let messages = body["messages"].as_array().unwrap();
        assert_eq!(messages[0]["role"], "system");
        assert_eq!(messages[0]["content"], prompt.as_str());
        assert_eq!(messages[1]["role"], "user");
        assert_eq!(messages[1]["content"][1]["image_url"]["url"], image.as_str());
        match mode {
            "text" => assert!(body.get("response_format").is_none() && body.get("grammar").is_none()),
            "json-schema" => {
                assert_eq!(body["response_format"]["type"], "json_schema");
                assert_eq!(
                    body["response_format"]["json_schema"]["schema"]["title"],
                    "AsmRep"
                );
            }
            "grammar" => {
                let gbnf = asmc(&["grammar", "--format", "gbnf"]).stdout;
                assert_eq!(body["grammar"].as_str().unwrap().as_bytes(), gbnf.as_slice());
            }
            other => panic!("unknown mode {other}"),
        }
        if let Some(previous) = i.checked_sub(1).map(|p| &requests[p]) {
            let before = previous.body["messages"].as_array().unwrap();
            let retried = before.len() == messages.len();
            if !retried {
                assert_eq!(
                    &messages[..before.len()],
                    before.as_slice(),
                    "the conversation grows"
                );
                assert_eq!(messages.len(), before.len() + 2);
                assert_eq!(messages[before.len()]["role"], "assistant");
                assert_eq!(messages[before.len() + 1]["role"], "user");
            }
        }
    }
}

/// The last request's conversation after the prompt and the drawing (the answers and repair
/// requests), and how many requests there were.
fn conversation(requests: &[Recorded]) -> String {
    let mut text = format!("{} request(s)\n", requests.len());
    if let Some(last) = requests.last() {
        for message in last.body["messages"].as_array().unwrap().iter().skip(2) {
            text.push_str(&format!(
                "\n--- {} ---\n{}\n",
                message["role"].as_str().unwrap(),
                message["content"].as_str().unwrap()
            ));
        }
    }
    text
}

include!(concat!(env!("OUT_DIR"), "/cases_formalize.rs"));

#[test]
fn the_prompt_is_generated_from_the_checkers_tables() {
    use asmrep::check::schema::{ENUMS, FIELDS, SECTIONS};
    use asmrep_formalize::prompt::{system_prompt, AnswerForm};
    let prompt = system_prompt(AnswerForm::Text);
    for section in SECTIONS {
        assert!(
            prompt.contains(&format!("### `{}`", section.name)),
            "{}",
            section.name
        );
    }
    for field in FIELDS {
        assert!(prompt.contains(&format!("* `{}`", field.name)), "{}", field.name);
        assert!(prompt.contains(field.drawn_as), "{}", field.name);
    }
    for value in ENUMS.iter().flat_map(|e| e.values) {
        assert!(
            prompt.contains(&format!("* `{}`: {}", value.name, value.meaning)),
            "{}",
            value.name
        );
        assert!(prompt.contains(value.drawn_as), "{}", value.name);
    }
    for module in asmrep::stdlib::MODULES {
        assert!(prompt.contains(module.text), "{}", module.path());
    }
    // The forms differ only in how to answer.
    let answer_part = |p: &str| p.split_once("## Your answer").unwrap().0.to_string();
    for form in [AnswerForm::JsonSchema, AnswerForm::Grammar] {
        assert_eq!(answer_part(&system_prompt(form)), answer_part(&prompt));
    }
    insta::assert_snapshot!("prompt_text_mode", prompt);
}

#[test]
fn the_strict_schema_requires_every_property_and_accepts_lowered_rules() {
    fn walk(schema: &serde_json::Value) {
        if let Some(object) = schema.as_object() {
            assert!(!object.contains_key("oneOf"));
            if let Some(properties) = object.get("properties").and_then(|p| p.as_object()) {
                let required: Vec<&str> = object["required"]
                    .as_array()
                    .unwrap()
                    .iter()
                    .map(|r| r.as_str().unwrap())
                    .collect();
                assert_eq!(
                    required,
                    properties.keys().map(String::as_str).collect::<Vec<_>>()
                );
                assert_eq!(object["additionalProperties"], false);
            }
            object.values().for_each(walk);
        } else if let Some(items) = schema.as_array() {
            items.iter().for_each(walk);
        }
    }
    let schema = asmrep_formalize::prompt::strict_asmrep_schema();
    walk(&schema);
    // What `asmc check --emit asmrep` prints has every property, so it fits the strict schema.
    let emitted = asmc(&[
        "check",
        "--emit",
        "asmrep",
        "../examples/c_running_opening_center.asm",
    ]);
    assert!(emitted.status.success());
    let rep: serde_json::Value = serde_json::from_slice(&emitted.stdout).unwrap();
    assert_eq!(rep["layout"]["opening"], serde_json::Value::Null);
    assert!(rep["block"].as_object().unwrap().contains_key("material"));
}

#[test]
fn without_an_endpoint_or_with_a_bad_drawing_it_says_what_to_do() {
    let drawing = drawing().display().to_string();
    let no_endpoint = asmc(&["formalize", &drawing, "-o", "-"]);
    assert_eq!(no_endpoint.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&no_endpoint.stderr).contains("hint: pass --endpoint URL --model NAME"));

    let not_an_image =
        std::env::temp_dir().join(format!("asmrep-formalize-{}-notes.txt", std::process::id()));
    std::fs::write(&not_an_image, "wall notes").unwrap();
    let endpoint = ["--endpoint", "http://127.0.0.1:9/v1", "--model", "m", "-o", "-"];
    let bad = asmc(&[&["formalize", not_an_image.to_str().unwrap()], &endpoint[..]].concat());
    assert_eq!(bad.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&bad.stderr).contains("not a PNG, JPEG or SVG image"));
    std::fs::remove_file(&not_an_image).unwrap();

    let missing = asmc(&[&["formalize", "no/such/drawing.png"], &endpoint[..]].concat());
    assert_eq!(missing.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&missing.stderr).contains("cannot read no/such/drawing.png"));
}

/// The answers in the files of a case folder of `tests/formalize`.
fn answers_of(case: &str, files: &[&str]) -> Vec<String> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/formalize")
        .join(case);
    files
        .iter()
        .map(|f| std::fs::read_to_string(dir.join(f)).unwrap())
        .collect()
}

/// `asmc formalize DRAWING -o - EXTRA…` against a server that gives `answers`.
fn formalize_to_stdout(
    drawing: &Path,
    answers: &[String],
    extra: &[&str],
) -> (std::process::Output, Vec<Recorded>) {
    let server = MockModel::start(answers.iter().map(|a| Reply::answer(a)).collect());
    let drawing = drawing.display().to_string();
    let args = [
        "formalize",
        &drawing,
        "-o",
        "-",
        "--endpoint",
        &server.base_url,
        "--model",
        "m",
    ];
    let run = asmc(&[&args[..], extra].concat());
    (run, server.requests())
}

#[test]
fn dash_writes_the_rules_to_standard_output() {
    let answers = answers_of("text_fenced_block_in_prose", &["answer.md"]);
    let (run, _) = formalize_to_stdout(&drawing(), &answers, &[]);
    assert!(run.status.success());
    let stdout = String::from_utf8(run.stdout).unwrap();
    assert!(
        stdout.starts_with("# Formalized by `asmc formalize`") && stdout.contains("bond       = running")
    );
}

#[test]
fn an_svg_drawing_is_sent_as_png() {
    let svg = std::env::temp_dir().join(format!("asmrep-formalize-{}-drawing.svg", std::process::id()));
    std::fs::write(
        &svg,
        "<?xml version=\"1.0\"?>\n<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"40\" height=\"20\"><rect x=\"5\" y=\"5\" width=\"30\" height=\"10\"/></svg>\n",
    )
    .unwrap();
    let answers = answers_of("text_fenced_block_in_prose", &["answer.md"]);
    let (run, requests) = formalize_to_stdout(&svg, &answers, &[]);
    assert!(run.status.success(), "{}", String::from_utf8_lossy(&run.stderr));
    let [request] = requests.try_into().unwrap();
    let url = request.body["messages"][1]["content"][1]["image_url"]["url"]
        .as_str()
        .unwrap()
        .to_string();
    let png = {
        use base64::Engine as _;
        base64::engine::general_purpose::STANDARD
            .decode(
                url.strip_prefix("data:image/png;base64,")
                    .expect("a PNG data URL"),
            )
            .unwrap()
    };
    let pixmap = tiny_skia::Pixmap::decode_png(&png).expect("the PNG decodes");
    assert_eq!(
        (pixmap.width(), pixmap.height()),
        (2048, 1024),
        "the long side is 2048 px"
    );
    std::fs::remove_file(&svg).unwrap();
}

#[test]
fn the_transcript_holds_the_conversation_with_images_shortened() {
    let answers = answers_of("text_misspelt_bond_repaired", &["answer1.md", "answer2.md"]);
    let transcript =
        std::env::temp_dir().join(format!("asmrep-formalize-{}-transcript.json", std::process::id()));
    let (run, _) = formalize_to_stdout(
        &drawing(),
        &answers,
        &["--transcript", transcript.to_str().unwrap()],
    );
    assert!(run.status.success());
    let messages: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(&transcript).unwrap()).unwrap();
    let roles: Vec<&str> = messages
        .as_array()
        .unwrap()
        .iter()
        .map(|m| m["role"].as_str().unwrap())
        .collect();
    assert_eq!(roles, ["system", "user", "assistant", "user", "assistant"]);
    assert!(messages[1]["content"][1]["image"]
        .as_str()
        .unwrap()
        .starts_with("<data URL, "));
    assert_eq!(messages[4]["content"][0]["text"], answers[1].as_str());
    assert!(messages[3]["content"][0]["text"]
        .as_str()
        .unwrap()
        .contains("E0103"));
    std::fs::remove_file(&transcript).unwrap();
}
