//! Bad IFC (and ElemRep JSON) input, end to end: each `tests/elem-errors/<case>/` holds an
//! `input.ifc` or `input.json` (and optionally `case.json` with extra `args`); the test runs
//! `asmc elem` on it and pins its exit code, its messages and what it still printed.

use std::path::Path;
use std::process::Command;

fn run_case(dir: &Path) {
    let input = ["input.ifc", "input.json"]
        .into_iter()
        .find(|name| dir.join(name).exists())
        .expect("a case has input.ifc or input.json");
    let mut args: Vec<String> = vec!["elem".into(), input.into()];
    if let Ok(case) = std::fs::read_to_string(dir.join("case.json")) {
        let case: serde_json::Value = serde_json::from_str(&case).unwrap();
        args.extend(
            case["args"]
                .as_array()
                .unwrap()
                .iter()
                .map(|a| a.as_str().unwrap().to_string()),
        );
    }
    let out = Command::new(env!("CARGO_BIN_EXE_asmc"))
        .args(&args)
        .current_dir(dir)
        .env("NO_COLOR", "1")
        .output()
        .expect("asmc runs");
    let code = out.status.code().expect("asmc exits, it is not killed");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(!stderr.trim().is_empty(), "bad input must be reported");
    assert!(!stderr.contains("panicked"), "{stderr}");
    let walls: Vec<String> = serde_json::from_slice::<serde_json::Value>(&out.stdout)
        .ok()
        .and_then(|v| v["walls"].as_array().cloned())
        .unwrap_or_default()
        .iter()
        .map(|w| w["wall"]["name"].as_str().unwrap_or("?").to_string())
        .collect();
    let report = format!(
        "$ asmc {}\nexit code: {code}\nwalls printed: {walls:?}\n--- stderr\n{stderr}",
        args.join(" ")
    );
    insta::with_settings!({snapshot_path => dir, prepend_module_to_snapshot => false, omit_expression => true}, {
        insta::assert_snapshot!("report", report);
    });
}

include!(concat!(env!("OUT_DIR"), "/cases_elem_errors.rs"));
