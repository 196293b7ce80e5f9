//! `asmc elem` end to end: output to a file, reading its own JSON back, the table, selection
//! by STEP id, and the exit codes of usage and I/O errors.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn asmc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_asmc"))
        .args(args)
        .output()
        .expect("asmc runs")
}

fn example() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/wall_opening_column.ifc")
}

#[test]
fn json_written_to_a_file_reads_back_as_the_same_walls() {
    let dir = std::env::temp_dir().join(format!("asmc-elem-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("elem.json");
    let written = asmc(&["elem", example().to_str().unwrap(), "-o", out.to_str().unwrap()]);
    assert_eq!(
        written.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&written.stderr)
    );
    assert!(written.stdout.is_empty());
    let json = std::fs::read_to_string(&out).unwrap();
    let again = asmc(&["elem", out.to_str().unwrap()]);
    assert_eq!(again.status.code(), Some(0));
    assert_eq!(String::from_utf8(again.stdout).unwrap(), json);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_wall_is_selected_by_step_id_and_shown_as_a_table() {
    let out = asmc(&[
        "elem",
        example().to_str().unwrap(),
        "--wall",
        "#44",
        "--format",
        "table",
    ]);
    assert_eq!(out.status.code(), Some(0));
    let table = String::from_utf8(out.stdout).unwrap();
    assert!(
        table.contains("IfcWall 1Zmlh46q91mB9EyXQvK4hq  Wall-A"),
        "{table}"
    );
    assert!(table.contains("6000 long x 3000 high x 115 thick"), "{table}");
    assert!(table.contains("\n  storey     Level 1\n"), "{table}");
    assert!(table.contains("reference  IfcColumn"), "{table}");
}

#[test]
fn the_table_shows_a_gables_clip_planes() {
    let gable = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures/ifc/clipped_gable.ifc");
    let out = asmc(&["elem", gable.to_str().unwrap(), "--format", "table"]);
    assert_eq!(out.status.code(), Some(0));
    let table = String::from_utf8(out.stdout).unwrap();
    insta::assert_snapshot!(table);
}

#[test]
fn usage_and_io_errors_exit_with_2() {
    let missing = asmc(&["elem", "/nonexistent/model.ifc"]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&missing.stderr).contains("cannot read /nonexistent/model.ifc"));
    let reference = asmc(&["elem", example().to_str().unwrap(), "--reference", "nothing"]);
    assert_eq!(reference.status.code(), Some(2));
    let tolerance = asmc(&["elem", example().to_str().unwrap(), "--touch-tolerance", "-1"]);
    assert_eq!(tolerance.status.code(), Some(2));
}

#[test]
fn an_explicit_reference_that_does_not_touch_is_a_warning() {
    let model = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures/ifc/corner_walls.ifc");
    let out = asmc(&[
        "elem",
        model.to_str().unwrap(),
        "--wall",
        "Wall-P0",
        "--reference",
        "Wall-P2",
    ]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    assert!(String::from_utf8_lossy(&out.stderr).contains("W0408"));
    let json: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(json["walls"].as_array().unwrap().len(), 1);
    assert_eq!(json["walls"][0]["reference"]["ifc_class"], "IfcWall");
    assert!(json["walls"][0]["reference"]["offset"].as_f64().unwrap().abs() > 20.0);
}

#[test]
fn compile_reads_the_ifc_model_as_elem_prints_it() {
    let dir = std::env::temp_dir().join(format!("asmc-elem-compile-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let rules = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/c_running_opening_center.asm");
    let (elem, from_ifc, from_elem) = (
        dir.join("elem.json"),
        dir.join("ifc.json"),
        dir.join("elem-spec.json"),
    );
    let path = |p: &Path| p.to_str().unwrap().to_string();
    assert_eq!(
        asmc(&["elem", &path(&example()), "-o", &path(&elem)])
            .status
            .code(),
        Some(0)
    );
    let ifc_run = asmc(&[
        "compile",
        &path(&rules),
        "--ifc",
        &path(&example()),
        "-o",
        &path(&from_ifc),
    ]);
    assert_eq!(
        ifc_run.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&ifc_run.stderr)
    );
    let elem_run = asmc(&[
        "compile",
        &path(&rules),
        "--elem",
        &path(&elem),
        "-o",
        &path(&from_elem),
    ]);
    assert_eq!(elem_run.status.code(), Some(0));
    let read = |p: &Path| {
        let mut spec: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(p).unwrap()).unwrap();
        spec.as_object_mut().unwrap().remove("source");
        spec
    };
    // The same walls, whichever way they came: only the spec's source (file, hash) differs.
    assert_eq!(read(&from_ifc), read(&from_elem));
    std::fs::remove_dir_all(&dir).unwrap();
}
