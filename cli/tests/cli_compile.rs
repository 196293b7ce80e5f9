//! End-to-end tests of `asmc compile`, `asmc verify` and `asmc render`: files, exit codes, and
//! what a user sees.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn asmc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_asmc"))
        .args(args)
        .output()
        .expect("asmc runs")
}

fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn paper_elem() -> String {
    workspace()
        .join("tests/compile/paper_c_running_opening_center/elem.json")
        .display()
        .to_string()
}

/// A fresh directory for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("asmc-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn s(p: &Path) -> String {
    p.display().to_string()
}

/// `asmc compile RULES --elem <the paper's wall> -o SPEC`, RULES relative to the workspace.
fn compile_paper(rules: &str, spec: &Path) -> Output {
    let rules = s(&workspace().join(rules));
    asmc(&["compile", &rules, "--elem", &paper_elem(), "-o", &s(spec)])
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// Whether `asmc verify` passed: exit 0, "ok" and no error.
fn passes_verify(out: &Output) -> bool {
    out.status.code() == Some(0)
        && String::from_utf8_lossy(&out.stdout).contains(": ok: ")
        && !stderr(out).lines().any(|l| l.starts_with("error["))
}

#[test]
fn the_readme_run_compiles_verifies_and_renders_configuration_c() {
    let dir = scratch("readme");
    let rules = s(&workspace().join("examples/c_running_opening_center.asm"));
    let spec = dir.join("c.json");
    let out = compile_paper("examples/c_running_opening_center.asm", &spec);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(
        stderr(&out).contains("W0521") && !stderr(&out).contains("E0512"),
        "the gauge rod's report is shown, and no sill warning: {}",
        stderr(&out)
    );
    let verified = asmc(&["verify", &s(&spec)]);
    assert!(passes_verify(&verified), "{}", stderr(&verified));
    let svg = dir.join("c.svg");
    let rendered = asmc(&["render", &rules, "--elem", &paper_elem(), "-o", &s(&svg)]);
    assert_eq!(rendered.status.code(), Some(0), "{}", stderr(&rendered));
    assert!(std::fs::read_to_string(&svg).unwrap().starts_with("<svg"));
}

#[test]
fn compiling_twice_writes_identical_bytes() {
    let dir = scratch("twice");
    for name in ["1.json", "2.json"] {
        let out = compile_paper(
            "tests/compile/paper_d_running_finish_face/rules.json",
            &dir.join(name),
        );
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    }
    assert_eq!(
        std::fs::read(dir.join("1.json")).unwrap(),
        std::fs::read(dir.join("2.json")).unwrap()
    );
}

/// A wall large enough to be written on every core (the 100 m wall, some 50 pieces) gives, to a
/// file and to standard output, the bytes its golden case pins by their SHA-256.
#[test]
fn a_large_wall_written_on_every_core_is_its_golden_bytes() {
    use sha2::{Digest, Sha256};
    let case = workspace().join("tests/compile/sequence_reach_windows_100_m_wall_with_openings");
    let summary = std::fs::read_to_string(case.join("summary.snap")).unwrap();
    let pinned = summary
        .lines()
        .find_map(|l| l.strip_prefix("sha256 spec.json "))
        .expect("the summary pins the spec's digest");
    // Run in the case's folder: the spec names its inputs as they are given.
    let in_case = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_asmc"))
            .args(["compile", "rules.asm", "--elem", "elem.json"])
            .args(args)
            .current_dir(&case)
            .output()
            .expect("asmc runs")
    };
    let spec = scratch("large").join("spec.json");
    let to_file = in_case(&["-o", &s(&spec)]);
    assert_eq!(to_file.status.code(), Some(0), "{}", stderr(&to_file));
    let to_stdout = in_case(&[]);
    assert_eq!(to_stdout.status.code(), Some(0), "{}", stderr(&to_stdout));
    for bytes in [std::fs::read(&spec).unwrap(), to_stdout.stdout] {
        assert_eq!(format!("{:x}", Sha256::digest(&bytes)), pinned);
    }
}

#[test]
fn rules_with_errors_exit_1_and_write_nothing() {
    let dir = scratch("bad-rules");
    let spec = dir.join("spec.json");
    let out = compile_paper(
        "tests/compile/error_head_joint_outside_joint_range/rules.json",
        &spec,
    );
    assert_eq!(out.status.code(), Some(1));
    // Rules JSON is held to the checker's rules: its error, at the field.
    assert!(stderr(&out).contains("E0306"), "{}", stderr(&out));
    assert!(!spec.exists());
    assert_eq!(
        std::fs::read_dir(&dir).unwrap().count(),
        0,
        "no temporary left behind"
    );
}

#[test]
fn an_asm_file_with_errors_exits_1() {
    let dir = scratch("bad-asm");
    let rules = dir.join("bad.asm");
    std::fs::write(&rules, "asmrep 1\nblock {\n    size = 240 x 115 mm x 71 mm\n}\n").unwrap();
    let out = asmc(&["compile", &s(&rules), "--elem", &paper_elem()]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
}

#[test]
fn missing_files_and_unwritable_outputs_exit_2() {
    let out = asmc(&["compile", "/nonexistent/rules.json", "--elem", &paper_elem()]);
    assert_eq!(out.status.code(), Some(2));
    let rules = s(&workspace().join("tests/compile/paper_b_running_wall_center/rules.json"));
    let out = asmc(&["compile", &rules, "--elem", "/nonexistent/elem.json"]);
    assert_eq!(out.status.code(), Some(2));
    let out = compile_paper(
        "tests/compile/paper_b_running_wall_center/rules.json",
        Path::new("/nonexistent-dir/spec.json"),
    );
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(!stderr(&out).contains("panicked"));
    let out = asmc(&["verify", "/nonexistent/spec.json"]);
    assert_eq!(out.status.code(), Some(2));
}

/// An ElemFile of three walls; the second is too thin for the unit.
fn three_walls(dir: &Path) -> PathBuf {
    let one: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(paper_elem()).unwrap()).unwrap();
    let mut walls = Vec::new();
    for (i, thickness) in [115.0, 100.0, 115.0].into_iter().enumerate() {
        let mut w = one.clone();
        w["wall"]["id"] = format!("W${i}").into();
        w["wall"]["thickness"] = thickness.into();
        w["wall"]["length"] = (3000.0 + 500.0 * i as f64).into();
        walls.push(w);
    }
    let model = serde_json::json!({"schema": "none", "length_unit_m": 0.001, "walls": walls, "warnings": []});
    let path = dir.join("model.json");
    std::fs::write(&path, serde_json::to_string_pretty(&model).unwrap()).unwrap();
    path
}

#[test]
fn all_compiles_every_wall_in_parallel_skips_the_bad_one_and_matches_sequential_runs() {
    let dir = scratch("all");
    let model = three_walls(&dir);
    let rules = s(&workspace().join("tests/compile/paper_b_running_wall_center/rules.json"));
    let out_dir = dir.join("specs");
    let out = asmc(&[
        "compile",
        &rules,
        "--elem",
        &s(&model),
        "--all",
        "--out-dir",
        &s(&out_dir),
    ]);
    assert_eq!(
        out.status.code(),
        Some(1),
        "one wall has errors: {}",
        stderr(&out)
    );
    assert!(
        stderr(&out).contains("wall W$1: not compiled"),
        "{}",
        stderr(&out)
    );
    assert!(stderr(&out).contains("compiled 2 of 3 walls"), "{}", stderr(&out));
    let mut written: Vec<String> = std::fs::read_dir(&out_dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    written.sort();
    assert_eq!(written, vec!["W_0.json", "W_2.json"]);
    for (id, file) in [("W$0", "W_0.json"), ("W$2", "W_2.json")] {
        let single = dir.join(format!("single-{file}"));
        let out = asmc(&[
            "compile",
            &rules,
            "--elem",
            &s(&model),
            "--wall",
            id,
            "-o",
            &s(&single),
        ]);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        assert_eq!(
            std::fs::read(&single).unwrap(),
            std::fs::read(out_dir.join(file)).unwrap(),
            "{id}"
        );
    }
}

#[test]
fn a_model_with_several_walls_needs_wall_or_all() {
    let dir = scratch("several");
    let model = three_walls(&dir);
    let rules = s(&workspace().join("tests/compile/paper_b_running_wall_center/rules.json"));
    let out = asmc(&["compile", &rules, "--elem", &s(&model)]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--wall"), "{}", stderr(&out));
    let out = asmc(&["compile", &rules, "--elem", &s(&model), "--wall", "nope"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("W$0"),
        "the known walls are listed: {}",
        stderr(&out)
    );
}

#[test]
fn verify_reports_a_corrupted_spec_and_exits_1() {
    let dir = scratch("corrupt");
    let rules = s(&workspace().join("tests/compile/paper_b_running_wall_center/rules.json"));
    let spec = dir.join("spec.json");
    assert_eq!(
        asmc(&["compile", &rules, "--elem", &paper_elem(), "-o", &s(&spec)])
            .status
            .code(),
        Some(0)
    );
    let mut value: serde_json::Value = serde_json::from_slice(&std::fs::read(&spec).unwrap()).unwrap();
    let sequence = value["sequence"].as_array_mut().unwrap();
    let last = sequence.len() - 1;
    sequence.swap(0, last);
    std::fs::write(&spec, serde_json::to_vec(&value).unwrap()).unwrap();
    let out = asmc(&["verify", &s(&spec)]);
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("E0617"), "{}", stderr(&out));
    std::fs::write(&spec, "{\"format\": 3}").unwrap();
    let out = asmc(&["verify", &s(&spec)]);
    assert_eq!(out.status.code(), Some(1));
    assert!(stderr(&out).contains("not a task spec"), "{}", stderr(&out));
}

#[test]
fn compiling_from_the_ifc_model_lays_the_same_units_as_the_hand_written_elemrep() {
    let dir = scratch("ifc");
    let rules = s(&workspace().join("examples/c_running_opening_center.asm"));
    let ifc = s(&workspace().join("examples/wall_opening_column.ifc"));
    let (from_ifc, from_json) = (dir.join("ifc.json"), dir.join("json.json"));
    let out = asmc(&["compile", &rules, "--ifc", &ifc, "-o", &s(&from_ifc)]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let out = asmc(&["compile", &rules, "--elem", &paper_elem(), "-o", &s(&from_json)]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let read =
        |p: &Path| -> asmrep::spec::TaskSpec { serde_json::from_slice(&std::fs::read(p).unwrap()).unwrap() };
    let (a, b) = (read(&from_ifc), read(&from_json));
    assert_eq!(a.sequence, b.sequence);
    let boxes = |t: &asmrep::spec::TaskSpec| -> Vec<(String, [i64; 4])> {
        let um = |m: f64| (m * 1e6).round() as i64;
        t.units
            .iter()
            .map(|u| {
                (
                    u.id.clone(),
                    [
                        um(u.local.x_min),
                        um(u.local.x_max),
                        um(u.local.z_min),
                        um(u.local.z_max),
                    ],
                )
            })
            .collect()
    };
    assert_eq!(boxes(&a), boxes(&b));
    for (u, v) in a.units.iter().zip(&b.units) {
        for k in 0..3 {
            assert!(
                (u.position[k] - v.position[k]).abs() < 2e-6,
                "{} {:?} {:?}",
                u.id,
                u.position,
                v.position
            );
        }
    }
}

#[test]
fn all_walls_of_an_ifc_model_compile_into_one_file_each() {
    let dir = scratch("ifc-all");
    let rules = s(&workspace().join("examples/b_running_wall_center.asm"));
    let ifc = s(&workspace().join("tests/fixtures/ifc/corner_walls.ifc"));
    let out = asmc(&["compile", &rules, "--ifc", &ifc, "--all", "--out-dir", &s(&dir)]);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let specs: Vec<PathBuf> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    assert!(specs.len() >= 2, "{specs:?}");
    for spec in specs {
        let verified = asmc(&["verify", &s(&spec)]);
        assert!(
            passes_verify(&verified),
            "{}: {}",
            spec.display(),
            stderr(&verified)
        );
    }
}

/// One wall compiled: its summary line on standard error gives the spec's own laying report.
#[test]
fn compiling_one_wall_reports_what_its_order_asks() {
    let dir = scratch("laying");
    let spec_path = dir.join("c.json");
    let out = compile_paper("examples/c_running_opening_center.asm", &spec_path);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    let spec: serde_json::Value = serde_json::from_slice(&std::fs::read(&spec_path).unwrap()).unwrap();
    let laying = &spec["laying"];
    let expected = format!(
        "wall {}: {} units in {} courses, laid centre_out: {:.1} m along the wall from {} stations ({} moves), leads up to {} courses ahead",
        spec["wall"]["id"].as_str().unwrap(),
        spec["units"].as_array().unwrap().len(),
        spec["courses"].as_array().unwrap().len(),
        laying["travel"].as_f64().unwrap(),
        laying["stations"],
        laying["moves"],
        laying["lead_ahead"]
    );
    assert!(
        stderr(&out).lines().any(|l| l == expected),
        "{expected}\n{}",
        stderr(&out)
    );
}

/// The gables and the mono-pitch of the fixtures, read from IFC, are laid to their clipped
/// tops: the spec's clips are IfcOpenShell's planes, some units are raked, none stands above
/// the apex, and `asmc verify` passes.
#[test]
fn walls_with_clipped_tops_compile_from_ifc_under_their_clips_and_verify() {
    let dir = scratch("clipped");
    let rules = s(&workspace().join("examples/b_running_wall_center.asm"));
    for name in ["clipped_gable", "clipped_sloped", "clipped_profile"] {
        let fixtures = workspace().join("tests/fixtures/ifc");
        let ifc = s(&fixtures.join(format!("{name}.ifc")));
        let spec_path = dir.join(format!("{name}.json"));
        let out = asmc(&["compile", &rules, "--ifc", &ifc, "-o", &s(&spec_path)]);
        assert_eq!(out.status.code(), Some(0), "{name}: {}", stderr(&out));
        assert!(!stderr(&out).contains("W0403"), "{name}: {}", stderr(&out));
        let verified = asmc(&["verify", &s(&spec_path)]);
        assert!(passes_verify(&verified), "{name}: {}", stderr(&verified));
        let spec: asmrep::spec::TaskSpec =
            serde_json::from_slice(&std::fs::read(&spec_path).unwrap()).unwrap();
        let truth: serde_json::Value = serde_json::from_str(
            &std::fs::read_to_string(fixtures.join(format!("{name}.truth.json"))).unwrap(),
        )
        .unwrap();
        let planes = truth["walls"][0]["clips"].as_array().unwrap();
        assert_eq!(spec.wall.clips.len(), planes.len(), "{name}");
        for (got, want) in spec.wall.clips.iter().zip(planes) {
            let (point, normal) = (&want["world"]["point"], &want["world"]["normal"]);
            let through: f64 = (0..3)
                .map(|k| (point[k].as_f64().unwrap() / 1000.0 - got.point[k]) * got.normal[k])
                .sum();
            assert!(
                through.abs() < 1e-5,
                "{name}: the truth's point is {through} m off the plane"
            );
            for k in 0..3 {
                assert!(
                    (got.normal[k] - normal[k].as_f64().unwrap()).abs() < 1e-6,
                    "{name}"
                );
            }
        }
        assert!(
            spec.units.iter().any(|u| !u.cut_planes.is_empty()),
            "{name}: nothing raked"
        );
        let apex = truth["walls"][0]["wall"]["height_mm"].as_f64().unwrap() / 1000.0;
        assert!(spec.units.iter().all(|u| u.local.z_max <= apex + 1e-6), "{name}");
    }
}
