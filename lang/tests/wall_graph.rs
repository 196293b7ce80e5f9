//! The wall graph on a model and on random rooms: the fixture's pentagon of walls is pinned by
//! a snapshot (and the same model in metres gives the same graph); any rectangular room, placed
//! and turned anyhow, has four square corners, two tees more with a wall across it, and no
//! free ends.

mod support;

use asmrep::building::{At, JunctionKind, WallGraph, DEFAULT_TOLERANCE_MM};
use asmrep::elem::{ElemRep, ExtractOptions, Wall};
use proptest::prelude::*;
use std::path::Path;

fn fixture_graph(name: &str) -> (Vec<ElemRep>, WallGraph) {
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/fixtures/ifc")
        .join(name);
    let loaded = support::load_model(&path, &ExtractOptions::default());
    let walls = loaded.elem.walls;
    let graph = WallGraph::of(&walls, DEFAULT_TOLERANCE_MM);
    (walls, graph)
}

/// `corner_walls.ifc` is five walls, each starting where the one before ends and turning 72°
/// to the left (the truth's frames: headings 10°, 82°, 154°, 226°, 298°): a closed pentagon.
#[test]
fn the_corner_walls_fixture_is_a_pentagon_of_corners() {
    let (walls, graph) = fixture_graph("corner_walls.ifc");
    insta::assert_snapshot!("corner_walls_graph", graph.to_json());
    let pairs: Vec<[usize; 2]> = graph
        .junctions
        .iter()
        .map(|j| j.walls.clone().map(|m| m.wall))
        .collect();
    assert_eq!(pairs, [[0, 1], [0, 4], [1, 2], [2, 3], [3, 4]]);
    for j in &graph.junctions {
        assert_eq!(
            (j.kind, j.angle_deg, j.square),
            (JunctionKind::Corner, 72.0, false)
        );
        // The later wall of the ring starts where the earlier one ends.
        let [a, b] = j.walls.clone();
        let (first, next) = if (a.wall + 1) % walls.len() == b.wall {
            (a, b)
        } else {
            (b, a)
        };
        assert_eq!((first.at, next.at), (At::End, At::Start));
    }
    assert!(graph.free_ends.is_empty());
    assert_eq!(graph.diagnostics.len(), 5);
}

#[test]
fn the_same_model_in_metres_gives_the_same_graph() {
    let (walls, graph) = fixture_graph("corner_walls.ifc");
    let (metre_walls, metre_graph) = fixture_graph("corner_walls_metre.ifc");
    // Its walls have other GlobalIds, in the same order.
    let mut text = metre_graph.to_json();
    for (metre, mm) in metre_walls.iter().zip(&walls) {
        assert_eq!(metre.wall.name, mm.wall.name);
        text = text.replace(&metre.wall.id, &mm.wall.id);
    }
    assert_eq!(text, graph.to_json());
}

fn wall(origin: [f64; 2], x_axis: [f64; 2], length: f64, thickness: f64) -> ElemRep {
    ElemRep {
        wall: Wall {
            id: format!("W{:.0}-{:.0}", origin[0], origin[1]),
            name: None,
            ifc_class: "IfcWall".to_string(),
            storey: None,
            origin: [origin[0], origin[1], 0.0],
            x_axis: [x_axis[0], x_axis[1], 0.0],
            y_axis: [-x_axis[1], x_axis[0], 0.0],
            z_axis: [0.0, 0.0, 1.0],
            length,
            height: 2800.0,
            thickness,
        },
        openings: Vec::new(),
        reference: None,
        clips: Vec::new(),
    }
}

/// A room `width` × `depth` outside, walls `thickness` thick: the south and north walls run
/// the whole width, the west and east ones between them; `across` puts a wall from the south
/// wall to the north one at that fraction of the room; all turned by `turn` and moved by
/// `shift`.
fn room(
    width: f64,
    depth: f64,
    thickness: f64,
    across: Option<f64>,
    turn: f64,
    shift: [f64; 2],
) -> Vec<ElemRep> {
    let (sin, cos) = turn.sin_cos();
    let rotate = |p: [f64; 2]| [cos * p[0] - sin * p[1], sin * p[0] + cos * p[1]];
    let place = |p: [f64; 2]| {
        let r = rotate(p);
        [r[0] + shift[0], r[1] + shift[1]]
    };
    let inner = depth - 2.0 * thickness;
    let mut plan = vec![
        ([0.0, 0.0], [1.0, 0.0], width),
        ([width, depth], [-1.0, 0.0], width),
        ([0.0, depth - thickness], [0.0, -1.0], inner),
        ([width, thickness], [0.0, 1.0], inner),
    ];
    if let Some(fraction) = across {
        // Clear of the west and east walls by 50 mm and more.
        let free = width - 4.0 * thickness - 100.0;
        let x = 1.5 * thickness + 50.0 + fraction * free;
        plan.push(([x + thickness / 2.0, thickness], [0.0, 1.0], inner));
    }
    plan.into_iter()
        .map(|(origin, axis, length)| wall(place(origin), rotate(axis), length, thickness))
        .collect()
}

proptest! {
    #[test]
    fn a_rectangular_room_has_four_square_corners_and_no_free_ends(
        width in 1500.0..15000.0f64,
        depth in 1500.0..15000.0f64,
        thickness in 100.0..300.0f64,
        across in proptest::option::of(0.0..1.0f64),
        turn in 0.0..std::f64::consts::TAU,
        shift in proptest::array::uniform2(-1.0e6..1.0e6f64),
    ) {
        let walls = room(width, depth, thickness, across, turn, shift);
        let graph = WallGraph::of(&walls, DEFAULT_TOLERANCE_MM);
        let count = |kind| graph.junctions.iter().filter(|j| j.kind == kind).count();
        let tees = if across.is_some() { 2 } else { 0 };
        prop_assert_eq!(count(JunctionKind::Corner), 4, "{:#?}", graph);
        prop_assert_eq!(count(JunctionKind::Tee), tees, "{:#?}", graph);
        prop_assert_eq!(graph.junctions.len(), 4 + tees);
        prop_assert!(graph.free_ends.is_empty());
        prop_assert!(graph.junctions.iter().all(|j| j.square && j.angle_deg == 90.0));
        prop_assert!(graph.diagnostics.is_empty());
        // The wall across ends on the side walls, which it passes on their path.
        for j in graph.junctions.iter().filter(|j| j.kind == JunctionKind::Tee) {
            let across_wall = j.walls.iter().find(|m| m.wall == 4).expect("the tee is the wall across");
            prop_assert!(matches!(across_wall.at, At::Start | At::End));
        }
    }
}

/// The tee's model with its junction declared (`building_tee_connected.ifc`: the stem
/// `ATSTART`, the through wall `ATPATH`): the reader keeps the connection, the graph marks the
/// junction declared and has nothing to say; ends the model gives otherwise are W1003, a
/// connection between walls that do not meet W1004.
#[test]
fn the_models_connections_are_read_and_checked_against_the_geometry() {
    use asmrep::elem::{Connection, ConnectionEnd};
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fixtures/ifc/building_tee_connected.ifc");
    let loaded = support::load_model(&path, &ExtractOptions::default());
    let (walls, connections) = (loaded.elem.walls, loaded.elem.connections);
    let through = walls
        .iter()
        .find(|w| w.wall.name.as_deref() == Some("Wall-Through"))
        .unwrap();
    let stem = walls
        .iter()
        .find(|w| w.wall.name.as_deref() == Some("Wall-Stem"))
        .unwrap();
    assert_eq!(
        connections,
        [Connection {
            relating: through.wall.id.clone(),
            related: stem.wall.id.clone(),
            relating_end: ConnectionEnd::AtPath,
            related_end: ConnectionEnd::AtStart,
        }]
    );
    let graph = WallGraph::of(&walls, DEFAULT_TOLERANCE_MM).with_connections(&walls, &connections);
    assert!(graph.junctions[0].declared);
    assert!(graph.diagnostics.is_empty(), "{:?}", graph.diagnostics);
    // Undeclared, the graph is the geometry's alone.
    assert!(!WallGraph::of(&walls, DEFAULT_TOLERANCE_MM).junctions[0].declared);

    let wrong = Connection {
        related_end: ConnectionEnd::AtEnd,
        ..connections[0].clone()
    };
    let graph = WallGraph::of(&walls, DEFAULT_TOLERANCE_MM).with_connections(&walls, &[wrong]);
    let codes: Vec<String> = graph.diagnostics.iter().map(|d| d.code.to_string()).collect();
    assert_eq!(codes, ["W1003"]);
    assert!(
        graph.diagnostics[0].message.contains("at its end"),
        "{}",
        graph.diagnostics[0].message
    );

    let far = wall([100_000.0, 0.0], [1.0, 0.0], 3000.0, 115.0);
    let mut more = walls.clone();
    more.push(far.clone());
    let apart = Connection {
        relating: through.wall.id.clone(),
        related: far.wall.id.clone(),
        relating_end: ConnectionEnd::AtEnd,
        related_end: ConnectionEnd::AtStart,
    };
    let graph = WallGraph::of(&more, DEFAULT_TOLERANCE_MM).with_connections(&more, &[apart]);
    let codes: Vec<String> = graph.diagnostics.iter().map(|d| d.code.to_string()).collect();
    assert_eq!(codes, ["W1004"]);
}

/// A stem the authoring tool stopped 40 mm short of the through wall, with the junction declared:
/// laid as declared (W1005), its start no longer a free end; 200 mm short (more than either
/// wall is thick) it is not (W1004); undeclared, a 40 mm gap is no junction at all.
#[test]
fn a_declared_junction_a_little_apart_is_laid_as_declared() {
    use asmrep::elem::{Connection, ConnectionEnd};
    // The through wall along x, its faces at y = 0 and 115; the stem from y = 155 (40 mm off).
    let through = wall([0.0, 0.0], [1.0, 0.0], 3000.0, 115.0);
    let stem_at = |gap: f64| {
        let mut stem = wall([1500.0 + 57.5, 115.0 + gap], [0.0, 1.0], 2000.0, 115.0);
        stem.wall.id = "stem".into();
        stem
    };
    let declared = |stem: &ElemRep| Connection {
        relating: through.wall.id.clone(),
        related: stem.wall.id.clone(),
        relating_end: ConnectionEnd::AtPath,
        related_end: ConnectionEnd::AtStart,
    };
    let codes = |g: &WallGraph| -> Vec<String> { g.diagnostics.iter().map(|d| d.code.to_string()).collect() };

    let walls = vec![through.clone(), stem_at(40.0)];
    assert!(WallGraph::of(&walls, DEFAULT_TOLERANCE_MM).junctions.is_empty());
    let graph = WallGraph::of(&walls, DEFAULT_TOLERANCE_MM).with_connections(&walls, &[declared(&walls[1])]);
    assert_eq!(codes(&graph), ["W1005"]);
    let [junction] = graph.junctions.as_slice() else {
        panic!("{:#?}", graph.junctions)
    };
    assert!(junction.declared && junction.square);
    assert_eq!(junction.kind, JunctionKind::Tee);
    assert!(
        !graph
            .free_ends
            .iter()
            .any(|e| e.id == "stem" && e.at == At::Start),
        "{:?}",
        graph.free_ends
    );
    // Laid, the gap is closed: the stem, bonded, runs into the through wall to its far face
    // (y = 0) in its courses, and stops a joint short of its near face in the others.
    let (_, analysis) = support::analyze_file(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/b_running_wall_center.asm"),
    );
    let rules = analysis.asmrep.unwrap();
    let plan = asmrep::building::plan(&walls, &graph, &[Some(&rules), Some(&rules)]);
    let stem = &plan.walls[1];
    assert!(
        stem.elem.wall.origin[1].abs() < 1e-6,
        "{:?}",
        stem.elem.wall.origin
    );
    assert_eq!(stem.joins.stops.len(), 1);
    assert!(
        (stem.joins.stops[0].x[1] - 125.0).abs() < 1e-6,
        "{:?}",
        stem.joins.stops
    );

    let far = vec![through.clone(), stem_at(200.0)];
    let graph = WallGraph::of(&far, DEFAULT_TOLERANCE_MM).with_connections(&far, &[declared(&far[1])]);
    assert_eq!(codes(&graph), ["W1004"]);
    assert!(graph.junctions.is_empty());
}
