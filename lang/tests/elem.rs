//! Golden-file tests of IFC extraction: each `tests/elem/<case>/` has a `case.json` naming the
//! model (and options); the JSON `asmc elem` prints is pinned by a snapshot, the diagnostics
//! by another, and where the model has IfcOpenShell ground truth (`X.truth.json` next to
//! `X.ifc`), every wall frame, size, opening box and reference face must match it within
//! 0.001 mm (directions within 1e-6, the truth's own rounding); where the truth lists the
//! junctions its generator built (`make_building_fixtures.py`), the wall graph must find
//! exactly those: the same pairs of walls, kinds, angles and places along each wall.

mod support;

use asmrep::building::{At, WallGraph, DEFAULT_TOLERANCE_MM};
use asmrep::elem::{self, ExtractOptions};
use serde_json::Value;
use std::path::Path;

const MM: f64 = 1e-3;
const DIRECTION: f64 = 1e-6;

fn run_case(dir: &Path) {
    let case: Value = serde_json::from_str(&std::fs::read_to_string(dir.join("case.json")).unwrap()).unwrap();
    let model = dir.join(case["model"].as_str().expect("case.json names its model"));
    let options = ExtractOptions {
        wall: case["wall"].as_str().map(String::from),
        reference: case["reference"].as_str().map(String::from),
        ..ExtractOptions::default()
    };
    let loaded = support::load_model(&model, &options);
    let json = elem::to_json(&loaded.elem);
    let rendered = match &loaded.source {
        Some(source) => {
            let name = model.file_name().unwrap().to_string_lossy();
            let source = asmrep::SourceFile::new(name, source.text.clone());
            asmrep::report::render_human(&source, &loaded.diagnostics, false)
        }
        None => String::new(),
    };
    insta::with_settings!({snapshot_path => dir, prepend_module_to_snapshot => false, omit_expression => true}, {
        insta::assert_snapshot!("elem", json);
        insta::assert_snapshot!("diagnostics", rendered);
    });
    // What the CLI prints reads back as the same walls.
    assert_eq!(elem::from_json(&json).unwrap(), loaded.elem);
    let truth_path = model.with_extension("truth.json");
    if truth_path.exists() {
        let truth: Value = serde_json::from_str(&std::fs::read_to_string(&truth_path).unwrap()).unwrap();
        check_truth(&loaded.elem, &truth);
        if let Some(junctions) = truth["junctions"].as_array() {
            check_junctions(
                &WallGraph::of(&loaded.elem.walls, DEFAULT_TOLERANCE_MM),
                junctions,
            );
        }
    }
}

/// The walls of a truth file: `verify_fixture.py` writes one wall (`wall`, `openings`,
/// `column`), our `verify_fixture_walls.py` a list of them under `walls`.
fn truth_walls(truth: &Value) -> Vec<Value> {
    match truth["walls"].as_array() {
        Some(walls) => walls.clone(),
        None => vec![serde_json::json!({
            "id": null,
            "wall": truth["wall"],
            "openings": truth["openings"],
            "reference": truth["column"],
        })],
    }
}

fn near(what: &str, got: f64, want: f64, tol: f64) {
    assert!(
        (got - want).abs() <= tol,
        "{what}: got {got}, IfcOpenShell says {want}"
    );
}

fn vec3(v: &Value) -> [f64; 3] {
    [0, 1, 2].map(|i| v[i].as_f64().unwrap())
}

fn check_truth(elem: &elem::ElemFile, truth: &Value) {
    let expected = truth_walls(truth);
    assert_eq!(elem.walls.len(), expected.len(), "number of walls");
    for (rep, t) in elem.walls.iter().zip(&expected) {
        let w = &rep.wall;
        if let Some(id) = t["id"].as_str() {
            assert_eq!(w.id, id);
        }
        let tw = &t["wall"];
        let m: Vec<[f64; 4]> = tw["global_matrix_mm"]
            .as_array()
            .unwrap()
            .iter()
            .map(|r| [0, 1, 2, 3].map(|i| r[i].as_f64().unwrap()))
            .collect();
        let apply =
            |p: [f64; 3]| [0, 1, 2].map(|r| m[r][0] * p[0] + m[r][1] * p[1] + m[r][2] * p[2] + m[r][3]);
        // (Used for the origin only, whose offset in the placement is zero or small.)
        // The frame's origin in the placement: the axis start, the layers' first face, the bottom.
        let axis_start = &tw["axis_line_local_mm"][0];
        let local_min = vec3(&tw["local_bbox_mm"]["min"]);
        let origin = [axis_start[0].as_f64().unwrap(), local_min[1], local_min[2]];
        for (k, (got, want)) in w.origin.iter().zip(apply(origin)).enumerate() {
            near(&format!("{} origin[{k}]", w.id), *got, want, MM);
        }
        let axes = [
            ("x", &w.x_axis, &tw["x_axis"]),
            ("y", &w.y_axis, &tw["y_axis"]),
            ("z", &w.z_axis, &tw["z_axis"]),
        ];
        for (name, got, want) in axes {
            for (k, (g, t)) in got.iter().zip(vec3(want)).enumerate() {
                near(&format!("{} {name}_axis[{k}]", w.id), *g, t, DIRECTION);
            }
        }
        near("length", w.length, tw["length_mm(axis)"].as_f64().unwrap(), MM);
        near("height", w.height, tw["height_mm"].as_f64().unwrap(), MM);
        near(
            "thickness",
            w.thickness,
            tw["thickness_mm_from_layers"].as_f64().unwrap(),
            MM,
        );

        check_clips(rep, t, &apply, origin);

        let openings = t["openings"].as_array().unwrap();
        assert_eq!(rep.openings.len(), openings.len(), "{} openings", w.id);
        for to in openings {
            let name = to["name"].as_str().unwrap();
            let o = rep
                .openings
                .iter()
                .find(|o| o.name.as_deref() == Some(name))
                .unwrap_or_else(|| panic!("opening {name}"));
            let (lo, hi) = (
                vec3(&to["box_in_wall_mm"]["min"]),
                vec3(&to["box_in_wall_mm"]["max"]),
            );
            // We report the opening's intersection with the wall.
            near("x_min", o.x_min, (lo[0] - origin[0]).clamp(0.0, w.length), MM);
            near("x_max", o.x_max, (hi[0] - origin[0]).clamp(0.0, w.length), MM);
            near("z_min", o.z_min, (lo[2] - origin[2]).clamp(0.0, w.height), MM);
            near("z_max", o.z_max, (hi[2] - origin[2]).clamp(0.0, w.height), MM);
            let filled = !to["fillings"].as_array().unwrap().is_empty();
            assert_eq!(o.filling.is_some(), filled, "{name} filling");
        }

        let tr = &t["reference"];
        match (&rep.reference, tr.is_null()) {
            (None, true) => {}
            (Some(r), false) => {
                let face = tr["face_touching_wall_end_x_mm"].as_f64().unwrap() - origin[0];
                near("face_x", r.face_x, face, MM);
                let at_start = face.abs() < (face - w.length).abs();
                near(
                    "offset",
                    r.offset,
                    if at_start { -face } else { face - w.length },
                    MM,
                );
                let (lo, hi) = (
                    vec3(&tr["box_in_wall_mm"]["min"]),
                    vec3(&tr["box_in_wall_mm"]["max"]),
                );
                // Compared in the wall frame: the truth's directions have 6 decimals, which at
                // 6 m from the origin would be worth 3 µm in world coordinates.
                let d: Vec<f64> = (0..3).map(|k| r.centroid[k] - w.origin[k]).collect();
                let dot = |a: &[f64; 3]| a.iter().zip(&d).map(|(x, y)| x * y).sum::<f64>();
                let local = [dot(&w.x_axis), dot(&w.y_axis), dot(&w.z_axis)];
                for k in 0..3 {
                    let want = (lo[k] + hi[k]) / 2.0 - origin[k];
                    near(
                        &format!("reference centroid, wall-local [{k}]"),
                        local[k],
                        want,
                        MM,
                    );
                }
            }
            (got, _) => panic!("{}: reference {got:?}, IfcOpenShell says {tr}", w.id),
        }
    }
}

/// The graph's junctions against those built: `{"kind", "angle_deg", "walls": [{"id", "at":
/// "start" | "end" | "path", "x_mm" on a path}, ..]}`, in any order.
fn check_junctions(graph: &WallGraph, built: &[Value]) {
    let found: Vec<String> = graph
        .junctions
        .iter()
        .map(|j| format!("{:?} {:?}", j.kind, j.walls.clone().map(|m| m.id)))
        .collect();
    assert_eq!(graph.junctions.len(), built.len(), "junctions found: {found:?}");
    for want in built {
        let meets = want["walls"].as_array().unwrap();
        let ids: Vec<&str> = meets.iter().map(|m| m["id"].as_str().unwrap()).collect();
        let junction = graph
            .junctions
            .iter()
            .find(|j| j.walls.iter().all(|m| ids.contains(&m.id.as_str())))
            .unwrap_or_else(|| panic!("no junction of {ids:?}; found {found:?}"));
        let kind = serde_json::to_value(junction.kind).unwrap();
        assert_eq!(kind, want["kind"], "the kind of the junction of {ids:?}");
        near(
            "angle",
            junction.angle_deg,
            want["angle_deg"].as_f64().unwrap(),
            1e-3,
        );
        for m in meets {
            let meet = junction.walls.iter().find(|w| w.id == m["id"]).unwrap();
            match (meet.at, m["at"].as_str().unwrap()) {
                (At::Start, "start") | (At::End, "end") => {}
                (At::Path { x }, "path") => near("path x", x, m["x_mm"].as_f64().unwrap(), MM),
                (got, want) => panic!("{} at {got:?}, built at {want}", meet.id),
            }
        }
    }
}

/// The clip planes against the truth's (where it lists them; a model written before them has
/// none): the same planes, compared as planes (normal, and where the truth's point lies on
/// ours) in the wall frame, and the truth's world planes as our frame places our local ones.
/// Then the solid itself: its bounding box and volume (IfcOpenShell's mesh) are those of the
/// wall's box cut by our planes.
fn check_clips(rep: &elem::ElemRep, t: &Value, apply: &dyn Fn([f64; 3]) -> [f64; 3], origin: [f64; 3]) {
    let clips = t["clips"].as_array().map_or(&[][..], Vec::as_slice);
    assert_eq!(rep.clips.len(), clips.len(), "{} clips", rep.wall.id);
    // The volume below is that of a box cut by planes: not a mitred wall's.
    if clips.is_empty() {
        return;
    }
    let w = &rep.wall;
    let dot = |a: [f64; 3], b: [f64; 3]| (0..3).map(|k| a[k] * b[k]).sum::<f64>();
    for (got, want) in rep.clips.iter().zip(clips) {
        let (point, normal) = (vec3(&want["local"]["point"]), vec3(&want["local"]["normal"]));
        for (k, (g, t)) in got.normal.iter().zip(normal).enumerate() {
            near(&format!("{} clip normal[{k}]", w.id), *g, t, DIRECTION);
        }
        near(
            &format!("{} clip plane through the truth's point", w.id),
            got.beyond(point),
            0.0,
            MM,
        );
        // World: our local plane placed by our frame is the truth's world plane.
        let world_normal = [0, 1, 2]
            .map(|k| got.normal[0] * w.x_axis[k] + got.normal[1] * w.y_axis[k] + got.normal[2] * w.z_axis[k]);
        let world_point = [0, 1, 2].map(|k| {
            w.origin[k] + got.point[0] * w.x_axis[k] + got.point[1] * w.y_axis[k] + got.point[2] * w.z_axis[k]
        });
        let (tp, tn) = (vec3(&want["world"]["point"]), vec3(&want["world"]["normal"]));
        for k in 0..3 {
            near(
                &format!("{} world clip normal[{k}]", w.id),
                world_normal[k],
                tn[k],
                DIRECTION,
            );
        }
        let offset = dot([0, 1, 2].map(|k| tp[k] - world_point[k]), world_normal);
        near(&format!("{} world clip plane", w.id), offset, 0.0, 10.0 * MM);
    }
    // The cut box's elevation: the rectangle clipped by every plane (their normals have no
    // part across the wall in these models), its area less the openings' (under the slopes
    // here) × thickness the solid's volume.
    let mut polygon = vec![[0.0, 0.0], [w.length, 0.0], [w.length, w.height], [0.0, w.height]];
    for c in &rep.clips {
        assert!(c.normal[1].abs() < DIRECTION, "a clip across the wall");
        let beyond = |p: [f64; 2]| c.beyond([p[0], 0.0, p[1]]);
        let mut next = Vec::new();
        for (i, &p) in polygon.iter().enumerate() {
            let q = polygon[(i + 1) % polygon.len()];
            let (bp, bq) = (beyond(p), beyond(q));
            if bp <= 0.0 {
                next.push(p);
            }
            if (bp < 0.0) != (bq < 0.0) && bp != 0.0 && bq != 0.0 {
                let s = bp / (bp - bq);
                next.push([p[0] + s * (q[0] - p[0]), p[1] + s * (q[1] - p[1])]);
            }
        }
        polygon = next;
    }
    let area: f64 = (0..polygon.len())
        .map(|i| {
            let (p, q) = (polygon[i], polygon[(i + 1) % polygon.len()]);
            p[0] * q[1] - q[0] * p[1]
        })
        .sum::<f64>()
        / 2.0
        - rep
            .openings
            .iter()
            .map(|o| (o.x_max - o.x_min) * (o.z_max - o.z_min))
            .sum::<f64>();
    let volume = t["solid"]["volume_mm3"].as_f64().unwrap();
    near(
        &format!("{} volume, mm³", w.id),
        area * w.thickness,
        volume,
        1e-6 * volume,
    );
    // The world bounding box of the cut solid: its elevation's corners through the thickness.
    let (mut lo, mut hi) = ([f64::MAX; 3], [f64::MIN; 3]);
    for p in &polygon {
        for y in [0.0, w.thickness] {
            let q = apply([origin[0] + p[0], origin[1] + y, origin[2] + p[1]]);
            for k in 0..3 {
                lo[k] = lo[k].min(q[k]);
                hi[k] = hi[k].max(q[k]);
            }
        }
    }
    let (want_lo, want_hi) = (
        vec3(&t["solid"]["world_bbox_mm"]["min"]),
        vec3(&t["solid"]["world_bbox_mm"]["max"]),
    );
    for k in 0..3 {
        near(
            &format!("{} world bbox min[{k}]", w.id),
            lo[k],
            want_lo[k],
            10.0 * MM,
        );
        near(
            &format!("{} world bbox max[{k}]", w.id),
            hi[k],
            want_hi[k],
            10.0 * MM,
        );
    }
}

include!(concat!(env!("OUT_DIR"), "/cases_elem.rs"));
