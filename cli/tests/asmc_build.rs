//! `asmc build` end to end, one test per folder under `tests/building/` (an `asmrep.toml`, its
//! rule files; the models are the IFC fixtures they name). Each case builds with exit 0, its
//! `building.json` and every wall's spec verify (`asmc verify building.json`: each wall, then
//! across walls), building again on one thread gives the same bytes, and the case's
//! `building.snap` pins `building.json` (in full when small, else by its totals) and the
//! SHA-256 of each wall's spec.

mod support;

use std::path::Path;
use support::{asmc, scratch, summary, workspace};

fn build(case: &Path, out: &Path, threads: &str) -> std::process::Output {
    let project = case.join("asmrep.toml");
    std::process::Command::new(env!("CARGO_BIN_EXE_asmc"))
        .current_dir(workspace())
        .env("RAYON_NUM_THREADS", threads)
        .args([
            "build",
            project.strip_prefix(workspace()).unwrap().to_str().unwrap(),
            "--out-dir",
        ])
        .arg(out)
        .output()
        .expect("asmc runs")
}

/// Every file under `dir`, by relative path, with its bytes.
fn files(dir: &Path) -> Vec<(String, Vec<u8>)> {
    let mut out = Vec::new();
    let mut stack = vec![dir.to_path_buf()];
    while let Some(d) = stack.pop() {
        for entry in std::fs::read_dir(&d).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
            } else {
                let name = path
                    .strip_prefix(dir)
                    .unwrap()
                    .to_string_lossy()
                    .replace('\\', "/");
                out.push((name, std::fs::read(&path).unwrap()));
            }
        }
    }
    out.sort();
    out
}

/// One case: built, verified, built again on one thread, pinned.
fn run_case(case: &Path) {
    // The workspace's own path, as the project is given relative to it.
    let case = &workspace().join(case.strip_prefix(workspace().canonicalize().unwrap()).unwrap());
    let name = case.file_name().unwrap().to_string_lossy().to_string();
    let out = scratch("asmc-build", &name);
    let built = build(case, &out, "2");
    let stderr = String::from_utf8_lossy(&built.stderr);
    assert_eq!(built.status.code(), Some(0), "{name}: {stderr}");
    let verified = asmc(&["verify", out.join("building.json").to_str().unwrap()]);
    assert_eq!(
        verified.status.code(),
        Some(0),
        "{name}: {}{}",
        String::from_utf8_lossy(&verified.stdout),
        String::from_utf8_lossy(&verified.stderr)
    );
    let again = scratch("asmc-build-1", &name);
    assert_eq!(build(case, &again, "1").status.code(), Some(0));
    let outputs = files(&out);
    assert_eq!(
        outputs,
        files(&again),
        "{name}: one thread and two write the same bytes"
    );
    let building = String::from_utf8(
        outputs
            .iter()
            .find(|(n, _)| n == "building.json")
            .unwrap()
            .1
            .clone(),
    )
    .unwrap();
    let walls: Vec<(&str, &[u8])> = outputs
        .iter()
        .filter(|(n, _)| n.starts_with("walls/"))
        .map(|(n, b)| (n.as_str(), b.as_slice()))
        .collect();
    let pinned = if building.len() <= summary::FULL_SNAPSHOT_MAX {
        building
    } else {
        let doc: serde_json::Value = serde_json::from_str(&building).unwrap();
        format!(
            "building.json of {} bytes: totals {}\njunctions {}\n{}",
            building.len(),
            doc["totals"],
            doc["junctions"],
            summary::digests(&[("building.json", building.as_bytes())])
        )
    };
    insta::with_settings!({snapshot_path => case, prepend_module_to_snapshot => false, omit_expression => true}, {
        insta::assert_snapshot!("building", format!("{pinned}\n{}", summary::digests(&walls)));
    });
    std::fs::remove_dir_all(&out).unwrap();
    std::fs::remove_dir_all(&again).unwrap();
}

include!(concat!(env!("OUT_DIR"), "/cases_building.rs"));

#[test]
fn a_missing_project_is_a_usage_error_with_a_hint() {
    let out = asmc(&["build", "no/such/asmrep.toml"]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("cannot read project no/such/asmrep.toml"),
        "{stderr}"
    );
    assert!(stderr.contains("hint:"), "{stderr}");
}

#[test]
fn a_project_with_errors_stops_before_laying_anything() {
    let dir = scratch("asmc-build-bad", "project");
    std::fs::write(
        dir.join("asmrep.toml"),
        "model = \"m.json\"\n[[walls]]\nmatch = { thicknes = \"115 mm\" }\nrules = \"r.asm\"\n",
    )
    .unwrap();
    let out = asmc(&[
        "build",
        dir.join("asmrep.toml").to_str().unwrap(),
        "--out-dir",
        dir.join("out").to_str().unwrap(),
    ]);
    assert_eq!(
        out.status.code(),
        Some(1),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(
        String::from_utf8_lossy(&out.stderr).contains("thickness"),
        "the did-you-mean names the key"
    );
    assert!(!dir.join("out").exists(), "nothing is written");
}

#[test]
fn each_kind_of_warning_is_printed_once_per_rule_file_unless_all_are_asked_for() {
    let case = workspace().join("tests/building/room");
    let project = case.join("asmrep.toml");
    let run = |extra: &[&str]| {
        let dir = scratch(
            "asmc-build-warnings",
            if extra.is_empty() { "summary" } else { "all" },
        );
        let mut args = vec![
            "build",
            project.to_str().unwrap(),
            "--out-dir",
            dir.to_str().unwrap(),
        ];
        args.extend_from_slice(extra);
        let out = asmc(&args);
        assert_eq!(out.status.code(), Some(0));
        String::from_utf8_lossy(&out.stderr).into_owned()
    };
    let count = |text: &str, what: &str| text.matches(what).count();
    // The room's four walls share one gauge rod: each gets its advice, W0521 three times.
    let all = run(&["--all-warnings"]);
    assert_eq!(count(&all, "[W0521]"), 12, "{all}");
    assert_eq!(count(&all, "the first above"), 0, "{all}");
    let summary = run(&[]);
    assert_eq!(count(&summary, "[W0521]"), 1, "{summary}");
    assert!(
        summary.contains("W0521: 12 in 4 wall(s) laid with ../../../examples/b_running_wall_center.asm ("),
        "{summary}"
    );
    // The table still counts every warning.
    let totals = |text: &str| text.lines().rev().nth(1).unwrap().to_string();
    assert_eq!(totals(&all), totals(&summary));
}
