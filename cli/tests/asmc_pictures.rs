//! Pictures of a whole building, end to end: the cases of `tests/building/` built by `asmc
//! build`, then drawn by `asmc render building.json` (a storey's plan, pinned by `plan.snap` in
//! the case's folder; each wall's elevation) and exported by `asmc export building.json
//! --format usda` (one stage, pinned by `usda.snap`: a summary and its SHA-256). The plan's two
//! panels must differ at every bonded junction as its `first` says; bad buildings are refused
//! with their paths and storeys.

mod support;

use serde_json::Value;
use std::collections::BTreeSet;
use std::path::{Path, PathBuf};
use support::{asmc, scratch, summary, workspace};

/// `tests/building/<case>` built into a scratch folder of the test `test`; returns the folder.
fn built(case: &str, test: &str) -> PathBuf {
    let out = scratch(&format!("asmc-pictures-{test}"), case);
    let project = format!("tests/building/{case}/asmrep.toml");
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_asmc"))
        .current_dir(workspace())
        .args(["build", &project, "--out-dir"])
        .arg(&out)
        .output()
        .expect("asmc runs");
    assert_eq!(
        run.status.code(),
        Some(0),
        "{case}: {}",
        String::from_utf8_lossy(&run.stderr)
    );
    out
}

fn s(path: &Path) -> &str {
    path.to_str().unwrap()
}

/// Runs asmc, which must succeed; its standard output.
fn ok(args: &[&str]) -> String {
    let out = asmc(args);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8(out.stdout).unwrap()
}

fn document(dir: &Path) -> Value {
    serde_json::from_str(&std::fs::read_to_string(dir.join("building.json")).unwrap()).unwrap()
}

fn pinned(case: &str, name: &str, text: &str) {
    let folder = workspace().join("tests/building").join(case);
    insta::with_settings!({snapshot_path => folder, prepend_module_to_snapshot => false, omit_expression => true}, {
        insta::assert_snapshot!(name, text);
    });
}

#[test]
fn storey_plans_are_pinned() {
    for case in ["l_corner", "room"] {
        let dir = built(case, "plans");
        let svg = ok(&["render", s(&dir.join("building.json")), "-o", "-"]);
        assert!(
            svg.len() <= summary::FULL_SNAPSHOT_MAX,
            "{case}: {} bytes",
            svg.len()
        );
        pinned(case, "plan", &svg);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

/// A panel of the plan: its course, and per wall the footprints of its units (world m).
struct Panel {
    course: u32,
    walls: Vec<(String, Vec<Vec<[f64; 2]>>)>,
}

/// The plan's panels, read back from its SVG (plan mm are world mm with y flipped).
fn panels(svg: &str) -> Vec<Panel> {
    svg.split(r#"<g id="course-"#)
        .skip(1)
        .map(|panel| {
            let course = panel[..panel.find('"').unwrap()].parse().unwrap();
            let walls = panel
                .split(r#"<g class="wall" data-wall=""#)
                .skip(1)
                .map(|wall| {
                    let id = wall[..wall.find('"').unwrap()].to_string();
                    let body = &wall[..wall.find("</g>").unwrap()];
                    let units = body
                        .split(r#"<polygon points=""#)
                        .skip(1)
                        .map(|p| {
                            p[..p.find('"').unwrap()]
                                .split(' ')
                                .map(|xy| {
                                    let (x, y) = xy.split_once(',').unwrap();
                                    [
                                        x.parse::<f64>().unwrap() / 1000.0,
                                        -y.parse::<f64>().unwrap() / 1000.0,
                                    ]
                                })
                                .collect()
                        })
                        .collect();
                    (id, units)
                })
                .collect();
            Panel { course, walls }
        })
        .collect()
}

/// Whether `p` is inside the convex polygon `corners`, by more than a micrometre.
fn inside(p: [f64; 2], corners: &[[f64; 2]]) -> bool {
    let sides: Vec<f64> = (0..corners.len())
        .map(|i| {
            let (a, b) = (corners[i], corners[(i + 1) % corners.len()]);
            let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
            (ex * (p[1] - a[1]) - ey * (p[0] - a[0])) / ex.hypot(ey)
        })
        .collect();
    sides.iter().all(|&d| d > 1e-6) || sides.iter().all(|&d| d < -1e-6)
}

/// The walls whose units in `panel` cover any of `points`.
fn covering(panel: &Panel, points: &[[f64; 2]]) -> BTreeSet<String> {
    panel
        .walls
        .iter()
        .filter(|(_, units)| units.iter().any(|u| points.iter().any(|&p| inside(p, u))))
        .map(|(id, _)| id.clone())
        .collect()
}

/// Points spread over the junction's square (where the two walls' bands cross), short of its
/// sides by a fifth: the other wall's units stop a joint from them.
fn square(doc: &Value, dir: &Path, junction: &Value) -> Vec<[f64; 2]> {
    let wall = |id: &Value| -> Value {
        let w = doc["walls"]
            .as_array()
            .unwrap()
            .iter()
            .find(|w| &w["id"] == id)
            .unwrap();
        let text = std::fs::read_to_string(dir.join(w["spec"].as_str().unwrap())).unwrap();
        serde_json::from_str::<Value>(&text).unwrap()["wall"].clone()
    };
    let (a, b) = (wall(&junction["walls"][0]), wall(&junction["walls"][1]));
    let f = |v: &Value| v.as_f64().unwrap();
    let axis = |w: &Value| [f(&w["x_axis"][0]), f(&w["x_axis"][1])];
    let (ua, ub) = (axis(&a), axis(&b));
    // Along each wall, the square is as long as the other wall is thick.
    let (along_a, along_b) = (f(&b["thickness"]) / 2.0, f(&a["thickness"]) / 2.0);
    let p = [f(&junction["point"][0]), f(&junction["point"][1])];
    let steps = [-0.8, -0.4, 0.0, 0.4, 0.8];
    let mut points = Vec::new();
    for s in steps {
        for t in steps {
            let (da, db) = (s * along_a, t * along_b);
            points.push([p[0] + ua[0] * da + ub[0] * db, p[1] + ua[1] * da + ub[1] * db]);
        }
    }
    points
}

#[test]
fn the_panels_differ_at_the_quoins_as_each_junction_says() {
    for case in ["l_corner", "room", "tee", "cross"] {
        let dir = built(case, "quoins");
        let svg = ok(&["render", s(&dir.join("building.json")), "-o", "-"]);
        let panels = panels(&svg);
        assert_eq!(
            panels.iter().map(|p| p.course % 2).collect::<Vec<_>>(),
            [0, 1],
            "{case}: an even panel, then an odd one"
        );
        let doc = document(&dir);
        let junctions = doc["junctions"].as_array().unwrap();
        assert!(!junctions.is_empty(), "{case}");
        for j in junctions {
            assert_eq!(j["bond"], "bonded", "{case}: {j}");
            let first = j["first"].as_str().unwrap().to_string();
            let other = j["walls"]
                .as_array()
                .unwrap()
                .iter()
                .map(|w| w.as_str().unwrap().to_string())
                .find(|w| *w != first)
                .unwrap();
            let square = square(&doc, &dir, j);
            // The junction's square is one wall's in each course: `first`'s in even ones.
            assert_eq!(
                covering(&panels[0], &square),
                BTreeSet::from([first.clone()]),
                "{case}: even panel at {j}"
            );
            assert_eq!(
                covering(&panels[1], &square),
                BTreeSet::from([other]),
                "{case}: odd panel at {j}"
            );
        }
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

#[test]
fn each_walls_elevation_is_its_specs() {
    let dir = built("l_corner", "elevations");
    let elevations = dir.join("elevations");
    ok(&[
        "render",
        s(&dir.join("building.json")),
        "--walls-dir",
        s(&elevations),
    ]);
    let doc = document(&dir);
    let walls = doc["walls"].as_array().unwrap();
    let mut written: Vec<String> = std::fs::read_dir(&elevations)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    written.sort();
    let mut expected: Vec<String> = walls
        .iter()
        .map(|w| format!("{}.svg", w["id"].as_str().unwrap()))
        .collect();
    expected.sort();
    assert_eq!(written, expected);
    for w in walls {
        let spec = dir.join(w["spec"].as_str().unwrap());
        let alone = ok(&["render", s(&spec), "-o", "-"]);
        let file = elevations.join(format!("{}.svg", w["id"].as_str().unwrap()));
        assert_eq!(std::fs::read_to_string(file).unwrap(), alone);
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn another_storey_is_drawn_by_name_and_an_unknown_one_is_refused_with_the_storeys() {
    let dir = built("two_storey", "storeys");
    let building = dir.join("building.json");
    let doc = document(&dir);
    let level_1: BTreeSet<&str> = doc["storeys"][1]["walls"]
        .as_array()
        .unwrap()
        .iter()
        .map(|w| w.as_str().unwrap())
        .collect();
    let svg = ok(&["render", s(&building), "--storey", "Level 1", "-o", "-"]);
    assert!(svg.contains("<title>storey Level 1 plan"), "{svg}");
    for panel in panels(&svg) {
        let drawn: BTreeSet<&str> = panel.walls.iter().map(|(id, _)| id.as_str()).collect();
        assert_eq!(drawn, level_1, "course {}", panel.course);
    }
    let out = asmc(&["render", s(&building), "--storey", "Level 7", "-o", "-"]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(stderr.contains("no storey `Level 7`"), "{stderr}");
    assert!(stderr.contains("its storeys: Level 0, Level 1"), "{stderr}");
    assert!(out.stdout.is_empty());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_building_missing_a_spec_is_bad_input_naming_the_spec() {
    let dir = built("l_corner", "missing");
    let building = dir.join("building.json");
    let doc = document(&dir);
    let spec = doc["walls"][1]["spec"].as_str().unwrap();
    std::fs::remove_file(dir.join(spec)).unwrap();
    let plan = dir.join("plan.svg");
    let usda = dir.join("b.usda");
    for args in [
        vec!["render", s(&building), "-o", s(&plan)],
        vec!["export", s(&building), "--format", "usda", "-o", s(&usda)],
        vec!["verify", s(&building)],
    ] {
        let out = asmc(&args);
        assert_eq!(out.status.code(), Some(1), "{args:?}");
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert!(stderr.contains(s(&dir.join(spec))), "{args:?}: {stderr}");
        assert!(stderr.contains("hint:"), "{args:?}: {stderr}");
    }
    assert!(!plan.exists() && !usda.exists(), "nothing is written");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_building_exports_only_as_usda_and_renders_without_a_model() {
    let dir = built("l_corner", "usage");
    let building = dir.join("building.json");
    let out = asmc(&["export", s(&building), "--format", "ros"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--format usda"));
    let out = asmc(&["render", s(&building), "--ifc", "x.ifc", "-o", "-"]);
    assert_eq!(out.status.code(), Some(2));
    let out = asmc(&[
        "render",
        s(&dir.join("walls/none.json")),
        "--storey",
        "L",
        "-o",
        "-",
    ]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("draw a building"));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Per wall prim: its name, id, storey and units; the building's order checked whole.
fn usda_summary(usda: &str, doc: &Value) -> String {
    let mut out = String::new();
    let header_end = usda.find("def Xform \"Building\"").unwrap();
    out.push_str(&usda[..header_end]);
    let mut all = Vec::new();
    for wall in usda.split("\n    def Xform \"Wall_").skip(1) {
        let name = &wall[..wall.find('"').unwrap()];
        let attr = |key: &str| {
            let at = wall.find(key).unwrap() + key.len();
            wall[at..wall[at..].find('\n').unwrap() + at].to_string()
        };
        let units = wall.matches("def Xform \"Unit_").count();
        let indices: Vec<usize> = wall
            .split("asmrep:buildingSequenceIndex = ")
            .skip(1)
            .map(|t| t[..t.find('\n').unwrap()].parse().unwrap())
            .collect();
        assert_eq!(
            indices.len(),
            units,
            "every unit has its place in the building's order"
        );
        out.push_str(&format!(
            "Wall_{name}: wallId{}, storey{}, {units} units, building indices {}..={}\n",
            attr("asmrep:wallId"),
            attr("asmrep:storey"),
            indices.iter().min().unwrap(),
            indices.iter().max().unwrap()
        ));
        all.extend(indices);
    }
    all.sort_unstable();
    assert_eq!(all, (0..all.len()).collect::<Vec<_>>(), "a permutation");
    assert_eq!(all.len() as u64, doc["totals"]["units"].as_u64().unwrap());
    out
}

#[test]
fn the_building_stage_is_pinned() {
    let dir = built("l_corner", "usda");
    let usda = ok(&["export", s(&dir.join("building.json")), "--format", "usda"]);
    let doc = document(&dir);
    let text = format!(
        "{}\n{}",
        usda_summary(&usda, &doc),
        summary::digests(&[("building.usda", usda.as_bytes())])
    );
    pinned("l_corner", "usda", &text);
    std::fs::remove_dir_all(&dir).unwrap();
}
