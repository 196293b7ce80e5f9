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
//!   Walls of different heights (a gable and the eaves walls it meets) are bonded up to the
//!   lower wall's top, which the gauge rod of the higher one meets as its own; over it the
//!   higher wall runs on to the corner alone. A lower wall whose top is not level, a higher one
//!   cut under it, or a higher wall ending on the side of a lower one, is butted (W1002).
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
use crate::compile::clip;
use crate::compile::grid::{CourseGrid, GaugeRules};
use crate::compile::junction::{Courses, GaugeLevel, JoinAnchor, JoinStop, Joins};
use crate::compile::LocalOpening;
use crate::diagnostic::Diagnostic;
use crate::elem::{ClipPlane, ElemRep};
use serde::Serialize;
use std::collections::BTreeMap;

/// Walls whose bases differ by more than this (mm) are not bonded; walls whose heights do are
/// bonded up to the lower one's top.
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
                        diagnostics.push(laid_butt([&j.walls[0].id, &j.walls[1].id], j.kind, &reason));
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
            // A lower wall has only the courses under its top: over it this wall runs on.
            let below = (jp.bond == Bond::Bonded)
                .then(|| gauges.courses_below(walls, me, other))
                .flatten();
            let stop = |x: [f64; 2], courses: Courses| JoinStop {
                with: walls[other].wall.id.clone(),
                x,
                courses,
                below,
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
    for (plan, (openings, levels)) in plans
        .iter_mut()
        .zip(gauges.openings.into_iter().zip(gauges.levels))
    {
        plan.joins.gauge_openings = openings;
        plan.joins.gauge_levels = levels;
    }
    Plan {
        walls: plans,
        junctions,
        diagnostics,
    }
}

/// W1002: the junction of walls `ids` could not be bonded, for `reason`.
fn laid_butt(ids: [&str; 2], kind: JunctionKind, reason: &str) -> Diagnostic {
    Diagnostic::warning(
        Code::W1002,
        None,
        format!(
            "walls {} and {} meet at a {}, laid as a butt joint: {reason}",
            ids[0],
            ids[1],
            kind.name()
        ),
    )
    .with_hint(
        "bonded walls need rules with the same courses, one base, and their sills, heads and a lower wall's level top on shared course lines",
    )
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
    // Bonded up to the lower wall's top, over which the higher one runs on alone.
    if let Some((high, low)) = higher_and_lower(walls, [a, b]) {
        let passes = |w: usize| {
            j.walls
                .iter()
                .any(|m| m.wall == w && matches!(m.at, At::Path { .. }))
        };
        // Over the lower wall's top the higher one would stand on it.
        if !passes(high) && passes(low) {
            return Some(format!(
                "wall {}, which ends on the side of wall {}, is higher than it",
                walls[high].wall.id, walls[low].wall.id
            ));
        }
        if !walls[low].clips.is_empty() {
            return Some(format!(
                "they are {} and {} mm high, and the top of the lower, wall {}, is not level",
                round_mm(wa.height),
                round_mm(wb.height),
                walls[low].wall.id
            ));
        }
        if cut_under(&walls[high], &walls[low]) {
            return Some(format!(
                "the top of wall {} is cut lower than the top of wall {} where they meet",
                walls[high].wall.id, walls[low].wall.id
            ));
        }
    }
    None
}

/// Whether `high`'s clips cut into it under `low`'s top where `low` stands across it.
fn cut_under(high: &ElemRep, low: &ElemRep) -> bool {
    let Some(band) = band_across(high, low) else {
        return false;
    };
    let (y, z) = ([0.0, high.wall.thickness], [0.0, low.wall.height]);
    high.clips
        .iter()
        .any(|c| clip::reach(band, y, z, c).1 > SAME_LEVEL_MM)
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

/// What the shared gauge rods ask of each wall, and how many courses each has.
struct Gauges {
    /// The sills and heads its gauge rod meets (`None`: its own).
    openings: Vec<Option<Vec<LocalOpening>>>,
    /// The tops of lower walls bonded to it.
    levels: Vec<Vec<GaugeLevel>>,
    /// Its courses, if it is bonded to another (and has rules).
    courses: Vec<Option<usize>>,
}

impl Gauges {
    /// How many courses `other` has when it is lower than `me`: those of `me`'s it shares.
    fn courses_below(&self, walls: &[ElemRep], me: usize, other: usize) -> Option<usize> {
        let (_, low) = higher_and_lower(walls, [me, other]).filter(|&(high, _)| high == me)?;
        self.courses[low]
    }
}

/// The higher and the lower of two walls, by index; `None` when they are as high.
fn higher_and_lower(walls: &[ElemRep], [a, b]: [usize; 2]) -> Option<(usize, usize)> {
    let (ha, hb) = (walls[a].wall.height, walls[b].wall.height);
    if (ha - hb).abs() <= SAME_LEVEL_MM {
        None
    } else if ha > hb {
        Some((a, b))
    } else {
        Some((b, a))
    }
}

/// The height the wall's courses reach to: its apex where clips cut its top.
fn top_of(elem: &ElemRep) -> f64 {
    let wall = &elem.wall;
    clip::apex(&elem.clips, wall.length, wall.thickness, wall.height)
}

/// Every wall bonded to others meets all their sills and heads, and the tops of the lower ones:
/// one gauge rod per group of walls bonded together. A wall whose own sill or head that gauge
/// rod leaves off the course lines (where its own would not), and walls of different heights
/// whose courses still differ under the lower one's top, are butted against the walls they were
/// bonded to instead (W1002), until no wall is.
fn shared_gauge_rods(
    walls: &[ElemRep],
    graph: &WallGraph,
    rules: &[Option<&AsmRep>],
    junctions: &mut [JunctionPlan],
    diagnostics: &mut Vec<Diagnostic>,
) -> Gauges {
    // Where each wall's own gauge rod leaves its own sills and heads off: what the shared one
    // may leave off too. The same in every round.
    let own: Vec<Vec<LocalOpening>> = walls
        .iter()
        .map(|w| w.openings.iter().map(local).collect())
        .collect();
    let alone: Vec<Option<CourseGrid>> = (0..walls.len())
        .map(|w| {
            Some(CourseGrid::new(
                &GaugeRules::new(rules[w]?),
                top_of(&walls[w]),
                &own[w],
            ))
        })
        .collect();
    loop {
        let (openings, levels) = group_gauges(walls, junctions);
        // Each bonded wall's courses on its group's gauge rod (a wall bonded to none keeps its
        // own, which nothing here needs).
        let grids: Vec<Option<CourseGrid>> = (0..walls.len())
            .map(|w| {
                let rules = GaugeRules::new(rules[w]?);
                let z: Vec<f64> = levels[w].iter().map(|l| l.z).collect();
                Some(CourseGrid::with_levels(
                    &rules,
                    top_of(&walls[w]),
                    openings[w].as_ref()?,
                    &z,
                ))
            })
            .collect();
        let mut butted: Vec<(usize, String)> = Vec::new();
        for w in 0..walls.len() {
            let (Some(together), Some(alone)) = (&grids[w], &alone[w]) else {
                continue;
            };
            let missed = |grid: &CourseGrid, z: f64| grid.missed.iter().any(|m| (m.z - z).abs() < 1e-6);
            let lost = own[w]
                .iter()
                .flat_map(|o| [o.z_min, o.z_max])
                .find(|&z| missed(together, z) && !missed(alone, z));
            if let Some(z) = lost {
                for (k, jp) in junctions.iter().enumerate() {
                    if jp.bond == Bond::Bonded && jp.walls.contains(&w) {
                        butted.push((
                            k,
                            format!(
                                "one gauge rod for the walls bonded to {} leaves its opening edge at {} mm off the course lines",
                                walls[w].wall.id,
                                round_mm(z)
                            ),
                        ));
                    }
                }
            }
        }
        for (k, jp) in junctions.iter().enumerate() {
            if jp.bond != Bond::Bonded {
                continue;
            }
            let Some((high, low)) = higher_and_lower(walls, jp.walls) else {
                continue;
            };
            let (Some(gh), Some(gl)) = (&grids[high], &grids[low]) else {
                continue;
            };
            let same = |c: usize| {
                let (p, q) = (gh.bands().get(c), gl.bands()[c]);
                p.is_some_and(|p| {
                    (p.z_min - q.z_min).abs() < 1e-6 && (p.z_max - q.z_max).abs() < 1e-6 && p.kind == q.kind
                })
            };
            if gl.count == 0 || !(0..gl.count).all(same) {
                butted.push((
                    k,
                    format!(
                        "the courses of wall {} differ from those of the lower wall {} under its top",
                        walls[high].wall.id, walls[low].wall.id
                    ),
                ));
            }
        }
        if butted.is_empty() {
            return Gauges {
                openings,
                levels,
                courses: grids.iter().map(|g| g.as_ref().map(|g| g.count)).collect(),
            };
        }
        butted.sort_by_key(|(k, _)| *k);
        butted.dedup_by_key(|(k, _)| *k);
        for (k, reason) in butted {
            let jp = &mut junctions[k];
            jp.bond = Bond::Butt;
            // A tee's through wall runs on, whichever wall led the bond.
            jp.first = first_of(walls, &graph.junctions[jp.junction], Bond::Butt);
            let ids = jp.walls.map(|w| walls[w].wall.id.as_str());
            diagnostics.push(laid_butt(ids, jp.kind, &reason));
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

/// Each bonded wall's group's openings under its top (the same levels in the same order for
/// every wall of the group; `None` for a wall bonded to none), and the tops of the group's walls
/// lower than it.
#[allow(clippy::type_complexity)]
fn group_gauges(
    walls: &[ElemRep],
    junctions: &[JunctionPlan],
) -> (Vec<Option<Vec<LocalOpening>>>, Vec<Vec<GaugeLevel>>) {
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
    let mut openings: BTreeMap<usize, Vec<LocalOpening>> = BTreeMap::new();
    let mut tops: BTreeMap<usize, Vec<GaugeLevel>> = BTreeMap::new();
    for (w, rep) in walls.iter().enumerate().filter(|(w, _)| bonded[*w]) {
        let g = root(&mut group, w);
        openings
            .entry(g)
            .or_default()
            .extend(rep.openings.iter().map(local));
        tops.entry(g).or_default().push(GaugeLevel {
            wall: rep.wall.id.clone(),
            z: rep.wall.height,
        });
    }
    for openings in openings.values_mut() {
        openings.sort_by(|p, q| p.z_min.total_cmp(&q.z_min).then(p.z_max.total_cmp(&q.z_max)));
        openings.dedup_by(|p, q| p.z_min == q.z_min && p.z_max == q.z_max);
    }
    for levels in tops.values_mut() {
        levels.sort_by(|p, q| p.z.total_cmp(&q.z));
        levels.dedup_by(|p, q| (p.z - q.z).abs() <= SAME_LEVEL_MM);
    }
    let mut shared = Vec::with_capacity(walls.len());
    let mut levels = Vec::with_capacity(walls.len());
    for (w, rep) in walls.iter().enumerate() {
        if !bonded[w] {
            shared.push(None);
            levels.push(Vec::new());
            continue;
        }
        let g = root(&mut group, w);
        let height = rep.wall.height;
        // A higher wall's openings over this one's top are not this one's to meet.
        shared.push(Some(
            openings[&g]
                .iter()
                .filter(|o| o.z_min < height)
                .cloned()
                .collect(),
        ));
        levels.push(
            tops[&g]
                .iter()
                .filter(|l| l.z < height - SAME_LEVEL_MM)
                .cloned()
                .collect(),
        );
    }
    (shared, levels)
}

fn round_mm(v: f64) -> f64 {
    (v * 1000.0).round() / 1000.0
}
