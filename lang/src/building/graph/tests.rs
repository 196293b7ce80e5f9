use super::*;
use crate::elem::Wall;

/// A wall from `start` (its frame's origin, base at `base`) heading `heading` degrees from the
/// world x axis, its y to the left of it.
fn wall(id: &str, start: [f64; 2], heading: f64, length: f64, base: f64) -> ElemRep {
    let (sin, cos) = heading.to_radians().sin_cos();
    ElemRep {
        wall: Wall {
            id: id.to_string(),
            name: None,
            ifc_class: "IfcWall".to_string(),
            storey: None,
            origin: [start[0], start[1], base],
            x_axis: [cos, sin, 0.0],
            y_axis: [-sin, cos, 0.0],
            z_axis: [0.0, 0.0, 1.0],
            length,
            height: 3000.0,
            thickness: 200.0,
        },
        openings: Vec::new(),
        reference: None,
        clips: Vec::new(),
    }
}

fn graph(walls: &[ElemRep]) -> WallGraph {
    WallGraph::of(walls, DEFAULT_TOLERANCE_MM)
}

fn only_junction(graph: &WallGraph) -> &Junction {
    assert_eq!(graph.junctions.len(), 1, "{graph:#?}");
    &graph.junctions[0]
}

fn meets(j: &Junction) -> [(usize, At, Side); 2] {
    j.walls.clone().map(|m| (m.wall, m.at, m.side))
}

#[test]
fn an_l_turning_left_is_a_square_corner_whichever_wall_comes_first() {
    // B stands on A's end, on A's left.
    let a = wall("A", [0.0, 0.0], 0.0, 4000.0, 0.0);
    let b = wall("B", [4000.0, 0.0], 90.0, 3000.0, 0.0);
    for (walls, (ia, ib)) in [(vec![a.clone(), b.clone()], (0, 1)), (vec![b, a], (1, 0))] {
        let g = graph(&walls);
        let j = only_junction(&g);
        assert_eq!(
            (j.kind, j.angle_deg, j.square),
            (JunctionKind::Corner, 90.0, true)
        );
        assert_eq!(j.point, [3900.0, 100.0, 0.0]);
        let mut expected = [(ia, At::End, Side::Left), (ib, At::Start, Side::Left)];
        expected.sort_by_key(|m| m.0);
        assert_eq!(meets(j), expected);
        assert_eq!(j.walls.iter().find(|m| m.wall == ia).unwrap().id, "A");
        assert_eq!(g.free_ends.len(), 2);
        assert!(g.diagnostics.is_empty());
    }
}

#[test]
fn an_l_turning_right_has_the_other_wall_on_the_right() {
    // B butts A's end face and runs to the right of A.
    let a = wall("A", [0.0, 0.0], 0.0, 4000.0, 0.0);
    let b = wall("B", [4000.0, 200.0], -90.0, 3000.0, 0.0);
    for walls in [vec![a.clone(), b.clone()], vec![b, a]] {
        let g = graph(&walls);
        let j = only_junction(&g);
        assert_eq!((j.kind, j.square), (JunctionKind::Corner, true));
        assert_eq!(j.point, [4100.0, 100.0, 0.0]);
        let by_id = |id: &str| j.walls.iter().find(|m| m.id == id).unwrap().clone();
        assert_eq!((by_id("A").at, by_id("A").side), (At::End, Side::Right));
        assert_eq!(by_id("B").at, At::Start);
        assert_eq!(g.free_ends.len(), 2);
    }
}

#[test]
fn a_wall_ending_on_the_side_of_another_is_a_tee() {
    let a = wall("A", [0.0, 0.0], 0.0, 6000.0, 0.0);
    let b = wall("B", [3100.0, 200.0], 90.0, 3000.0, 0.0);
    let g = graph(&[a, b]);
    let j = only_junction(&g);
    assert_eq!(j.kind, JunctionKind::Tee);
    // A passes by B's end, beyond both of B's faces.
    assert_eq!(
        meets(j),
        [
            (0, At::Path { x: 3000.0 }, Side::Left),
            (1, At::Start, Side::Both)
        ]
    );
    assert_eq!(j.point, [3000.0, 100.0, 0.0]);
    let free: Vec<(usize, At)> = g.free_ends.iter().map(|e| (e.wall, e.at)).collect();
    assert_eq!(free, [(0, At::Start), (0, At::End), (1, At::End)]);
}

#[test]
fn walls_passing_through_each_other_cross() {
    let a = wall("A", [0.0, 0.0], 0.0, 6000.0, 0.0);
    let b = wall("B", [3100.0, -3000.0], 90.0, 6000.0, 0.0);
    let g = graph(&[a, b]);
    let j = only_junction(&g);
    assert_eq!(j.kind, JunctionKind::Cross);
    assert_eq!(
        meets(j),
        [
            (0, At::Path { x: 3000.0 }, Side::Both),
            (1, At::Path { x: 3100.0 }, Side::Both)
        ]
    );
    assert_eq!(g.free_ends.len(), 4);
}

#[test]
fn a_free_standing_wall_has_two_free_ends() {
    let g = graph(&[wall("A", [10.0, 20.0], 30.0, 4000.0, 0.0)]);
    assert!(g.junctions.is_empty());
    let free: Vec<At> = g.free_ends.iter().map(|e| e.at).collect();
    assert_eq!(free, [At::Start, At::End]);
}

#[test]
fn parallel_walls_side_by_side_do_not_meet() {
    let a = wall("A", [0.0, 0.0], 0.0, 4000.0, 0.0);
    let b = wall("B", [1000.0, 200.0], 0.0, 4000.0, 0.0);
    let g = graph(&[a, b]);
    assert!(g.junctions.is_empty(), "{g:#?}");
    assert_eq!(g.free_ends.len(), 4);
}

#[test]
fn parallel_walls_end_to_end_are_inline_with_no_warning() {
    let a = wall("A", [0.0, 0.0], 0.0, 4000.0, 0.0);
    // Running the other way, its frame turned round: the same band, 5 mm on.
    let b = wall("B", [8005.0, 200.0], 180.0, 4000.0, 0.0);
    let g = graph(&[a, b]);
    let j = only_junction(&g);
    assert_eq!(
        (j.kind, j.angle_deg, j.square),
        (JunctionKind::Inline, 0.0, false)
    );
    assert_eq!(
        meets(j),
        [(0, At::End, Side::Neither), (1, At::End, Side::Neither)]
    );
    assert_eq!(j.point, [4002.5, 100.0, 0.0]);
    assert!(g.diagnostics.is_empty());
}

#[test]
fn walls_of_different_storeys_do_not_meet() {
    let a = wall("A", [0.0, 0.0], 0.0, 4000.0, 0.0);
    let b = wall("B", [4000.0, 0.0], 90.0, 3000.0, 3000.0);
    let g = graph(&[a, b]);
    assert!(g.junctions.is_empty());
    assert_eq!(g.free_ends.len(), 4);
}

#[test]
fn a_corner_at_60_degrees_is_not_square_and_warns_of_a_butt_joint() {
    let a = wall("A", [0.0, 0.0], 0.0, 4000.0, 0.0);
    let b = wall("B", [4000.0, 0.0], 120.0, 3000.0, 0.0);
    let g = graph(&[a, b]);
    let j = only_junction(&g);
    assert_eq!(
        (j.kind, j.angle_deg, j.square),
        (JunctionKind::Corner, 60.0, false)
    );
    assert_eq!(j.walls.clone().map(|m| m.at), [At::End, At::Start]);
    assert_eq!(g.diagnostics.len(), 1);
    let d = &g.diagnostics[0];
    assert_eq!(d.code, Code::W1001);
    assert!(d.message.contains("A and B meet at 60°") && d.message.contains("butt joint"));
}

/// A plan of `rooms` × `rooms` square rooms: candidate pairs grow with the walls, not their
/// square (all pairs would be 13 million here).
#[test]
fn candidate_pairs_stay_linear_in_the_walls() {
    let rooms = 50;
    let size = 4000.0;
    let mut walls = Vec::new();
    for i in 0..=rooms {
        for j in 0..rooms {
            let (along, across) = (j as f64 * size, i as f64 * size);
            walls.push(wall("H", [along, across], 0.0, size, 0.0));
            walls.push(wall("V", [across + 200.0, along], 90.0, size, 0.0));
        }
    }
    // And one wall straight across the plan, corner to corner, whose bounding box holds all.
    let plan = rooms as f64 * size;
    walls.push(wall("D", [0.0, 0.0], 45.0, plan * 2f64.sqrt(), 0.0));
    let footprints: Vec<Option<Footprint>> = walls.iter().map(Footprint::of).collect();
    let (pairs, examined) = candidate_pairs(&footprints, DEFAULT_TOLERANCE_MM);
    let n = walls.len();
    assert_eq!(n, 5101);
    assert!(examined <= 20 * n, "{examined} pairs looked at for {n} walls");
    assert!(pairs.len() <= 10 * n, "{} candidates for {n} walls", pairs.len());
    assert!(pairs.len() >= n, "the walls of a grid touch");
    let with_diagonal = pairs.iter().filter(|&&(_, j)| j == n - 1).count();
    assert!(
        with_diagonal <= 20 * rooms,
        "{with_diagonal} candidates for the wall across"
    );
}
