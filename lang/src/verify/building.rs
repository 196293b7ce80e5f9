//! `asmc verify building.json`: the checks across walls, after each wall's spec is verified on
//! its own. No two units of different walls overlap; every junction is laid as declared
//! (bonded: each wall takes the shared square in the courses the other leaves; butt: the wall
//! that stops is tied, and neither takes from the other); `carried_across` is what lies under
//! the units over the squares; and the building's order lays every course of every wall once,
//! after the courses that carry it, in its wall and across walls.

use super::Report;
use crate::building::assemble::{carried_across, JoinedUnits};
use crate::building::document::Building;
use crate::building::plan::Bond;
use crate::building::world::{Cut, WorldBox};
use crate::codes::Code;
use crate::spec::{SpecCourses, SpecJoin, TaskSpec};
use std::collections::{HashMap, HashSet};

/// How far two units may reach into each other, mm, before they overlap, half of it each: the
/// specs' rounding and more.
const OVERLAP_TOL_MM: f64 = 0.05;

/// Checks `building` against its walls' specs (`specs[k]` is the spec of `building.walls[k]`,
/// `None` when the wall has none).
pub fn verify_building(building: &Building, specs: &[Option<TaskSpec>]) -> Report {
    let mut r = Report::default();
    let laid: Vec<&TaskSpec> = specs.iter().flatten().collect();
    let index: HashMap<&str, usize> = laid
        .iter()
        .enumerate()
        .map(|(k, s)| (s.wall.id.as_str(), k))
        .collect();
    for (wall, spec) in building.walls.iter().zip(specs) {
        match spec {
            Some(s) if s.wall.id != wall.id => r.fail(
                Code::E0640,
                format_args!("wall {}'s spec is the spec of wall {}", wall.id, s.wall.id),
            ),
            None if wall.spec.is_some() => {
                r.fail(Code::E0640, format_args!("wall {}'s spec is missing", wall.id))
            }
            _ => {}
        }
    }
    collisions(&laid, &mut r);
    junctions(building, &laid, &index, &mut r);
    takers_have_the_courses(&laid, &index, &mut r);
    across(building, &laid, &mut r);
    sequence(building, &laid, &index, &mut r);
    r.finish()
}

fn boxes(spec: &TaskSpec) -> Vec<WorldBox> {
    spec.units.iter().map(WorldBox::of_spec_unit).collect()
}

/// No two units of different walls share volume: the walls whose bounds meet are compared, only
/// their units within where the bounds meet.
fn collisions(specs: &[&TaskSpec], r: &mut Report) {
    let all: Vec<Vec<WorldBox>> = specs.iter().map(|s| boxes(s)).collect();
    let cuts: Vec<Vec<Vec<Cut>>> = specs
        .iter()
        .map(|s| {
            s.units
                .iter()
                .map(|u| u.cut_planes.iter().map(Cut::of_spec).collect())
                .collect()
        })
        .collect();
    // Each unit's world bounds once: the sweeps below compare them many times.
    let unit_bounds: Vec<Vec<[f64; 6]>> = all
        .iter()
        .map(|b| b.iter().map(WorldBox::bounds).collect())
        .collect();
    let bounds: Vec<[f64; 6]> = unit_bounds.iter().map(|b| union(b.iter().copied())).collect();
    // Sweep on x: walls sorted by their bounds' start.
    let mut order: Vec<usize> = (0..specs.len()).filter(|&k| !all[k].is_empty()).collect();
    order.sort_by(|&a, &b| bounds[a][0].total_cmp(&bounds[b][0]));
    for (n, &a) in order.iter().enumerate() {
        for &b in &order[n + 1..] {
            if bounds[b][0] > bounds[a][3] {
                break;
            }
            let Some(common) = meet(bounds[a], bounds[b]) else {
                continue;
            };
            let near = |k: usize| -> Vec<usize> {
                (0..all[k].len())
                    .filter(|&i| meet(unit_bounds[k][i], common).is_some())
                    .collect()
            };
            let (in_a, mut in_b) = (near(a), near(b));
            in_b.sort_by(|&i, &j| unit_bounds[b][i][0].total_cmp(&unit_bounds[b][j][0]));
            for &i in &in_a {
                let bi = unit_bounds[a][i];
                for &j in &in_b {
                    if unit_bounds[b][j][0] > bi[3] {
                        break;
                    }
                    if all[a][i].intersects_cut(&cuts[a][i], &all[b][j], &cuts[b][j], 2.0 * OVERLAP_TOL_MM) {
                        r.fail(
                            Code::E0641,
                            format_args!(
                                "unit {} of wall {} and unit {} of wall {} overlap",
                                specs[a].units[i].id,
                                specs[a].wall.id,
                                specs[b].units[j].id,
                                specs[b].wall.id
                            ),
                        );
                    }
                }
            }
        }
    }
}

fn union(mut boxes: impl Iterator<Item = [f64; 6]>) -> [f64; 6] {
    let first = boxes.next().unwrap_or([0.0; 6]);
    boxes.fold(first, |acc, b| {
        [
            acc[0].min(b[0]),
            acc[1].min(b[1]),
            acc[2].min(b[2]),
            acc[3].max(b[3]),
            acc[4].max(b[4]),
            acc[5].max(b[5]),
        ]
    })
}

/// Where two bounds overlap, if they do.
fn meet(a: [f64; 6], b: [f64; 6]) -> Option<[f64; 6]> {
    let m = [
        a[0].max(b[0]),
        a[1].max(b[1]),
        a[2].max(b[2]),
        a[3].min(b[3]),
        a[4].min(b[4]),
        a[5].min(b[5]),
    ];
    (m[0] < m[3] && m[1] < m[4] && m[2] < m[5]).then_some(m)
}

/// Every junction laid as declared.
fn junctions(building: &Building, specs: &[&TaskSpec], index: &HashMap<&str, usize>, r: &mut Report) {
    for j in &building.junctions {
        let [a, b] = [&j.walls[0], &j.walls[1]];
        let (Some(&sa), Some(&sb)) = (index.get(a.as_str()), index.get(b.as_str())) else {
            // A wall with no spec (unmatched or stopped by errors) has nothing to check.
            continue;
        };
        let takes = |from: usize, by: &str| -> Vec<SpecCourses> {
            specs[from]
                .wall
                .joins
                .iter()
                .filter(|x| x.with == by)
                .map(|x| x.courses)
                .collect()
        };
        let tied = |from: usize, to: &str| specs[from].wall.ties.iter().any(|t| t.with == to);
        let (in_a, in_b) = (takes(sa, b), takes(sb, a));
        let bond = [Bond::Bonded, Bond::Butt]
            .into_iter()
            .find(|b| b.name() == j.bond);
        let problem = match bond {
            Some(Bond::Bonded) => {
                // Each takes from the other in the courses the other leaves: one the even
                // courses, the other the odd ones.
                let only = |x: &[SpecCourses], c: SpecCourses| !x.is_empty() && x.iter().all(|&y| y == c);
                let in_turns = (only(&in_a, SpecCourses::Even) && only(&in_b, SpecCourses::Odd))
                    || (only(&in_a, SpecCourses::Odd) && only(&in_b, SpecCourses::Even));
                (!in_turns).then_some("the walls do not take the shared square in turns")
            }
            Some(Bond::Butt) => {
                let stops = if j.first == *a { sb } else { sa };
                let other = if j.first == *a { a } else { b };
                let bonded = in_a.iter().chain(&in_b).any(|c| *c != SpecCourses::All);
                let crossing = j.kind == "cross";
                if bonded {
                    Some("one wall is bonded into the other")
                } else if !crossing && !tied(stops, other) {
                    Some("the wall that stops against the other has no ties to it")
                } else {
                    None
                }
            }
            None => Some("its bond is neither `bonded` nor `butt`"),
        };
        if let Some(problem) = problem {
            r.fail(
                Code::E0642,
                format_args!("the {} {} of walls {a} and {b}: {problem}", j.bond, j.kind),
            );
        }
    }
}

/// A wall leaves a stretch of a course to another wall only where that wall has the course: a
/// gable bonded to a lower eaves wall lays its corner itself over the eaves.
fn takers_have_the_courses(specs: &[&TaskSpec], index: &HashMap<&str, usize>, r: &mut Report) {
    for spec in specs {
        for join in &spec.wall.joins {
            let Some(&other) = index.get(join.with.as_str()) else {
                continue;
            };
            let theirs = specs[other].courses.len() as u32;
            if let Some(course) = spec
                .courses
                .iter()
                .find(|c| c.index >= theirs && join.holds(c.index))
            {
                r.fail(
                    Code::E0642,
                    format_args!(
                        "wall {} leaves x = {} .. {} m of its course {} to wall {}, which has {} courses: nothing is laid there",
                        spec.wall.id, join.x_min, join.x_max, course.index, join.with, theirs
                    ),
                );
            }
        }
    }
}

impl JoinedUnits {
    /// From a wall's task spec.
    pub fn of_spec(spec: &TaskSpec) -> JoinedUnits {
        let mm = |m: f64| m * 1000.0;
        JoinedUnits::near(
            spec.wall.id.clone(),
            spec.wall.joins.iter().map(SpecJoin::stop).collect(),
            spec.asmrep.block.length,
            spec.asmrep.layout.gauge.bed_joint_range.max,
            spec.units
                .iter()
                .map(|u| (u.course, [mm(u.local.x_min), mm(u.local.x_max)], u)),
            |u| (u.id.clone(), WorldBox::of_spec_unit(u)),
        )
    }
}

/// `carried_across` is what the specs' units say.
fn across(building: &Building, specs: &[&TaskSpec], r: &mut Report) {
    let joined: Vec<JoinedUnits> = specs.iter().map(|s| JoinedUnits::of_spec(s)).collect();
    let found = carried_across(&joined.iter().collect::<Vec<_>>());
    let declared: HashSet<_> = building.carried_across.iter().collect();
    let measured: HashSet<_> = found.iter().collect();
    for missing in measured.difference(&declared) {
        r.fail(
            Code::E0643,
            format_args!(
                "unit {} rests on {} but carried_across does not say so",
                missing.unit,
                missing.on.join(", ")
            ),
        );
    }
    for extra in declared.difference(&measured) {
        r.fail(
            Code::E0643,
            format_args!(
                "carried_across says unit {} rests on {}, which is not what is under it",
                extra.unit,
                extra.on.join(", ")
            ),
        );
    }
}

/// The order lays each course of each wall once, after the course below it and after the
/// courses of other walls that carry its units.
fn sequence(building: &Building, specs: &[&TaskSpec], index: &HashMap<&str, usize>, r: &mut Report) {
    let mut at: HashMap<(&str, u32), usize> = HashMap::new();
    for (k, step) in building.sequence.iter().enumerate() {
        let known = index
            .get(step.wall.as_str())
            .is_some_and(|&s| (step.course as usize) < specs[s].courses.len());
        if !known {
            r.fail(
                Code::E0644,
                format_args!(
                    "the sequence lays course {} of wall {}, which has no such course",
                    step.course, step.wall
                ),
            );
        } else if at.insert((step.wall.as_str(), step.course), k).is_some() {
            r.fail(
                Code::E0644,
                format_args!(
                    "the sequence lays course {} of wall {} twice",
                    step.course, step.wall
                ),
            );
        }
    }
    for spec in specs {
        for c in 0..spec.courses.len() as u32 {
            let Some(&k) = at.get(&(spec.wall.id.as_str(), c)) else {
                r.fail(
                    Code::E0644,
                    format_args!("the sequence never lays course {c} of wall {}", spec.wall.id),
                );
                continue;
            };
            if c > 0
                && at
                    .get(&(spec.wall.id.as_str(), c - 1))
                    .is_some_and(|&below| below > k)
            {
                r.fail(
                    Code::E0644,
                    format_args!(
                        "the sequence lays course {c} of wall {} before the course under it",
                        spec.wall.id
                    ),
                );
            }
        }
    }
    let step_of = |name: &str| -> Option<usize> {
        let (wall, unit) = name.rsplit_once('/')?;
        let course: u32 = unit.strip_prefix('c')?.split('u').next()?.parse().ok()?;
        at.get(&(wall, course)).copied()
    };
    for a in &building.carried_across {
        for carrier in &a.on {
            if let (Some(u), Some(c)) = (step_of(&a.unit), step_of(carrier)) {
                if c > u {
                    r.fail(
                        Code::E0644,
                        format_args!(
                            "the sequence lays {} before {}, which carries it",
                            a.unit, carrier
                        ),
                    );
                }
            }
        }
    }
}
