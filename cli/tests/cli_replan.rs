//! End-to-end tests of `asmc replan` (and `asmc verify --built-tolerance`, `asmc schema
//! as-built`): exit codes 0, 1 and 2, standard output, `-o` written only on success.

mod support;

use std::path::{Path, PathBuf};
use std::process::Output;
use support::{asmc, workspace};

fn scratch(name: &str) -> PathBuf {
    support::scratch("asmc-replan", name)
}

fn s(p: &Path) -> String {
    p.display().to_string()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The 999 mm wall's spec, compiled into `dir`, and the folder of a replan case.
fn spec(dir: &Path) -> PathBuf {
    let case = workspace().join("tests/replan/brick_3_mm_along");
    let spec = dir.join("spec.json");
    let out = asmc(&[
        "compile",
        &s(&case.join("rules.json")),
        "--elem",
        &s(&case.join("elem.json")),
        "-o",
        &s(&spec),
    ]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    spec
}

fn as_built(case: &str) -> String {
    s(&workspace().join(format!("tests/replan/{case}/asbuilt.json")))
}

/// `asmc replan` of the 999 mm wall with the measurements of `case`, `-o` a file in a fresh
/// directory: what it said, and the file it was to write.
fn replan_into(case: &str) -> (Output, PathBuf) {
    let dir = scratch(case);
    let spec = spec(&dir);
    let new = dir.join("new.json");
    let out = asmc(&["replan", &s(&spec), "--as-built", &as_built(case), "-o", &s(&new)]);
    (out, new)
}

#[test]
fn nothing_measured_prints_the_spec_unchanged_on_standard_output() {
    let dir = scratch("nothing");
    let spec = spec(&dir);
    let empty = dir.join("empty.json");
    // A byte-order mark is read past, as in every JSON input.
    std::fs::write(
        &empty,
        "\u{feff}{\"format\": \"asmrep.asbuilt/1\", \"units\": []}",
    )
    .unwrap();
    let out = asmc(&["replan", &s(&spec), "--as-built", &s(&empty)]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert_eq!(out.stdout, std::fs::read(&spec).unwrap());
    assert_eq!(stderr(&out), "");
}

#[test]
fn a_brick_3_mm_off_is_replanned_into_a_file_that_verifies() {
    let (out, new) = replan_into("brick_3_mm_along");
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(out.stdout.is_empty());
    assert!(stderr(&out).contains("W0821"), "{}", stderr(&out));
    let text = std::fs::read_to_string(&new).unwrap();
    assert_eq!(text.matches("\"status\":\"built\"").count(), 2);
    let verified = asmc(&["verify", &s(&new), "--built-tolerance", "5mm"]);
    assert_eq!(verified.status.code(), Some(0), "{}", stderr(&verified));
    let bad = asmc(&["verify", &s(&new), "--built-tolerance", "5"]);
    assert_eq!(bad.status.code(), Some(2));
}

#[test]
fn a_deviation_that_cannot_be_absorbed_exits_1_and_writes_nothing() {
    let (out, new) = replan_into("gap_25_mm_too_long");
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("error[E0807]"), "{}", stderr(&out));
    assert!(!new.exists());
}

#[test]
fn bad_inputs_exit_1_with_the_json_path_and_missing_files_exit_2() {
    let dir = scratch("bad");
    let spec = spec(&dir);
    for (text, expected) in [
        (
            r#"{"format": "asmrep.asbuilt/1", "units": [{"id": "c9u9"}]}"#,
            "E0803",
        ),
        (
            r#"{"format": "asmrep.asbuilt/1", "units": [{"id": "c0u0"}, {"id": "c0u0"}]}"#,
            "listed twice",
        ),
        (
            r#"{"format": "asmrep.asbuilt/1", "units": [{"id": "c1u0"}]}"#,
            "E0804",
        ),
        (
            r#"{"format": "asmrep.asbuilt/1", "units": [{"id": "c0u0", "position": [1e308, 0, 0], "orientation": [0, 0, 0, 1]}]}"#,
            "E0805",
        ),
        (
            r#"{"format": "asmrep.asbuilt/1", "units": [{"id": "c0u0", "position": [0.1, 0.05, 0.03], "orientation": [0, 0, 0, 2]}]}"#,
            "has length 2",
        ),
        (
            r#"{"format": "asmrep.asbuilt/1", "units": [{"id": 3}]}"#,
            "units[0].id",
        ),
        (
            r#"{"format": "asmrep.asbuilt/1", "units": [], "courses": [{"course": 99, "top": 1}]}"#,
            "no course 99",
        ),
        (r#"{"format": "asmrep.asbuilt/1"}"#, "missing field `units`"),
        ("", "E0801"),
    ] {
        let path = dir.join("m.json");
        std::fs::write(&path, text).unwrap();
        let out = asmc(&["replan", &s(&spec), "--as-built", &s(&path)]);
        assert_eq!(out.status.code(), Some(1), "{text}: {}", stderr(&out));
        assert!(stderr(&out).contains(expected), "{text}: {}", stderr(&out));
        assert!(out.stdout.is_empty());
    }
    // An edited spec is not what its rules lay.
    let edited = dir.join("edited.json");
    let text = std::fs::read_to_string(&spec)
        .unwrap()
        .replacen("\"x_max\":0.1195", "\"x_max\":0.1196", 1);
    std::fs::write(&edited, text).unwrap();
    let out = asmc(&["replan", &s(&edited), "--as-built", &as_built("brick_3_mm_along")]);
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("E0802"), "{}", stderr(&out));
    let out = asmc(&["replan", &s(&spec), "--as-built", &s(&dir.join("missing.json"))]);
    assert_eq!(out.status.code(), Some(2));
}

#[test]
fn the_as_built_schema_is_printed() {
    let out = asmc(&["schema", "as-built"]);
    assert_eq!(out.status.code(), Some(0));
    let schema: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert!(schema["properties"]["units"].is_object(), "{schema}");
}
