//! The building from its laid walls: the ties at its butt joints, what carries what across its
//! bonded junctions, and one laying order for all of it (`building.json`).
//!
//! The order is storey by storey and course by course across the walls, so that corners rise
//! together: a step lays one course of one wall, in that wall's own order. Every unit rests on
//! units of lower courses, of its own wall or, at a bonded junction, of the wall it is bonded
//! to, so laying the courses from the lowest up never lays a unit before what carries it.

use super::plan::{Bond, Plan, WallPlan, TIE_SPACING_MM};
use super::world::WorldBox;
use crate::compile::junction::{JoinStop, Tie};
use crate::compile::WallLayout;
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, HashMap};

/// The least overlap, mm, by which a unit of another wall counts as carrying one.
const CARRIES_MM: f64 = 1.0;

/// Puts wall ties in the bed joints at the wall's butt joints, at most [`TIE_SPACING_MM`] apart
/// up the joint (the first no higher than that over the base), and at least one.
pub fn place_ties(layout: &mut WallLayout, plan: &WallPlan) {
    let joints: Vec<f64> = layout
        .courses
        .windows(2)
        .map(|pair| (pair[0].z_max + pair[1].z_min) / 2.0)
        .collect();
    let mut levels = Vec::new();
    let mut last = 0.0;
    for (k, &z) in joints.iter().enumerate() {
        let next = joints.get(k + 1).copied().unwrap_or(layout.height);
        if next - last > TIE_SPACING_MM {
            levels.push(z);
            last = z;
        }
    }
    // A wall lower than the spacing still gets one, in its middle bed joint.
    if levels.is_empty() && !joints.is_empty() {
        levels.push(joints[joints.len() / 2]);
    }
    layout.ties = plan
        .butts
        .iter()
        .flat_map(|(with, x)| {
            levels.iter().map(move |&z| Tie {
                with: with.clone(),
                x: *x,
                z,
            })
        })
        .collect();
}

/// A wall's units near what other walls take of it, as world boxes: all a building needs of a
/// wall to find what carries what across its junctions.
#[derive(Debug, Clone, PartialEq)]
pub struct JoinedUnits {
    pub id: String,
    /// What other walls take of it: with whom, where, in which courses.
    pub joins: Vec<JoinStop>,
    /// By course: (the unit's id in the spec, box) of the units within a unit's length of a
    /// join.
    pub units: BTreeMap<u32, Vec<(String, WorldBox)>>,
    /// The widest bed joint the wall's rules allow, mm.
    pub bed_max: f64,
}

impl JoinedUnits {
    /// From a wall as the compiler laid it.
    pub fn of_layout(layout: &WallLayout, bed_max: f64) -> JoinedUnits {
        let origin: [f64; 3] = layout.frame.origin();
        let axes = layout.frame.axes();
        JoinedUnits::near(
            layout.wall_id.clone(),
            layout.joins.clone(),
            layout.unit_length,
            bed_max,
            layout.units.iter().map(|u| (u.course, u.x, u)),
            |u| {
                (
                    crate::spec::unit_id(u.course, u.index),
                    WorldBox::of_local(origin, axes, u.x, u.y, u.z),
                )
            },
        )
    }

    /// The units (course, wall-local x in mm, the unit) within `reach` of a join, each with its
    /// id and world box as `named` gives them: the one reading of a laid wall and of a spec.
    pub fn near<U>(
        id: String,
        joins: Vec<JoinStop>,
        reach: f64,
        bed_max: f64,
        units: impl Iterator<Item = (u32, [f64; 2], U)>,
        named: impl Fn(U) -> (String, WorldBox),
    ) -> JoinedUnits {
        let mut near: BTreeMap<u32, Vec<(String, WorldBox)>> = BTreeMap::new();
        if !joins.is_empty() {
            for (course, x, u) in units {
                if joins
                    .iter()
                    .any(|j| x[0] < j.x[1] + reach && x[1] > j.x[0] - reach)
                {
                    near.entry(course).or_default().push(named(u));
                }
            }
        }
        JoinedUnits {
            id,
            joins,
            units: near,
            bed_max,
        }
    }
}

/// A unit carried by units of another wall.
#[derive(Debug, Clone, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Across {
    /// `wall/c3u0`.
    pub unit: String,
    pub on: Vec<String>,
}

/// What carries what across the walls' bonded junctions: each unit over a stretch another wall
/// took in the course below, and that wall's units under it.
pub fn carried_across(walls: &[&JoinedUnits]) -> Vec<Across> {
    let by_id: HashMap<&str, usize> = walls
        .iter()
        .enumerate()
        .map(|(k, w)| (w.id.as_str(), k))
        .collect();
    let mut out = Vec::new();
    for wall in walls {
        // Each join's wall looked up once, not for every unit.
        let joins: Vec<(&JoinStop, &JoinedUnits)> = wall
            .joins
            .iter()
            .filter_map(|j| Some((j, walls[*by_id.get(j.with.as_str())?])))
            .collect();
        for (&course, units) in wall.units.range(1..) {
            for (id, boxed) in units {
                let mut on = Vec::new();
                let probe = under(boxed, wall.bed_max);
                let reach = probe.bounds();
                for &(join, other) in &joins {
                    if !join.holds(course as usize - 1) {
                        continue;
                    }
                    for (carrier_id, carrier) in other.units.get(&(course - 1)).into_iter().flatten() {
                        // The world bounds first: most carriers are far off, and cheap to tell.
                        if boxes_meet(&reach, &carrier.bounds()) && probe.intersects(carrier, 0.0) {
                            on.push(unit_name(&other.id, carrier_id));
                        }
                    }
                }
                if !on.is_empty() {
                    on.sort();
                    on.dedup();
                    out.push(Across {
                        unit: unit_name(&wall.id, id),
                        on,
                    });
                }
            }
        }
    }
    out
}

fn boxes_meet(a: &[f64; 6], b: &[f64; 6]) -> bool {
    (0..3).all(|k| a[k] < b[k + 3] && b[k] < a[k + 3])
}

/// The slab of space under a unit where what carries it has its top: the unit's footprint
/// less [`CARRIES_MM`] each side, from a bed joint's widest under it to a hair under it.
fn under(boxed: &WorldBox, bed_max: f64) -> WorldBox {
    let down = boxed.axes[2];
    let depth = bed_max + 1.0;
    let mut centre = boxed.centre;
    for k in 0..3 {
        centre[k] -= down[k] * (boxed.half[2] + depth / 2.0 + 0.1);
    }
    WorldBox {
        centre,
        axes: boxed.axes,
        half: [
            boxed.half[0] - CARRIES_MM,
            boxed.half[1] - CARRIES_MM,
            depth / 2.0,
        ],
    }
}

/// `wall/c3u0`: a unit of the building, by its wall and its id in the wall's spec.
pub fn unit_name(wall: &str, unit: &str) -> String {
    format!("{wall}/{unit}")
}

/// One step of the building's order: a course of a wall.
#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
pub struct Step {
    pub wall: String,
    pub course: u32,
}

/// The building's order: by the height of the courses' bottoms (to the micrometre), then by
/// the walls' order in the model. `walls` gives each laid wall's id, the world height of its
/// base and its courses' bottoms (wall-local, mm).
pub fn building_sequence<'a>(walls: impl Iterator<Item = (&'a str, f64, &'a [f64])>) -> Vec<Step> {
    let mut keyed: Vec<(i64, usize, u32, &str)> = Vec::new();
    for (w, (id, base, bottoms)) in walls.enumerate() {
        for (c, z) in bottoms.iter().enumerate() {
            keyed.push((((base + z) * 1000.0).round() as i64, w, c as u32, id));
        }
    }
    keyed.sort_unstable();
    keyed
        .into_iter()
        .map(|(_, _, course, id)| Step {
            wall: id.to_string(),
            course,
        })
        .collect()
}

/// How many of the plan's junctions are bonded, and how many butted.
pub fn bond_counts(plan: &Plan) -> (usize, usize) {
    let bonded = plan.junctions.iter().filter(|j| j.bond == Bond::Bonded).count();
    (bonded, plan.junctions.len() - bonded)
}

/// What the building keeps of a laid wall once its spec is written.
#[derive(Debug, Clone, PartialEq)]
pub struct WallSummary {
    pub units: usize,
    pub cuts: usize,
    pub ties: usize,
    /// World height of its base, mm, and its courses' bottoms (wall-local, mm).
    pub base: f64,
    pub bottoms: Vec<f64>,
    pub joined: JoinedUnits,
}

impl WallSummary {
    pub fn of(layout: &WallLayout, bed_max: f64) -> WallSummary {
        WallSummary {
            units: layout.units.len(),
            cuts: layout
                .units
                .iter()
                .filter(|u| u.kind == crate::compile::UnitKind::Cut)
                .count(),
            ties: layout.ties.len(),
            base: layout.frame.origin()[2],
            bottoms: layout.courses.iter().map(|c| c.z_min).collect(),
            joined: JoinedUnits::of_layout(layout, bed_max),
        }
    }
}

/// One wall's outcome, for the document.
#[derive(Debug, Clone, PartialEq)]
pub struct WallOutcome {
    /// The rule file's name, `None` for a wall no rules matched.
    pub rules: Option<String>,
    /// The spec's path relative to `building.json`, when written.
    pub spec: Option<String>,
    pub summary: Option<WallSummary>,
    pub warnings: usize,
    pub errors: usize,
}

/// `building.json` of walls `walls` laid by `plan`, each with its outcome.
pub fn document(
    source: super::document::BuildingSource,
    walls: &[crate::elem::ElemRep],
    graph: &super::graph::WallGraph,
    plan: &Plan,
    outcomes: &[WallOutcome],
) -> super::document::Building {
    use super::document::{Building, BuildingJunction, BuildingWall, Storey, Totals, FORMAT};
    let laid: Vec<usize> = (0..walls.len())
        .filter(|&w| outcomes[w].summary.is_some())
        .collect();
    let summary = |w: usize| outcomes[w].summary.as_ref().expect("a laid wall");
    let joined: Vec<&JoinedUnits> = laid.iter().map(|&w| &summary(w).joined).collect();
    let carried = carried_across(&joined);
    let sequence = building_sequence(laid.iter().map(|&w| {
        (
            walls[w].wall.id.as_str(),
            summary(w).base,
            summary(w).bottoms.as_slice(),
        )
    }));
    // Storeys by the model's storey of each wall, else by base to the millimetre; lowest first.
    let mut storeys: BTreeMap<(i64, String), Vec<String>> = BTreeMap::new();
    let mut lowest: BTreeMap<String, i64> = BTreeMap::new();
    let key = |rep: &crate::elem::ElemRep| {
        let base = rep.wall.origin[2].round() as i64;
        rep.wall
            .storey
            .clone()
            .unwrap_or_else(|| format!("base {} m", base as f64 / 1000.0))
    };
    for rep in walls {
        let base = rep.wall.origin[2].round() as i64;
        let low = lowest.entry(key(rep)).or_insert(base);
        *low = (*low).min(base);
    }
    for rep in walls {
        let name = key(rep);
        storeys
            .entry((lowest[&name], name))
            .or_default()
            .push(rep.wall.id.clone());
    }
    let storeys = storeys
        .into_iter()
        .map(|((base, name), walls)| Storey {
            name,
            base: base as f64 / 1000.0,
            walls,
        })
        .collect();
    let building_walls: Vec<BuildingWall> = walls
        .iter()
        .zip(outcomes)
        .filter_map(|(rep, o)| {
            Some(BuildingWall {
                id: rep.wall.id.clone(),
                name: rep.wall.name.clone(),
                rules: o.rules.clone()?,
                spec: o.spec.clone(),
                units: o.summary.as_ref().map_or(0, |s| s.units),
                cuts: o.summary.as_ref().map_or(0, |s| s.cuts),
                ties: o.summary.as_ref().map_or(0, |s| s.ties),
                warnings: o.warnings,
                errors: o.errors,
            })
        })
        .collect();
    let junctions: Vec<BuildingJunction> = plan
        .junctions
        .iter()
        .map(|jp| {
            let j = &graph.junctions[jp.junction];
            BuildingJunction {
                kind: jp.kind.name().to_string(),
                bond: jp.bond.name().to_string(),
                walls: [j.walls[0].id.clone(), j.walls[1].id.clone()],
                angle_deg: j.angle_deg,
                // To the micrometre, as the specs write lengths.
                point: j.point.map(|c| (c * 1000.0).round() / 1e6 + 0.0),
                first: walls[jp.first].wall.id.clone(),
            }
        })
        .collect();
    let (bonded, butt) = bond_counts(plan);
    let totals = Totals {
        walls: walls.len(),
        laid: laid.len(),
        units: building_walls.iter().map(|w| w.units).sum(),
        cuts: building_walls.iter().map(|w| w.cuts).sum(),
        junctions: junctions.len(),
        bonded,
        butt,
        ties: building_walls.iter().map(|w| w.ties).sum(),
        warnings: outcomes.iter().map(|o| o.warnings).sum::<usize>() + plan.diagnostics.len(),
        errors: outcomes.iter().map(|o| o.errors).sum(),
    };
    Building {
        format: FORMAT.to_string(),
        length_unit: "m".to_string(),
        source,
        storeys,
        unmatched: walls
            .iter()
            .zip(outcomes)
            .filter(|(_, o)| o.rules.is_none())
            .map(|(rep, _)| rep.wall.id.clone())
            .collect(),
        walls: building_walls,
        junctions,
        totals,
        carried_across: carried,
        sequence,
    }
}

/// Lays one wall of the building: compiled around what the walls joining it take, its ties
/// placed. `asmc build` runs it for every wall on several threads; tests run it in one.
pub fn lay_wall<'w>(
    inputs: &'w crate::pipeline::Inputs<'w>,
    plan: &'w WallPlan,
) -> crate::pipeline::Wall<'w> {
    let mut wall = inputs.compile_joined(&plan.elem, &plan.joins);
    if let Some(layout) = &mut wall.layout {
        place_ties(layout, plan);
    }
    wall
}
