//! End-to-end tests of `asmc eval` against a local scripted model endpoint: one folder per case
//! under `tests/eval/`. Its `case.json` names the benchmark's cases folder, the command's
//! arguments, and for each benchmark case the replies in the order the runs ask for them (case,
//! model, run; a repair round asks again). The harness checks that each request carries its
//! case's drawing and snapshots the table and the CSV.

mod support;

use asmrep_formalize::client::image_data_url;
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::process::Command;
use support::mock_model::{MockModel, Reply};

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct Case {
    /// The benchmark's cases folder, workspace-relative.
    cases: String,
    args: Vec<String>,
    /// Per benchmark case (in name order), the files of this folder the model answers with.
    replies: BTreeMap<String, Vec<String>>,
    exit: i32,
}

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .canonicalize()
        .unwrap()
}

fn run_case(dir: &Path) {
    let case: Case = serde_json::from_str(&std::fs::read_to_string(dir.join("case.json")).unwrap()).unwrap();
    let script: Vec<(String, String)> = case
        .replies
        .iter()
        .flat_map(|(name, files)| files.iter().map(move |f| (name.clone(), f.clone())))
        .collect();
    let server = MockModel::start(
        script
            .iter()
            .map(|(_, file)| Reply::answer(&std::fs::read_to_string(dir.join(file)).unwrap()))
            .collect(),
    );
    let out = std::env::temp_dir().join(format!(
        "asmrep-eval-{}-{}",
        std::process::id(),
        dir.file_name().unwrap().to_string_lossy()
    ));
    let _ = std::fs::remove_dir_all(&out);
    let cases = workspace().join(&case.cases);
    let mut args = vec![
        "eval".to_string(),
        cases.display().to_string(),
        "--endpoint".into(),
        server.base_url.clone(),
        "--out".into(),
        out.display().to_string(),
    ];
    args.extend(case.args.iter().cloned());
    let output = Command::new(env!("CARGO_BIN_EXE_asmc"))
        .args(&args)
        .env_remove("ASMREP_MODEL")
        .env_remove("ASMREP_ENDPOINT")
        .output()
        .expect("asmc runs");
    let stdout = String::from_utf8(output.stdout).unwrap();
    let stderr = String::from_utf8(output.stderr).unwrap();
    assert_eq!(output.status.code(), Some(case.exit), "stderr:\n{stderr}");
    let requests = server.requests();
    drop(server);
    assert_eq!(
        requests.len(),
        script.len(),
        "every scripted reply was asked for, no more"
    );
    for (request, (name, _)) in requests.iter().zip(&script) {
        let png = std::fs::read(out.join("drawings").join(format!("{name}.png"))).unwrap();
        assert_eq!(
            request.body["messages"][1]["content"][1]["image_url"]["url"],
            image_data_url(&png).unwrap().as_str(),
            "a request for {name} carries its drawing"
        );
        assert_eq!(request.body["temperature"], 0);
    }
    let table = std::fs::read_to_string(out.join("table.md")).unwrap();
    assert_eq!(stdout, table, "the table printed is the table written");
    let csv = std::fs::read_to_string(out.join("results.csv")).unwrap();
    insta::with_settings!({snapshot_path => dir, prepend_module_to_snapshot => false, omit_expression => true}, {
        insta::assert_snapshot!("table", table);
        insta::assert_snapshot!("results_csv", csv);
    });
    std::fs::remove_dir_all(&out).unwrap();
}

include!(concat!(env!("OUT_DIR"), "/cases_eval.rs"));

fn asmc(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_asmc"))
        .args(args)
        .env_remove("ASMREP_MODEL")
        .env_remove("ASMREP_ENDPOINT")
        .output()
        .expect("asmc runs")
}

/// `asmc eval` of one case whose `case.json` is the paper's wall with `rules` and `extra` keys;
/// it fails before the endpoint is asked: its stderr, after checking that nothing was written.
fn eval_of_a_bad_case(name: &str, rules: &str, extra: serde_json::Value) -> String {
    let cases = std::env::temp_dir().join(format!("asmrep-eval-{}-{name}", std::process::id()));
    let case = cases.join("x");
    std::fs::create_dir_all(&case).unwrap();
    let rules = workspace().join("examples").join(rules);
    let ifc = workspace().join("examples/wall_opening_column.ifc");
    let mut json = serde_json::json!({"label": "x", "rules": rules, "ifc": ifc, "difficulty": "easy"});
    json.as_object_mut()
        .unwrap()
        .extend(extra.as_object().unwrap().clone());
    std::fs::write(case.join("case.json"), json.to_string()).unwrap();
    let out = cases.join("out");
    let run = asmc(&[
        "eval",
        cases.to_str().unwrap(),
        "--model",
        "m",
        "--endpoint",
        "http://127.0.0.1:9/v1",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert_eq!(run.status.code(), Some(2));
    assert!(!out.exists(), "nothing is written before the cases are read");
    std::fs::remove_dir_all(&cases).unwrap();
    String::from_utf8_lossy(&run.stderr).into_owned()
}

#[test]
fn a_case_that_scores_an_unknown_field_names_the_known_ones() {
    let stderr = eval_of_a_bad_case(
        "bad-field",
        "a_stack_wall_center.asm",
        serde_json::json!({"scored": ["bond"]}),
    );
    assert!(
        stderr.contains("`bond` is not a scored field") && stderr.contains("bond_type"),
        "{stderr}"
    );
}

#[test]
fn a_case_with_an_unknown_look_names_the_looks() {
    let stderr = eval_of_a_bad_case(
        "bad-look",
        "a_stack_wall_center.asm",
        serde_json::json!({"scored": ["bond_type"], "look": ["scanned", "blurry"], "seed": 3}),
    );
    assert!(
        stderr.contains("unknown look `blurry`") && stderr.contains("scanned, hand, clipped"),
        "{stderr}"
    );
}

#[test]
fn without_a_model_or_cases_it_says_what_to_do() {
    let cases = workspace().join("examples/eval");
    let no_model = asmc(&[
        "eval",
        cases.to_str().unwrap(),
        "--endpoint",
        "http://127.0.0.1:9/v1",
    ]);
    assert_eq!(no_model.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&no_model.stderr).contains("hint: pass --endpoint URL --model NAME"));
    let empty = std::env::temp_dir();
    let no_cases = asmc(&[
        "eval",
        empty.join("no-such-cases").to_str().unwrap(),
        "--model",
        "m",
        "--endpoint",
        "http://x/v1",
    ]);
    assert_eq!(no_cases.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&no_cases.stderr).contains("cannot read the cases folder"));
}

#[test]
fn a_case_with_unknown_units_or_language_names_the_choices() {
    for (key, value, choices) in [
        ("units", "inches", "auto, metric, imperial"),
        ("language", "fr", "en, de, nl"),
    ] {
        let mut extra = serde_json::json!({"scored": ["bond_type"]});
        extra[key] = value.into();
        let stderr = eval_of_a_bad_case(&format!("bad-{key}"), "a_stack_wall_center.asm", extra);
        assert!(
            stderr.contains(value) && stderr.contains(choices),
            "{key}: {stderr}"
        );
    }
}
