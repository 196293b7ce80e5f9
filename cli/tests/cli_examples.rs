//! The shipped examples beyond the four configurations, as `examples/run.sh` uses them.

mod support;

use support::{asmc, scratch, workspace};

/// The measured wall shipped with configuration (c) re-plans cleanly against the shipped
/// model, and the re-planned spec verifies with its built units.
#[test]
fn the_shipped_measurements_replan_configuration_c_into_a_spec_that_verifies() {
    let dir = scratch("asmc-examples", "replan");
    let (spec, next) = (dir.join("c.json"), dir.join("c.next.json"));
    let root = workspace();
    let path = |p: &str| root.join(p).display().to_string();
    let compiled = asmc(&[
        "compile",
        &path("examples/c_running_opening_center.asm"),
        "--ifc",
        &path("examples/wall_opening_column.ifc"),
        "-o",
        &spec.display().to_string(),
    ]);
    assert_eq!(
        compiled.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&compiled.stderr)
    );
    let replanned = asmc(&[
        "replan",
        &spec.display().to_string(),
        "--as-built",
        &path("examples/c_running_opening_center.as_built.json"),
        "-o",
        &next.display().to_string(),
    ]);
    let stderr = String::from_utf8_lossy(&replanned.stderr);
    assert_eq!(replanned.status.code(), Some(0), "{stderr}");
    assert!(
        stderr.contains("W0821") && stderr.contains("56 built units"),
        "{stderr}"
    );
    let verified = asmc(&["verify", &next.display().to_string()]);
    assert_eq!(
        verified.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&verified.stderr)
    );
    let text = std::fs::read_to_string(&next).unwrap();
    assert_eq!(text.matches(r#""status":"built""#).count(), 56);
    // Drawn from the spec alone, the built units are apart from the planned ones.
    let svg = dir.join("c.next.svg");
    let rendered = asmc(&[
        "render",
        &next.display().to_string(),
        "-o",
        &svg.display().to_string(),
    ]);
    assert_eq!(
        rendered.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&rendered.stderr)
    );
    let drawn = std::fs::read_to_string(&svg).unwrap();
    assert!(
        drawn.contains("built (measured)"),
        "the legend names the built units"
    );
    let plain = dir.join("c.svg");
    let rendered = asmc(&[
        "render",
        &spec.display().to_string(),
        "-o",
        &plain.display().to_string(),
    ]);
    assert_eq!(
        rendered.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&rendered.stderr)
    );
    assert!(!std::fs::read_to_string(&plain)
        .unwrap()
        .contains("built (measured)"));
}

/// The shipped house builds whole, its four corners bonded, and verifies across walls.
#[test]
fn the_shipped_house_builds_with_bonded_corners_and_verifies() {
    let dir = scratch("asmc-examples", "house");
    let root = workspace();
    let built = asmc(&[
        "build",
        &root.join("examples/house/asmrep.toml").display().to_string(),
        "--out-dir",
        &dir.display().to_string(),
    ]);
    let stderr = String::from_utf8_lossy(&built.stderr);
    assert_eq!(built.status.code(), Some(0), "{stderr}");
    let building: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("building.json")).unwrap()).unwrap();
    assert_eq!(building["totals"]["walls"], 4);
    assert_eq!(building["totals"]["bonded"], 4, "{}", building["junctions"]);
    let verified = asmc(&["verify", &dir.join("building.json").display().to_string()]);
    assert_eq!(
        verified.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&verified.stderr)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}
