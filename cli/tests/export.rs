//! End-to-end tests of `asmc export`: one folder per case under `tests/export/`, whose
//! `case.json` names a rule file and a model (workspace-relative). The harness runs the real
//! binary — `asmc elem`, `asmc compile`, `asmc export` in every format — snapshots each export,
//! checks that `asmc compile --format …` writes the same, and checks them against the spec they
//! came from: the CSV's totals against the spec's counts, the ROS document's poses and metadata
//! against the units in laying order.
//!
//! An export up to `FULL_SNAPSHOT_MAX` is snapshotted in full (every exporter is, on the small
//! wall `small_wall_one_opening`); a larger one (a paper wall's) is pinned by its SHA-256 in
//! `summary.snap`, beside the summary of the spec it came from.

mod support;

use asmrep::elem::step::StepFile;
use asmrep::spec::{SpecKind, TaskSpec};
use std::path::{Path, PathBuf};
use std::process::Command;
use support::summary::{self, FULL_SNAPSHOT_MAX};

fn asmc(args: &[&str]) -> String {
    let output = Command::new(env!("CARGO_BIN_EXE_asmc"))
        .args(args)
        .output()
        .expect("asmc runs");
    assert!(
        output.status.success(),
        "asmc {args:?} failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8(output.stdout).expect("UTF-8 output")
}

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .canonicalize()
        .unwrap()
}

fn run_case(dir: &Path) {
    let case: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("case.json")).unwrap()).unwrap();
    let root = workspace();
    let rules = root.join(case["rules"].as_str().unwrap());
    let model = root.join(case["model"].as_str().unwrap());
    let scratch = std::env::temp_dir().join(format!(
        "asmrep-export-{}-{}",
        std::process::id(),
        dir.file_name().unwrap().to_string_lossy()
    ));
    std::fs::create_dir_all(&scratch).unwrap();
    let elem = scratch.join("elem.json");
    std::fs::write(&elem, asmc(&["elem", model.to_str().unwrap()])).unwrap();
    let spec_path = scratch.join("spec.json");
    asmc(&[
        "compile",
        rules.to_str().unwrap(),
        "--elem",
        elem.to_str().unwrap(),
        "-o",
        spec_path.to_str().unwrap(),
    ]);
    let spec: TaskSpec = serde_json::from_str(&std::fs::read_to_string(&spec_path).unwrap()).unwrap();
    let export = |format: &str| asmc(&["export", spec_path.to_str().unwrap(), "--format", format]);
    let (usda, ros, ros_yaml, csv) = (export("usda"), export("ros"), export("ros-yaml"), export("csv"));

    for (format, exported) in [
        ("usda", &usda),
        ("ros", &ros),
        ("ros-yaml", &ros_yaml),
        ("csv", &csv),
    ] {
        let direct = asmc(&[
            "compile",
            rules.to_str().unwrap(),
            "--elem",
            elem.to_str().unwrap(),
            "--format",
            format,
        ]);
        assert_eq!(
            &direct, exported,
            "`compile --format {format}` equals `export --format {format}` of the spec"
        );
    }
    check_csv_totals(&csv, &spec);
    check_ros(&ros, &spec);
    assert_eq!(
        usda.matches("def Xform \"Unit_").count(),
        spec.units.len(),
        "one Xform per unit"
    );
    assert!(
        usda.contains("metersPerUnit = 1")
            && usda.contains("upAxis = \"Z\"")
            && usda.contains("defaultPrim = \"Wall\"")
    );

    // The machine-dependent paths in the headers are replaced before snapshotting.
    let stable = |text: &str| {
        text.replace(spec_path.parent().unwrap().to_str().unwrap(), "<scratch>")
            .replace(root.to_str().unwrap(), "<root>")
    };
    // A model in IFC gets the units written into it too: what is appended to it is snapshotted.
    let ifc = (model.extension().is_some_and(|e| e == "ifc"))
        .then(|| ifc_appended(&model, &spec_path, &scratch, &spec));
    let mut digests = Vec::new();
    insta::with_settings!({snapshot_path => dir, prepend_module_to_snapshot => false, omit_expression => true}, {
        for (name, exported) in [("usda", &usda), ("ros", &ros), ("ros_yaml", &ros_yaml), ("csv", &csv)]
            .into_iter()
            .chain(ifc.as_ref().map(|appended| ("ifc", appended)))
        {
            let exported = stable(exported);
            if exported.len() <= FULL_SNAPSHOT_MAX {
                insta::assert_snapshot!(name, exported);
            } else {
                digests.push((name, exported));
            }
        }
        if !digests.is_empty() {
            let named: Vec<(&str, &[u8])> = digests.iter().map(|(n, e)| (*n, e.as_bytes())).collect();
            insta::assert_snapshot!("summary", format!("{}{}", summary::summary(&spec), summary::digests(&named)));
        }
    });
    std::fs::remove_dir_all(&scratch).unwrap();
}

/// `asmc export --format ifc --tasks` of the spec into `model`, twice (byte-identical), with
/// every byte of the input kept: the same up to FILE_NAME, the rest of the header and every
/// DATA entity after it, and the file's end after the new entities. Returns the new entities.
fn ifc_appended(model: &Path, spec_path: &Path, scratch: &Path, spec: &TaskSpec) -> String {
    let export = |name: &str| {
        let out = scratch.join(name);
        asmc(&[
            "export",
            spec_path.to_str().unwrap(),
            "--format",
            "ifc",
            "--tasks",
            "--model",
            model.to_str().unwrap(),
            "-o",
            out.to_str().unwrap(),
        ]);
        std::fs::read(out).unwrap()
    };
    let (output, again) = (export("laid.ifc"), export("again.ifc"));
    assert!(output == again, "a second export is byte-identical");
    let input = std::fs::read(model).unwrap();
    let read = |bytes: &[u8]| StepFile::parse(bytes.to_vec()).expect("the STEP reader reads it");
    let (before, after) = (read(&input), read(&output));
    let (was, is) = (before.layout(), after.layout());
    let (was_name, is_name) = (was.file_name.unwrap(), is.file_name.unwrap());
    let data_end = was.data_end.unwrap();
    assert_eq!(output[..was_name.start], input[..was_name.start]);
    assert!(String::from_utf8_lossy(&output[is_name.start..is_name.end]).contains("'asmrep "));
    let kept = &input[was_name.end..data_end];
    assert!(
        output[is_name.end..].starts_with(kept),
        "the header's rest and every DATA entity are kept byte for byte"
    );
    assert!(output.ends_with(&input[data_end..]));
    let appended = &output[is_name.end + kept.len()..output.len() - (input.len() - data_end)];
    let appended = String::from_utf8(appended.to_vec()).expect("the writer writes ASCII");
    let first = format!("#{}=", before.max_id() + 1);
    assert!(appended.starts_with(&first), "new ids follow the input's largest");
    assert_eq!(
        appended.matches("=IFCBUILDINGELEMENTPART(").count(),
        spec.units.len(),
        "one part per unit"
    );
    assert_eq!(appended.matches("=IFCTASK(").count(), spec.units.len());
    assert_eq!(appended.matches("=IFCRELSEQUENCE(").count(), spec.units.len() - 1);
    appended
}

/// The totals rows add up to the spec's counts per kind, and each size row counts the units
/// of that size.
fn check_csv_totals(csv: &str, spec: &TaskSpec) {
    let (rows, totals) = csv.split_once("\n\n").expect("rows, a blank line, then totals");
    assert_eq!(rows.lines().skip(2).count(), spec.units.len(), "one row per unit");
    let count = |prefix: &str| -> usize {
        totals
            .lines()
            .filter(|l| l.starts_with(prefix))
            .map(|l| l.rsplit(',').next().unwrap().parse::<usize>().unwrap())
            .sum()
    };
    let of = |kind: SpecKind| spec.units.iter().filter(|u| u.kind == kind).count();
    let (whole, cut, lintels) = (of(SpecKind::Whole), of(SpecKind::Cut), of(SpecKind::Lintel));
    assert_eq!(count("whole,"), whole);
    assert_eq!(count("cut,"), cut);
    assert_eq!(count("lintel,"), lintels);
    assert_eq!(count("all whole,"), whole);
    assert_eq!(count("all cut,"), cut);
    assert_eq!(count("all lintel,"), lintels);
    assert_eq!(count("all units,"), spec.units.len());
}

/// Poses in sequence order, metadata keyed by the same index, supports as indices of earlier
/// poses.
fn check_ros(ros: &str, spec: &TaskSpec) {
    let doc: serde_json::Value = serde_json::from_str(ros).unwrap();
    let poses = doc["poses"].as_array().unwrap();
    let units = doc["units"].as_array().unwrap();
    assert_eq!(poses.len(), spec.sequence.len());
    assert_eq!(units.len(), poses.len());
    for (i, id) in spec.sequence.iter().enumerate() {
        let unit = spec.units.iter().find(|u| &u.id == id).unwrap();
        assert_eq!(units[i]["id"], id.as_str());
        assert_eq!(units[i]["index"], i);
        assert_eq!(poses[i]["position"]["z"].as_f64().unwrap(), unit.position[2]);
        assert_eq!(
            poses[i]["orientation"]["w"].as_f64().unwrap(),
            unit.orientation[3]
        );
        for support in units[i]["supports"].as_array().unwrap() {
            assert!(
                support.as_u64().unwrap() < i as u64,
                "a support is laid before the unit it carries"
            );
        }
        assert_eq!(
            units[i]["supports"].as_array().unwrap().len(),
            unit.supports.len()
        );
    }
}

#[test]
fn bad_specs_and_outputs_exit_with_a_message_and_write_nothing() {
    let scratch = std::env::temp_dir().join(format!("asmrep-export-bad-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).unwrap();
    let not_a_spec = scratch.join("rules.json");
    std::fs::write(&not_a_spec, r#"{"format": "asmrep/1"}"#).unwrap();
    let run = |args: &[&str]| {
        Command::new(env!("CARGO_BIN_EXE_asmc"))
            .args(args)
            .output()
            .unwrap()
    };

    let output = run(&["export", not_a_spec.to_str().unwrap(), "--format", "csv"]);
    assert_eq!(
        output.status.code(),
        Some(1),
        "a JSON file that is not a spec is bad input"
    );
    let message = String::from_utf8_lossy(&output.stderr);
    assert!(
        message.contains("not a task spec") && message.contains("asmc compile"),
        "{message}"
    );

    let missing = scratch.join("missing.json");
    assert_eq!(
        run(&["export", missing.to_str().unwrap(), "--format", "csv"])
            .status
            .code(),
        Some(2)
    );

    let unwritable = scratch.join("no-such-dir").join("out.csv");
    // A good spec, so that only the output path can fail.
    let case_path = workspace().join("tests/export/paper_a_stack_wall_center/case.json");
    let case: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(case_path).unwrap()).unwrap();
    let elem = scratch.join("elem.json");
    std::fs::write(
        &elem,
        asmc(&[
            "elem",
            workspace()
                .join(case["model"].as_str().unwrap())
                .to_str()
                .unwrap(),
        ]),
    )
    .unwrap();
    let rules = workspace().join(case["rules"].as_str().unwrap());
    let spec_path = scratch.join("spec.json");
    asmc(&[
        "compile",
        rules.to_str().unwrap(),
        "--elem",
        elem.to_str().unwrap(),
        "-o",
        spec_path.to_str().unwrap(),
    ]);
    let output = run(&[
        "export",
        spec_path.to_str().unwrap(),
        "--format",
        "usda",
        "-o",
        unwritable.to_str().unwrap(),
    ]);
    assert_eq!(output.status.code(), Some(2));
    assert!(!unwritable.exists());
    std::fs::remove_dir_all(&scratch).unwrap();
}

include!(concat!(env!("OUT_DIR"), "/cases_export.rs"));

#[test]
fn ifc_export_refuses_a_model_that_is_not_the_specs_and_writes_nothing() {
    let scratch = std::env::temp_dir().join(format!("asmrep-export-ifc-bad-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).unwrap();
    let root = workspace();
    let path = |p: &Path| p.to_str().unwrap().to_string();
    let model = root.join("tests/export/ifc_small_wall/model.ifc");
    let spec = scratch.join("spec.json");
    compile_against(&root.join("tests/export/ifc_small_wall/rules.asm"), &model, &spec);
    let out = scratch.join("laid.ifc");
    let export = |spec: &Path, model: &Path, extra: &[&str]| {
        let mut args = vec!["export".to_string(), path(spec), "--format".into(), "ifc".into()];
        args.extend(["--model".to_string(), path(model), "-o".into(), path(&out)]);
        args.extend(extra.iter().map(|a| a.to_string()));
        let output = Command::new(env!("CARGO_BIN_EXE_asmc"))
            .args(&args)
            .output()
            .unwrap();
        assert!(!out.exists(), "nothing is written: {args:?}");
        (
            output.status.code(),
            String::from_utf8_lossy(&output.stderr).into_owned(),
        )
    };
    let expect = |(code, stderr): (Option<i32>, String), wanted: i32, words: &[&str]| {
        assert_eq!(code, Some(wanted), "{stderr}");
        for word in words {
            assert!(stderr.contains(word), "{word:?} in {stderr}");
        }
    };

    let other = root.join("tests/fixtures/ifc/door_two_openings.ifc");
    expect(
        export(&spec, &other, &[]),
        1,
        &[
            "E0902",
            "0czCsOQ5z4dg8QGBRFInu2",
            "2UcGlpnnTB0xoydKweSlyJ",
            "hint",
        ],
    );

    expect(export(&spec, &model, &[&path(&spec)]), 1, &["E0902", "twice"]);

    let text = std::fs::read_to_string(&model).unwrap();
    let moved = scratch.join("moved.ifc");
    std::fs::write(
        &moved,
        text.replace("((2000.0,1000.0,0.0))", "((2000.0,1100.0,0.0))"),
    )
    .unwrap();
    expect(
        export(&spec, &moved, &[]),
        1,
        &["E0903", "origin", "compile the rules against this model again"],
    );

    let cut = scratch.join("cut.ifc");
    std::fs::write(&cut, &text[..text.len() / 2]).unwrap();
    expect(export(&spec, &cut, &[]), 1, &["E0402", "cut.ifc:"]);

    let edited = scratch.join("edited.json");
    let spec_text = std::fs::read_to_string(&spec).unwrap();
    let position = spec_text.find("\"position\":[").unwrap() + "\"position\":[".len();
    std::fs::write(
        &edited,
        format!("{}9{}", &spec_text[..position], &spec_text[position..]),
    )
    .unwrap();
    expect(
        export(&edited, &model, &[]),
        1,
        &["E0904", "edited.json", "compile it again"],
    );

    // IFC2X3 has no IfcTask of IFC4's form: refused with --tasks, written without.
    let old = root.join("tests/fixtures/ifc/wall_opening_column_ifc2x3.ifc");
    let old_spec = scratch.join("old.json");
    compile_against(
        &root.join("examples/c_running_opening_center.asm"),
        &old,
        &old_spec,
    );
    expect(
        export(&old_spec, &old, &["--tasks"]),
        1,
        &["E0901", "IFC2X3", "--tasks"],
    );
    let written = asmc(&[
        "export",
        &path(&old_spec),
        "--format",
        "ifc",
        "--model",
        &path(&old),
    ]);
    assert!(written.contains("IFCBUILDINGELEMENTPART(") && !written.contains(".USERDEFINED."));

    let no_model = Command::new(env!("CARGO_BIN_EXE_asmc"))
        .args(["export", &path(&spec), "--format", "ifc"])
        .output()
        .unwrap();
    assert_eq!(no_model.status.code(), Some(2));
    let unwritable = scratch.join("no-such-dir").join("laid.ifc");
    let output = Command::new(env!("CARGO_BIN_EXE_asmc"))
        .args([
            "export",
            &path(&spec),
            "--format",
            "ifc",
            "--model",
            &path(&model),
            "-o",
            &path(&unwritable),
        ])
        .output()
        .unwrap();
    assert_eq!(output.status.code(), Some(2));
    assert!(!unwritable.exists());
    std::fs::remove_dir_all(&scratch).unwrap();
}

/// `asmc compile RULES --ifc MODEL -o SPEC`.
fn compile_against(rules: &Path, model: &Path, spec: &Path) {
    asmc(&[
        "compile",
        rules.to_str().unwrap(),
        "--ifc",
        model.to_str().unwrap(),
        "-o",
        spec.to_str().unwrap(),
    ]);
}

#[test]
fn ifc_export_of_several_walls_of_one_model_decomposes_each() {
    let scratch = std::env::temp_dir().join(format!("asmrep-export-ifc-walls-{}", std::process::id()));
    std::fs::create_dir_all(&scratch).unwrap();
    let root = workspace();
    let model = root.join("tests/fixtures/ifc/corner_walls.ifc");
    let rules = root.join("examples/c_running_opening_center.asm");
    let specs: Vec<PathBuf> = ["0CG6FCdV9CgQPIXO$36Cxe", "0v6XsjCQH8q8ZhLdS8ttmq"]
        .iter()
        .enumerate()
        .map(|(i, wall)| {
            let spec = scratch.join(format!("{i}.json"));
            asmc(&[
                "compile",
                rules.to_str().unwrap(),
                "--ifc",
                model.to_str().unwrap(),
                "--wall",
                wall,
                "-o",
                spec.to_str().unwrap(),
            ]);
            spec
        })
        .collect();
    let units: usize = specs
        .iter()
        .map(|p| {
            serde_json::from_str::<TaskSpec>(&std::fs::read_to_string(p).unwrap())
                .unwrap()
                .units
                .len()
        })
        .sum();
    let mut args = vec!["export"];
    args.extend(specs.iter().map(|p| p.to_str().unwrap()));
    args.extend(["--format", "ifc", "--model", model.to_str().unwrap()]);
    let laid = asmc(&args);
    let input = std::fs::read_to_string(&model).unwrap();
    let added = |what: &str| laid.matches(what).count() - input.matches(what).count();
    assert_eq!(added("=IFCRELAGGREGATES("), 2, "one decomposition per wall");
    assert_eq!(added("=IFCBUILDINGELEMENTPART("), units);
    assert_eq!(
        added("=IFCRELASSOCIATESMATERIAL("),
        1,
        "one relationship per material, for both walls"
    );
    assert_eq!(laid, asmc(&args), "the same bytes again");
    std::fs::remove_dir_all(&scratch).unwrap();
}
