//! How each junction of the wall graph is laid, and what that asks of each wall: where its ends
//! are, which stretches of which courses the walls joining it take, where its bond is anchored,
//! and which gauge rod it shares.
//!
//! * A **bonded** corner, tee or crossing: the two walls take the square they share in turns,
//!   course by course. At a corner the wall running through reaches the outer corner and the
//!   other stops a head joint from its inner face (a quoin); at a tee the cross wall runs into
//!   the through wall to its far face on alternate courses; at a crossing each passes through
//!   on alternate courses. Walls along the world x axis run through in even courses, walls
//!   along y in odd ones (a mason turns every corner of a course the same way), and a wall is
//!   anchored at its bonded end, so the bond turns the corner. Bonded walls share one gauge
//!   rod: every sill and head of every wall bonded to them, so their courses are the same.
//! * A **butt** joint: one wall runs to the other's far face, the other stops a head joint short
//!   of its near face, tied to it with wall ties every few courses. Junctions where either
//!   wall's rules say `junction = butt`, junctions not at 90° (W1001), between walls whose
//!   courses cannot line up or where one wall has no rules (W1002), are butted.
//! * Walls in line, end to end, are laid as they are: each end is a wall end.
//!
//! Where the model put a wall's end (at the other's axis, its face, a mitre) does not matter:
//! each end at a junction is set from the other wall's band.

use super::graph::{band_across, faces_across, At, Junction, JunctionKind, WallGraph};
use crate::asmrep::{AsmRep, JunctionRule};
use crate::codes::Code;
use crate::compile::grid::{CourseGrid, GaugeRules};
use crate::compile::junction::{Courses, JoinAnchor, JoinStop, Joins};
use crate::compile::LocalOpening;
use crate::diagnostic::Diagnostic;
use crate::elem::{ClipPlane, ElemRep};
use serde::Serialize;

/// Walls whose bases or heights differ by more than this (mm) are not bonded.
const SAME_LEVEL_MM: f64 = 0.5;
/// The most a wall tie is apart from the next one up a butt joint, mm (EN 1996-1-1 asks ties
/// at most 450 mm apart vertically at a butt joint between walls).
pub const TIE_SPACING_MM: f64 = 450.0;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Bond {
    Bonded,
    Butt,
}

impl Bond {
    /// As `building.json` and `verify` name it.
    pub fn name(self) -> &'static str {
        match self {
            Bond::Bonded => "bonded",
            Bond::Butt => "butt",
        }
    }
}

/// How one junction of the graph is laid.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct JunctionPlan {
    /// Its index in the graph's junctions.
    pub junction: usize,
    pub kind: JunctionKind,
    pub bond: Bond,
    /// The walls, by index, as in the graph.
    pub walls: [usize; 2],
    /// Bonded: the wall that runs through (a corner), is continuous (a tee's through wall) or
    /// passes (a crossing) in even courses; the other does so in odd ones. Butt: the wall
    /// that runs on, the other butts against it.
    pub first: usize,
}

/// What the building asks of one wall.
#[derive(Debug, Clone, PartialEq)]
pub struct WallPlan {
    /// The wall with its ends where its junctions put them (origin and openings moved with its
    /// start).
    pub elem: ElemRep,
    pub joins: Joins,
    /// Where the wall's start moved, mm along its axis (negative: it grew backwards).
    pub start_moved: f64,
    /// The butt joints where this wall stops against another: the other wall, and the wall
    /// end (x, wall-local, after the move) the ties are at.
    pub butts: Vec<(String, f64)>,
}

/// The plan of a building: each wall's, each junction's, and the diagnostics.
#[derive(Debug, Clone, PartialEq)]
pub struct Plan {
    pub walls: Vec<WallPlan>,
    pub junctions: Vec<JunctionPlan>,
    pub diagnostics: Vec<Diagnostic>,
}

/// Plans how `walls` are laid together, given their graph and each wall's rules (`None`: the
/// wall has none and is not laid; walls joining it butt against where it stands).
pub fn plan(walls: &[ElemRep], graph: &WallGraph, rules: &[Option<&AsmRep>]) -> Plan {
    let mut diagnostics = Vec::new();
    let mut junctions: Vec<JunctionPlan> = graph
        .junctions
        .iter()
        .enumerate()
        .filter(|(_, j)| j.kind != JunctionKind::Inline)
        .map(|(k, j)| {
            let walls_of = [j.walls[0].wall, j.walls[1].wall];
            let asked_butt = walls_of
                .iter()
                .any(|&w| rules[w].is_some_and(|r| r.layout.junction == JunctionRule::Butt));
            let bond = match bond_refused(walls, rules, j) {
                // What the rules ask for needs no warning.
                _ if asked_butt => Bond::Butt,
                None => Bond::Bonded,
                Some(reason) => {
                    // W1001 already says why a junction not at 90° is butted.
                    if j.square {
                        diagnostics.push(
                            Diagnostic::warning(
                                Code::W1002,
                                None,
                                format!(
                                    "walls {} and {} meet at a {}, laid as a butt joint: {reason}",
                                    j.walls[0].id,
                                    j.walls[1].id,
                                    j.kind.name()
                                ),
                            )
                            .with_hint(
                                "bonded walls need rules with the same courses, and the same base and height",
                            ),
                        );
                    }
                    Bond::Butt
                }
            };
            JunctionPlan {
                junction: k,
                kind: j.kind,
                bond,
                walls: walls_of,
                first: first_of(walls, j, bond),
            }
        })
        .collect();
    let gauges = shared_gauge_rods(walls, graph, rules, &mut junctions, &mut diagnostics);

    let mut plans: Vec<WallPlan> = walls
        .iter()
        .map(|elem| WallPlan {
            elem: elem.clone(),
            joins: Joins::default(),
            start_moved: 0.0,
            butts: Vec::new(),
        })
        .collect();
    // Each wall's ends as the junctions set them (None: as modelled), and its stops in the
    // model's x (moved with the start below).
    let mut ends: Vec<[Option<f64>; 2]> = vec![[None, None]; walls.len()];
    let mut anchors: Vec<[Option<usize>; 2]> = vec![[None, None]; walls.len()];
    let mut butt_ends: Vec<Vec<(String, usize)>> = vec![Vec::new(); walls.len()];
    // The planes the ends at junctions not at 90° are cut to (the model's x).
    let mut end_clips: Vec<Vec<ClipPlane>> = vec![Vec::new(); walls.len()];
    for jp in &junctions {
        let j = &graph.junctions[jp.junction];
        for (k, meet) in j.walls.iter().enumerate() {
            let (me, other) = (meet.wall, j.walls[1 - k].wall);
            let Some(band) = band_across(&walls[me], &walls[other]) else {
                continue;
            };
            let joint = head_joint(rules[me]);
            let leads = me == jp.first;
            // The courses this wall runs through, enters or passes in.
            let through = if leads { Courses::Even } else { Courses::Odd };
            let stop = |x: [f64; 2], courses: Courses| JoinStop {
                with: walls[other].wall.id.clone(),
                x,
                courses,
            };
            let end = match meet.at {
                At::Start => Some(0),
                At::End => Some(1),
                At::Path { .. } => None,
            };
            match (jp.bond, end) {
                // This wall ends here, bonded: to the other's far face in its courses, a joint
                // short of its near face in the others.
                (Bond::Bonded, Some(e)) => {
                    ends[me][e] = Some(band[e]);
                    let x = if e == 0 {
                        [band[0], band[1] + joint]
                    } else {
                        [band[0] - joint, band[1]]
                    };
                    plans[me].joins.stops.push(stop(x, through.other()));
                    anchors[me][e] = Some(if leads { 0 } else { 1 });
                }
                // It passes here: the other wall takes its band and a joint each side in the
                // other's courses.
                (Bond::Bonded, None) => {
                    plans[me]
                        .joins
                        .stops
                        .push(stop([band[0] - joint, band[1] + joint], through.other()));
                }
                // At an angle the end is cut to the other's face (see `oblique_end`).
                (Bond::Butt, Some(e)) if !j.square => {
                    if let Some(faces) = faces_across(&walls[me], &walls[other]) {
                        let (plane, x) = oblique_end(faces, e, leads, joint, walls[me].wall.thickness);
                        ends[me][e] = Some(x);
                        end_clips[me].push(plane);
                    }
                    if !leads {
                        butt_ends[me].push((walls[other].wall.id.clone(), e));
                    }
                }
                // It runs on: to the far side of the other's band.
                (Bond::Butt, Some(e)) if leads => ends[me][e] = Some(band[e]),
                // It butts: a joint short of the other's band.
                (Bond::Butt, Some(e)) => {
                    ends[me][e] = Some(if e == 0 { band[1] + joint } else { band[0] - joint });
                    butt_ends[me].push((walls[other].wall.id.clone(), e));
                }
                // A butted crossing: the second wall is laid either side of the first.
                (Bond::Butt, None) if !leads => plans[me]
                    .joins
                    .stops
                    .push(stop([band[0] - joint, band[1] + joint], Courses::All)),
                (Bond::Butt, None) => {}
            }
        }
    }
    for (w, plan) in plans.iter_mut().enumerate() {
        let length = plan.elem.wall.length;
        let [start, end] = [ends[w][0].unwrap_or(0.0), ends[w][1].unwrap_or(length)];
        if end - start <= 0.0 {
            // Walls that meet over their whole length (a wall shorter than the other's
            // thickness): laid as modelled, the verifier across walls says what collides.
            continue;
        }
        plan.elem.clips.append(&mut end_clips[w]);
        move_start(&mut plan.elem, start, end - start);
        plan.start_moved = start;
        for stop in &mut plan.joins.stops {
            stop.x = [stop.x[0] - start, stop.x[1] - start];
        }
        plan.joins.stops.sort_by(|a, b| a.x[0].total_cmp(&b.x[0]));
        let new_length = plan.elem.wall.length;
        plan.butts = butt_ends[w]
            .iter()
            .map(|(with, e)| (with.clone(), if *e == 0 { 0.0 } else { new_length }))
            .collect();
        // Anchored at the start's bonded end if it has one, else at the end's.
        plan.joins.anchor = match anchors[w] {
            [Some(through), _] => Some(JoinAnchor {
                x: 0.0,
                dir: 1.0,
                through,
            }),
            [None, Some(through)] => Some(JoinAnchor {
                x: new_length,
                dir: -1.0,
                through,
            }),
            [None, None] => None,
        };
    }
    for (plan, gauge) in plans.iter_mut().zip(gauges) {
        plan.joins.gauge_openings = gauge;
    }
    Plan {
        walls: plans,
        junctions,
        diagnostics,
    }
}

/// A wall ending at its end `e` (0 its start, 1 its end) against a wall at an angle other than
/// 90°, given that wall's `faces` in its frame: the plane its units are cut to, and where its
/// box then ends so that the plane crosses the box's end. A wall that runs on reaches the other's
/// far face (the outer corner), the other stops a `joint` short of that wall's near face: a
/// butt joint of even width along the face, as a mason cuts the units to the angle.
fn oblique_end(
    faces: [ClipPlane; 2],
    e: usize,
    runs_on: bool,
    joint: f64,
    thickness: f64,
) -> (ClipPlane, f64) {
    let outwards = if e == 0 { -1.0 } else { 1.0 };
    let mut plane = faces[usize::from(runs_on == (e == 1))];
    plane.normal = plane.normal.map(|n| n * outwards);
    if !runs_on {
        for k in 0..3 {
            plane.point[k] -= plane.normal[k] * joint;
        }
    }
    let [nx, ny, _] = plane.normal;
    let x_at = |y: f64| plane.point[0] - ny * (y - plane.point[1]) / nx;
    let (a, b) = (x_at(0.0), x_at(thickness));
    (plane, if e == 0 { a.min(b) } else { a.max(b) })
}

/// Why the junction `j` cannot be bonded, if it cannot.
fn bond_refused(walls: &[ElemRep], rules: &[Option<&AsmRep>], j: &Junction) -> Option<String> {
    let [a, b] = [j.walls[0].wall, j.walls[1].wall];
    if !j.square {
        return Some(format!("they meet at {}°", j.angle_deg));
    }
    let (Some(ra), Some(rb)) = (rules[a], rules[b]) else {
        let bare = if rules[a].is_none() { a } else { b };
        return Some(format!("no rules apply to wall {}", walls[bare].wall.id));
    };
    if GaugeRules::new(ra) != GaugeRules::new(rb) {
        return Some("their rules lay different courses (unit height, bed joints or gauge)".into());
    }
    let (wa, wb) = (&walls[a].wall, &walls[b].wall);
    if (wa.origin[2] - wb.origin[2]).abs() > SAME_LEVEL_MM {
        return Some(format!(
            "their bases are {} mm apart",
            round_mm(wa.origin[2] - wb.origin[2]).abs()
        ));
    }
    if (wa.height - wb.height).abs() > SAME_LEVEL_MM {
        return Some(format!(
            "they are {} and {} mm high",
            round_mm(wa.height),
            round_mm(wb.height)
        ));
    }
    None
}

/// Which wall of `j` leads (see [`JunctionPlan::first`]). Bonded: the one nearer the world x
/// axis, so every corner of a course turns the same way. Butt: a tee's or crossing's through
/// wall, else the same choice as bonded.
fn first_of(walls: &[ElemRep], j: &Junction, bond: Bond) -> usize {
    let [a, b] = [j.walls[0].wall, j.walls[1].wall];
    if bond == Bond::Butt {
        match (j.walls[0].at, j.walls[1].at) {
            (At::Path { .. }, At::Start | At::End) => return a,
            (At::Start | At::End, At::Path { .. }) => return b,
            _ => {}
        }
    }
    let along_x = |w: usize| {
        let x = walls[w].wall.x_axis;
        x[0].abs() >= x[1].abs()
    };
    // The lower index when both lie the same way.
    if along_x(b) && !along_x(a) {
        b
    } else {
        a
    }
}

fn head_joint(rules: Option<&AsmRep>) -> f64 {
    rules.map_or(0.0, |r| r.pattern.head_joint)
}

/// Moves the wall's start by `start` along its axis and gives it `length`: its openings,
/// reference face and clips keep their place in the world.
fn move_start(elem: &mut ElemRep, start: f64, length: f64) {
    let wall = &mut elem.wall;
    for k in 0..3 {
        wall.origin[k] += wall.x_axis[k] * start;
    }
    wall.length = length;
    for o in &mut elem.openings {
        o.x_min -= start;
        o.x_max -= start;
    }
    if let Some(r) = &mut elem.reference {
        r.face_x -= start;
    }
    for clip in &mut elem.clips {
        clip.point[0] -= start;
    }
}

/// Every wall bonded to others meets all their sills and heads: one gauge rod per group of
/// walls bonded together. A wall whose own sill or head that gauge rod leaves off the course
/// lines (where its own would not) is butted against the walls it was bonded to instead
/// (W1002), until no wall is. Returns each wall's gauge openings (`None`: its own).
fn shared_gauge_rods(
    walls: &[ElemRep],
    graph: &WallGraph,
    rules: &[Option<&AsmRep>],
    junctions: &mut [JunctionPlan],
    diagnostics: &mut Vec<Diagnostic>,
) -> Vec<Option<Vec<LocalOpening>>> {
    loop {
        let gauges = group_openings(walls, junctions);
        let clashing: Vec<(usize, f64)> = (0..walls.len())
            .filter_map(|w| {
                let shared = gauges[w].as_ref()?;
                let rules = GaugeRules::new(rules[w]?);
                let own: Vec<LocalOpening> = walls[w].openings.iter().map(local).collect();
                let missed = |openings: &[LocalOpening]| -> Vec<f64> {
                    let grid = CourseGrid::new(&rules, walls[w].wall.height, openings);
                    grid.missed.iter().map(|m| m.z).collect()
                };
                let (alone, together) = (missed(&own), missed(shared));
                let levels = own.iter().flat_map(|o| [o.z_min, o.z_max]);
                let lost = levels
                    .filter(|z| together.iter().any(|m| (m - z).abs() < 1e-6))
                    .find(|z| !alone.iter().any(|m| (m - z).abs() < 1e-6))?;
                Some((w, lost))
            })
            .collect();
        if clashing.is_empty() {
            return gauges;
        }
        for (w, z) in clashing {
            for jp in junctions
                .iter_mut()
                .filter(|j| j.bond == Bond::Bonded && j.walls.contains(&w))
            {
                jp.bond = Bond::Butt;
                // A tee's through wall runs on, whichever wall led the bond.
                jp.first = first_of(walls, &graph.junctions[jp.junction], Bond::Butt);
                let other = jp.walls[if jp.walls[0] == w { 1 } else { 0 }];
                diagnostics.push(
                    Diagnostic::warning(
                        Code::W1002,
                        None,
                        format!(
                            "walls {} and {} meet at a {}, laid as a butt joint: one gauge rod for the walls bonded to {} leaves its opening edge at {} mm off the course lines",
                            walls[w].wall.id,
                            walls[other].wall.id,
                            jp.kind.name(),
                            walls[w].wall.id,
                            round_mm(z)
                        ),
                    )
                    .with_hint("sills and heads on the same course lines in walls that meet let them be bonded"),
                );
            }
        }
    }
}

fn local(o: &crate::elem::Opening) -> LocalOpening {
    LocalOpening {
        id: o.id.clone(),
        x_min: o.x_min,
        x_max: o.x_max,
        z_min: o.z_min,
        z_max: o.z_max,
    }
}

/// Each bonded wall's group's openings (the same levels in the same order for every wall of
/// the group); `None` for a wall bonded to none.
fn group_openings(walls: &[ElemRep], junctions: &[JunctionPlan]) -> Vec<Option<Vec<LocalOpening>>> {
    fn root(group: &mut [usize], mut w: usize) -> usize {
        while group[w] != w {
            group[w] = group[group[w]];
            w = group[w];
        }
        w
    }
    let mut group: Vec<usize> = (0..walls.len()).collect();
    let mut bonded = vec![false; walls.len()];
    for jp in junctions.iter().filter(|j| j.bond == Bond::Bonded) {
        let (a, b) = (root(&mut group, jp.walls[0]), root(&mut group, jp.walls[1]));
        group[a.max(b)] = a.min(b);
        bonded[jp.walls[0]] = true;
        bonded[jp.walls[1]] = true;
    }
    let mut levels: std::collections::BTreeMap<usize, Vec<LocalOpening>> = Default::default();
    for (w, rep) in walls.iter().enumerate().filter(|(w, _)| bonded[*w]) {
        let g = root(&mut group, w);
        levels
            .entry(g)
            .or_default()
            .extend(rep.openings.iter().map(local));
    }
    for openings in levels.values_mut() {
        openings.sort_by(|p, q| p.z_min.total_cmp(&q.z_min).then(p.z_max.total_cmp(&q.z_max)));
        openings.dedup_by(|p, q| p.z_min == q.z_min && p.z_max == q.z_max);
    }
    (0..walls.len())
        .map(|w| bonded[w].then(|| levels[&root(&mut group, w)].clone()))
        .collect()
}

fn round_mm(v: f64) -> f64 {
    (v * 1000.0).round() / 1000.0
}
