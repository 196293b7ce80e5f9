//! Buildings laid whole: random rectangular floor plans with interior walls, every wall laid
//! around its junctions, then every wall verified on its own and the building across walls
//! (no two walls' units collide, every junction as declared, the overlap rule across every
//! corner, one order that lays nothing before what carries it).

mod support;

use asmrep::asmrep::{AsmRep, JunctionRule, RuleSpans};
use asmrep::building::assemble::{self, WallOutcome, WallSummary};
use asmrep::building::document::{Building, BuildingSource};
use asmrep::building::{graph::WallGraph, plan, DEFAULT_TOLERANCE_MM};
use asmrep::elem::{ElemRep, Wall};
use asmrep::pipeline::Inputs;
use asmrep::source::SourceFile;
use asmrep::spec::{SpecGapKind, SpecPlane, TaskSpec};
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
    build_with(walls, &[])
}

/// As [`build`], the walls named in `butt` with rules that say `junction = butt`.
fn build_with(walls: &[ElemRep], butt: &[&str]) -> (Building, Vec<Option<TaskSpec>>) {
    let (file, rules, spans) = rules();
    let mut butt_rules = rules.clone();
    butt_rules.layout.junction = JunctionRule::Butt;
    let rules_of: Vec<&AsmRep> = walls
        .iter()
        .map(|w| {
            if butt.contains(&w.wall.id.as_str()) {
                &butt_rules
            } else {
                &rules
            }
        })
        .collect();
    let graph = WallGraph::of(walls, DEFAULT_TOLERANCE_MM);
    let plan = plan(
        walls,
        &graph,
        &rules_of.iter().map(|&r| Some(r)).collect::<Vec<_>>(),
    );
    assert!(
        plan.diagnostics.iter().all(|d| d.code.to_string() != "W1002"),
        "{:#?}",
        plan.diagnostics
    );
    let mut specs = Vec::new();
    let mut outcomes = Vec::new();
    for (wp, rules) in plan.walls.iter().zip(&rules_of) {
        let inputs = Inputs::new(rules, &spans, &file, "model.json", b"{}");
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

/// The stretches of courses a wall leaves open under its clips (`rake` gaps): at a junction cut
/// to an angle, the holes a mason would not leave.
fn rake_gaps(specs: &[Option<TaskSpec>]) -> Vec<String> {
    specs
        .iter()
        .flatten()
        .flat_map(|s| {
            s.gaps
                .iter()
                .filter(|g| g.kind == SpecGapKind::Rake)
                .map(move |g| {
                    format!(
                        "wall {} course {}: {:.1}..{:.1} m",
                        s.wall.id, g.course, g.x_min, g.x_max
                    )
                })
        })
        .collect()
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

/// The room with its walls along y raised to `gable` (mm), as gables over the eaves walls.
fn gabled_room(gable: f64) -> Vec<ElemRep> {
    let mut walls = room(4990.0, 3740.0, &[], 1000.0);
    for w in walls.iter_mut().filter(|w| w.wall.id == "E" || w.wall.id == "W") {
        w.wall.height = gable;
    }
    walls
}

#[test]
fn walls_higher_than_the_walls_they_meet_are_bonded_to_them_up_to_their_top() {
    let walls = gabled_room(1500.0);
    let (building, specs) = build(&walls);
    assert!(
        building.junctions.iter().all(|j| j.bond == "bonded"),
        "{:#?}",
        building.junctions
    );
    verified(&building, &specs).unwrap();
    let spec = |id: &str| specs.iter().flatten().find(|s| s.wall.id == id).unwrap();
    let (s, e) = (spec("S"), spec("E"));
    let eaves = s.courses.len() as u32;
    assert!(e.courses.len() as u32 > eaves + 4, "{} courses", e.courses.len());
    // The courses are the same courses up to the lower wall's top.
    for (a, b) in s.courses.iter().zip(&e.courses) {
        assert_eq!((a.z_min, a.z_max), (b.z_min, b.z_max), "course {}", a.index);
    }
    assert!(
        e.wall.joins.iter().all(|j| j.below_course == Some(eaves)),
        "{:?}",
        e.wall.joins
    );
    let reaches_the_corner = |c: u32| {
        e.units
            .iter()
            .filter(|u| u.course == c)
            .any(|u| u.local.x_min == 0.0)
    };
    // Under the eaves E takes the corner in odd courses (walls along y), over them in every one.
    for c in 0..e.courses.len() as u32 {
        assert_eq!(reaches_the_corner(c), c >= eaves || c % 2 == 1, "course {c}");
    }
    // A spec that leaves the corner to S over S's top is caught.
    let mut corrupt = specs.clone();
    for spec in corrupt.iter_mut().flatten().filter(|s| s.wall.id == "E") {
        spec.wall.joins.iter_mut().for_each(|j| j.below_course = None);
    }
    let report = asmrep::verify::building::verify_building(&building, &corrupt);
    assert!(
        report
            .failures
            .iter()
            .any(|f| f.code.to_string() == "E0642" && f.message.contains("which has")),
        "{:#?}",
        report.failures
    );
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
fn interior_walls_whose_rules_ask_for_butt_joints_are_butted_and_tied() {
    let walls = room(4115.0, 3115.0, &[2000.0], 1000.0);
    let (building, specs) = build_with(&walls, &["I0"]);
    let bonds: Vec<(&str, &str)> = building
        .junctions
        .iter()
        .map(|j| (j.kind.as_str(), j.bond.as_str()))
        .collect();
    assert_eq!(
        bonds.iter().filter(|b| **b == ("corner", "bonded")).count(),
        4,
        "{bonds:?}"
    );
    assert_eq!(
        bonds.iter().filter(|b| **b == ("tee", "butt")).count(),
        2,
        "{bonds:?}"
    );
    let interior = specs.iter().flatten().find(|s| s.wall.id == "I0").unwrap();
    // Tied at both ends, every 450 mm or less up the wall.
    let mut ends: Vec<f64> = interior.wall.ties.iter().map(|t| t.x).collect();
    ends.dedup();
    assert_eq!(ends.len(), 2, "{:?}", interior.wall.ties);
    assert!(interior.wall.joins.is_empty());
    verified(&building, &specs).unwrap();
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
    // Every course is laid to the cut: no stretch left open at either end.
    assert_eq!(rake_gaps(&specs), Vec::<String>::new());
    verified(&building, &specs).unwrap();

    // Each wall's end is cut to the other's face: the one running on to the other's far face,
    // the butting one a head joint (10 mm) from the face it meets.
    let spec_of = |id: &str| specs.iter().flatten().find(|s| s.wall.id == id).unwrap();
    let (a, b) = (spec_of("A"), spec_of("B"));
    let face_distances = |plane: &SpecPlane, other: &TaskSpec| {
        let w = &other.wall;
        let d: Vec<f64> = (0..3).map(|k| plane.point[k] - w.origin[k]).collect();
        let y: f64 = (0..3).map(|k| d[k] * w.y_axis[k]).sum();
        let parallel: f64 = (0..3).map(|k| plane.normal[k] * w.y_axis[k]).sum();
        (y * 1000.0, w.thickness * 1000.0 - y * 1000.0, parallel.abs())
    };
    let runs_on = if butting.wall.id == "A" { b } else { a };
    for (wall, other, distance) in [(butting, runs_on, 10.0), (runs_on, butting, 0.0)] {
        let [clip] = wall.wall.clips.as_slice() else {
            panic!("wall {} has clips {:?}", wall.wall.id, wall.wall.clips);
        };
        let (to_right, to_left, parallel) = face_distances(clip, other);
        assert!((parallel - 1.0).abs() < 1e-9, "wall {}: {clip:?}", wall.wall.id);
        let nearest = if to_right.abs() < to_left.abs() {
            -to_right
        } else {
            to_left
        };
        assert!(
            (nearest.abs() - distance).abs() < 1e-3,
            "wall {}: its end is {nearest} mm from {}'s face",
            wall.wall.id,
            other.wall.id
        );
        assert!(wall.units.iter().any(|u| !u.cut_planes.is_empty()));
    }

    // Laid square-ended (the cuts taken off), the units at the corner collide.
    let mut square_ended = specs.clone();
    for spec in square_ended.iter_mut().flatten() {
        for u in &mut spec.units {
            u.cut_planes.clear();
        }
    }
    let report = asmrep::verify::building::verify_building(&building, &square_ended);
    assert!(
        report.failures.iter().any(|f| f.code.to_string() == "E0641"),
        "{:#?}",
        report.failures
    );
}

/// A 4000 mm wall along x and a 1500 mm stem from its side at `turn` degrees, `at` along it.
fn stem_at(turn: f64, at: f64, courses: u32) -> Vec<ElemRep> {
    let t = 115.0;
    let height = courses as f64 * 83.0;
    let (sin, cos) = turn.to_radians().sin_cos();
    // The stem's axis starts 1 mm off the through wall's face (y = t / 2 from its axis), at
    // `turn` to it: its square-ended body reaches into the through wall on one side.
    vec![
        wall("T", [0.0, 0.0], 0.0, 4000.0, t, height),
        wall("S", [at + cos, t / 2.0 + sin], turn, 1500.0, t, height),
    ]
}

/// The fixture's stem at 60° (and its mirror at 120°): every course laid to the cut, none left
/// open at the butt joint.
#[test]
fn a_stem_at_60_degrees_is_laid_to_its_cut_in_every_course() {
    for turn in [60.0, 120.0] {
        let (building, specs) = build(&stem_at(turn, 1000.0, 4));
        assert_eq!(rake_gaps(&specs), Vec::<String>::new(), "at {turn}°");
        verified(&building, &specs).unwrap();
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 24, ..ProptestConfig::default() })]

    /// Two walls meeting at an end at any angle but a right one: butted, each end cut to the
    /// angle; nothing collides and both walls and the building verify.
    #[test]
    fn walls_at_any_angle_are_cut_to_it_and_verify(
        turn in prop_oneof![25.0f64..80.0, 100.0f64..155.0],
        a_modules in 8u32..20, b_modules in 6u32..16, courses in 4u32..10,
    ) {
        let t = 115.0;
        let (a_length, b_length) = (a_modules as f64 * 125.0, b_modules as f64 * 125.0);
        let walls = vec![
            wall("A", [0.0, 0.0], 0.0, a_length, t, courses as f64 * 83.0),
            wall("B", [a_length, 0.0], 180.0 - turn, b_length, t, courses as f64 * 83.0),
        ];
        let (building, specs) = build(&walls);
        prop_assert_eq!(building.junctions.len(), 1);
        prop_assert_eq!(building.junctions[0].bond.as_str(), "butt");
        for spec in specs.iter().flatten() {
            prop_assert_eq!(spec.wall.clips.len(), 1, "wall {}", spec.wall.id);
        }
        // Every course is laid to the cut, whatever the angle.
        prop_assert_eq!(rake_gaps(&specs), Vec::<String>::new());
        if let Err(e) = verified(&building, &specs) {
            prop_assert!(false, "{}", e);
        }
    }

    /// A wall meeting another's side at any angle but a right one (a tee): butted, the stem's
    /// end cut to the through wall's face; nothing collides and the building verifies.
    #[test]
    fn a_stem_at_any_angle_is_cut_to_the_face_it_meets(
        turn in prop_oneof![30.0f64..80.0, 100.0f64..150.0],
        at_modules in 8u32..16, courses in 4u32..10,
    ) {
        let walls = stem_at(turn, at_modules as f64 * 125.0, courses);
        let (building, specs) = build(&walls);
        prop_assert_eq!(building.junctions.len(), 1, "{:?}", building.junctions);
        prop_assert_eq!(building.junctions[0].kind.as_str(), "tee");
        prop_assert_eq!(building.junctions[0].bond.as_str(), "butt");
        // Every course is laid to the cut, whatever the angle.
        prop_assert_eq!(rake_gaps(&specs), Vec::<String>::new());
        if let Err(e) = verified(&building, &specs) {
            prop_assert!(false, "{}", e);
        }
    }

    /// Random rooms with interior walls across them, some with their end walls raised as
    /// gables: nothing collides, the overlap rule holds across every corner and tee (each
    /// wall's verify checks its joints against the other wall's unit ends), and the building
    /// verifies.
    #[test]
    fn random_floor_plans_verify(
        w_modules in 12u32..30, d_modules in 10u32..24,
        interior in proptest::collection::vec(0.2f64..0.8, 0..3),
        courses in 6u32..14,
        gables in proptest::option::of(1u32..12),
    ) {
        let (w, d) = (w_modules as f64 * 125.0 + 115.0, d_modules as f64 * 125.0 + 115.0);
        let mut xs: Vec<f64> = interior.iter().map(|f| (f * w / 125.0).round() * 125.0).collect();
        xs.sort_by(f64::total_cmp);
        xs.dedup_by(|a, b| (*a - *b).abs() < 500.0);
        xs.retain(|&x| x > 500.0 && x < w - 500.0);
        let mut walls = room(w, d, &xs, courses as f64 * 83.0);
        // The end walls raised as gables over the eaves walls, some courses higher.
        if let Some(more) = gables {
            for wall in walls.iter_mut().filter(|w| w.wall.id == "E" || w.wall.id == "W") {
                wall.wall.height = (courses + more) as f64 * 83.0;
            }
        }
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

/// A bay window's walls: corners of 135° (the walls' axes 45° apart) and 45°. Each end is cut
/// to the angle, a piece tapering to nothing on one face where the cut takes more than a head
/// joint's worth: every course is laid to its cut, nothing left open, and the building verifies.
#[test]
fn corners_at_45_and_135_degrees_are_laid_to_their_cut_in_every_course() {
    let t = 115.0;
    for heading in [45.0, 135.0] {
        let walls = vec![
            wall("A", [0.0, 0.0], 0.0, 3000.0, t, 1000.0),
            wall("B", [3000.0, 0.0], heading, 2000.0, t, 1000.0),
        ];
        let (building, specs) = build(&walls);
        assert_eq!(building.junctions[0].bond, "butt", "heading {heading}");
        assert_eq!(rake_gaps(&specs), Vec::<String>::new(), "heading {heading}");
        verified(&building, &specs).unwrap();
        let raked = specs
            .iter()
            .flatten()
            .flat_map(|s| &s.units)
            .filter(|u| !u.cut_planes.is_empty())
            .count();
        assert!(raked >= 24, "heading {heading}: {raked} raked pieces");
    }
}
