//! `asmc elem --junctions` end to end: the wall graph as JSON and as a table, and the exit
//! codes of a missing model and a bad tolerance.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn asmc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_asmc"))
        .args(args)
        .output()
        .expect("asmc runs")
}

fn corner_walls() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures/ifc/corner_walls.ifc")
}

#[test]
fn json_lists_the_five_corners_of_the_pentagon_and_their_warnings() {
    let out = asmc(&["elem", corner_walls().to_str().unwrap(), "--junctions"]);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let graph: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let junctions = graph["junctions"].as_array().unwrap();
    assert_eq!(junctions.len(), 5);
    assert!(junctions
        .iter()
        .all(|j| j["kind"] == "corner" && j["angle_deg"] == 72.0));
    assert_eq!(graph["free_ends"].as_array().unwrap().len(), 0);
    let codes: Vec<&str> = graph["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .map(|d| d["code"].as_str().unwrap())
        .collect();
    assert_eq!(codes, ["W1001"; 5]);
}

#[test]
fn the_table_reads_as_junctions_and_warnings() {
    let out = asmc(&[
        "elem",
        corner_walls().to_str().unwrap(),
        "--junctions",
        "--format",
        "table",
    ]);
    assert_eq!(out.status.code(), Some(0));
    let table = String::from_utf8(out.stdout).unwrap();
    assert!(
        table.starts_with("5 junction(s), 0 free end(s), faces within 10 mm meet\n"),
        "{table}"
    );
    assert_eq!(table.matches("corner  72°  not square").count(), 5, "{table}");
    assert_eq!(table.matches("warning[W1001]").count(), 5, "{table}");
}

#[test]
fn a_missing_model_or_a_bad_tolerance_exits_2() {
    let missing = asmc(&["elem", "no/such/model.ifc", "--junctions"]);
    assert_eq!(missing.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&missing.stderr).contains("cannot read no/such/model.ifc"));
    let negative = asmc(&[
        "elem",
        corner_walls().to_str().unwrap(),
        "--junctions",
        "--junction-tolerance=-1",
    ]);
    assert_eq!(negative.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&negative.stderr).contains("--junction-tolerance must be"));
    // The tolerance means nothing without the graph.
    let alone = asmc(&[
        "elem",
        corner_walls().to_str().unwrap(),
        "--junction-tolerance",
        "5",
    ]);
    assert_eq!(alone.status.code(), Some(2));
}
