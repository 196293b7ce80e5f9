//! Buildings laid whole: random rectangular floor plans with interior walls, every wall laid
//! around its junctions, then every wall verified on its own and the building across walls
//! (no two walls' units collide, every junction as declared, the overlap rule across every
//! corner, one order that lays nothing before what carries it).

mod support;

use asmrep::asmrep::{AsmRep, RuleSpans};
use asmrep::building::assemble::{self, WallOutcome, WallSummary};
use asmrep::building::document::{Building, BuildingSource};
use asmrep::building::{graph::WallGraph, plan, DEFAULT_TOLERANCE_MM};
use asmrep::elem::{ElemRep, Wall};
use asmrep::pipeline::Inputs;
use asmrep::source::SourceFile;
use asmrep::spec::TaskSpec;
use proptest::prelude::*;
use std::path::Path;

/// A wall as authoring tools write it: its axis (centre line) from `start` heading `heading`
/// degrees, `length` long; the frame's origin on its right face.
fn wall(id: &str, start: [f64; 2], heading: f64, length: f64, thickness: f64, height: f64) -> ElemRep {
    let (sin, cos) = heading.to_radians().sin_cos();
    let half = thickness / 2.0;
    ElemRep {
        wall: Wall {
            id: id.into(),
            name: None,
            ifc_class: "IfcWall".into(),
            origin: [start[0] + sin * half, start[1] - cos * half, 0.0],
            x_axis: [cos, sin, 0.0],
            y_axis: [-sin, cos, 0.0],
            z_axis: [0.0, 0.0, 1.0],
            length,
            height,
            thickness,
            storey: None,
        },
        openings: vec![],
        reference: None,
        clips: Vec::new(),
    }
}

fn rules() -> (SourceFile, AsmRep, RuleSpans) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/b_running_wall_center.asm");
    let (file, analysis) = support::analyze_file(&path);
    let rules = analysis.asmrep.expect("the example's rules check");
    (file, rules, analysis.spans)
}

/// Lays `walls` as `asmc build` does (in one thread), and returns the building and the specs.
fn build(walls: &[ElemRep]) -> (Building, Vec<Option<TaskSpec>>) {
    let (file, rules, spans) = rules();
    let graph = WallGraph::of(walls, DEFAULT_TOLERANCE_MM);
    let plan = plan(walls, &graph, &vec![Some(&rules); walls.len()]);
    let inputs = Inputs::new(&rules, &spans, &file, "model.json", b"{}");
    let mut specs = Vec::new();
    let mut outcomes = Vec::new();
    for wp in &plan.walls {
        let laid = assemble::lay_wall(&inputs, wp);
        let errors: Vec<_> = laid.diagnostics.iter().filter(|d| d.is_error()).collect();
        assert!(errors.is_empty(), "wall {}: {errors:#?}", wp.elem.wall.id);
        let spec = laid.spec().map(|s| s.task_spec());
        outcomes.push(WallOutcome {
            rules: Some("rules.asm".into()),
            spec: Some(format!("walls/{}.json", wp.elem.wall.id)),
            summary: laid
                .layout
                .as_ref()
                .map(|l| WallSummary::of(l, rules.layout.gauge.bed_joint_range.max)),
            warnings: laid.diagnostics.len() - errors.len(),
            errors: 0,
        });
        specs.push(spec);
    }
    let source = BuildingSource {
        project: "asmrep.toml".into(),
        model: "model.json".into(),
        model_sha256: String::new(),
    };
    (assemble::document(source, walls, &graph, &plan, &outcomes), specs)
}

/// Every wall verifies on its own, and the building across walls.
fn verified(building: &Building, specs: &[Option<TaskSpec>]) -> Result<(), String> {
    let mut failures = Vec::new();
    for spec in specs.iter().flatten() {
        let report = asmrep::verify::verify(spec);
        failures.extend(
            report
                .failures
                .iter()
                .map(|f| format!("wall {}: {} {}", spec.wall.id, f.code, f.message)),
        );
    }
    let report = asmrep::verify::building::verify_building(building, specs);
    failures.extend(
        report
            .failures
            .iter()
            .map(|f| format!("building: {} {}", f.code, f.message)),
    );
    if failures.is_empty() {
        Ok(())
    } else {
        Err(failures.join("\n"))
    }
}

/// A room `w` × `d` (centre lines) of 115 mm walls, and interior walls across it at `xs`
/// (from the room's left centre line), each a tee at both ends.
fn room(w: f64, d: f64, xs: &[f64], height: f64) -> Vec<ElemRep> {
    let t = 115.0;
    let mut walls = vec![
        wall("S", [0.0, 0.0], 0.0, w, t, height),
        wall("E", [w, 0.0], 90.0, d, t, height),
        wall("N", [w, d], 180.0, w, t, height),
        wall("W", [0.0, d], 270.0, d, t, height),
    ];
    for (k, &x) in xs.iter().enumerate() {
        walls.push(wall(&format!("I{k}"), [x, 0.0], 90.0, d, t, height));
    }
    walls
}

#[test]
fn a_room_of_four_walls_is_bonded_at_every_corner_and_verifies() {
    let walls = room(4990.0, 3740.0, &[], 1000.0);
    let (building, specs) = build(&walls);
    assert_eq!(building.junctions.len(), 4);
    assert!(
        building
            .junctions
            .iter()
            .all(|j| j.kind == "corner" && j.bond == "bonded"),
        "{:#?}",
        building.junctions
    );
    verified(&building, &specs).unwrap();
    // Every corner unit over a square the other wall took below rests on that wall.
    assert!(!building.carried_across.is_empty());
    // Walls along x run through in even courses: S's course 0 reaches the outer corner.
    let s = specs[0].as_ref().unwrap();
    let first = s
        .units
        .iter()
        .filter(|u| u.course == 0)
        .map(|u| u.local.x_min)
        .fold(f64::MAX, f64::min);
    assert_eq!(first, 0.0);
    assert_eq!(s.wall.length, 4.99 + 0.115);
    let ends = |c: u32| {
        let xs: Vec<f64> = s
            .units
            .iter()
            .filter(|u| u.course == c)
            .flat_map(|u| [u.local.x_min, u.local.x_max])
            .collect();
        (xs[0], xs[xs.len() - 1])
    };
    // In odd courses the walls along y run through: S stops a joint from their inner faces.
    assert_eq!(ends(0), (0.0, 5.105));
    assert_eq!(ends(1), (0.125, 4.98));
    println!("{}", serde_json::to_string(&s.wall.joins).unwrap());
}

#[test]
fn an_interior_wall_is_bonded_into_the_walls_it_meets() {
    let walls = room(4990.0, 3740.0, &[2000.0], 1000.0);
    let (building, specs) = build(&walls);
    let tees = building.junctions.iter().filter(|j| j.kind == "tee").count();
    assert_eq!(tees, 2, "{:#?}", building.junctions);
    verified(&building, &specs).unwrap();
}

#[test]
fn the_cross_wall_verifier_sees_walls_laid_alone_collide() {
    // The same room, each wall laid alone (no plan): the corners are laid twice.
    let walls = room(4990.0, 3740.0, &[], 500.0);
    let (file, rules, spans) = rules();
    let inputs = Inputs::new(&rules, &spans, &file, "model.json", b"{}");
    let specs: Vec<Option<TaskSpec>> = walls
        .iter()
        .map(|w| inputs.compile(w).spec().map(|s| s.task_spec()))
        .collect();
    let (building, _) = build(&walls);
    let report = asmrep::verify::building::verify_building(&building, &specs);
    let codes: std::collections::BTreeSet<_> = report.failures.iter().map(|f| f.code.to_string()).collect();
    assert!(codes.contains("E0641"), "{:#?}", report.failures);
    assert!(codes.contains("E0642"), "{:#?}", report.failures);
}

#[test]
fn walls_at_60_degrees_are_butted_and_tied() {
    let t = 115.0;
    let walls = vec![
        wall("A", [0.0, 0.0], 0.0, 3000.0, t, 1000.0),
        wall("B", [3000.0, 0.0], 120.0, 2000.0, t, 1000.0),
    ];
    let (building, specs) = build(&walls);
    assert_eq!(building.junctions.len(), 1);
    assert_eq!(building.junctions[0].bond, "butt");
    let butting = specs
        .iter()
        .flatten()
        .find(|s| s.wall.id != building.junctions[0].first)
        .unwrap();
    assert!(!butting.wall.ties.is_empty());
    verified(&building, &specs).unwrap();
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Random rooms with interior walls across them: nothing collides, the overlap rule holds
    /// across every corner and tee (each wall's verify checks its joints against the other
    /// wall's unit ends), and the building verifies.
    #[test]
    fn random_floor_plans_verify(
        w_modules in 12u32..30, d_modules in 10u32..24,
        interior in proptest::collection::vec(0.2f64..0.8, 0..3),
        courses in 6u32..14,
    ) {
        let (w, d) = (w_modules as f64 * 125.0 + 115.0, d_modules as f64 * 125.0 + 115.0);
        let mut xs: Vec<f64> = interior.iter().map(|f| (f * w / 125.0).round() * 125.0).collect();
        xs.sort_by(f64::total_cmp);
        xs.dedup_by(|a, b| (*a - *b).abs() < 500.0);
        xs.retain(|&x| x > 500.0 && x < w - 500.0);
        let walls = room(w, d, &xs, courses as f64 * 83.0);
        let (building, specs) = build(&walls);
        prop_assert!(building.junctions.iter().all(|j| j.bond == "bonded"), "{:#?}", building.junctions);
        prop_assert_eq!(building.totals.bonded, 4 + 2 * xs.len());
        if let Err(e) = verified(&building, &specs) {
            prop_assert!(false, "{}", e);
        }
    }
}

#[test]
fn a_wall_of_a_building_is_not_re_planned_alone() {
    let walls = room(4990.0, 3740.0, &[], 500.0);
    let (file, rules, spans) = rules();
    let graph = WallGraph::of(&walls, DEFAULT_TOLERANCE_MM);
    let plan = plan(&walls, &graph, &vec![Some(&rules); walls.len()]);
    let inputs = Inputs::new(&rules, &spans, &file, "model.json", b"{}");
    let laid = assemble::lay_wall(&inputs, &plan.walls[0]);
    let text = String::from_utf8(laid.spec().unwrap().to_vec()).unwrap();
    let spec: TaskSpec = serde_json::from_str(&text).unwrap();
    let as_built =
        asmrep::replan::asbuilt::parse(r#"{"format": "asmrep.asbuilt/1", "units": [{"id": "c0u0"}]}"#)
            .unwrap();
    let replanned = asmrep::replan::replan(&text, &spec, &as_built);
    assert!(replanned.spec.is_none());
    assert_eq!(replanned.diagnostics[0].code.to_string(), "E0802");
    assert!(
        replanned.diagnostics[0].message.contains("a wall of a building"),
        "{}",
        replanned.diagnostics[0].message
    );
}
