//! The wall graph of a model: where its walls meet (corners, tees, crossings, walls in line)
//! and which wall ends meet nothing, found from geometry alone.
//!
//! Two walls meet when their footprints (rectangles in plan, world x/y) touch or overlap within
//! the tolerance and their height ranges (world z, base to top) overlap by more than it, so
//! walls of different storeys, one standing on the other, never meet. Where along each wall the
//! other one is comes from the other's footprint clipped to this wall's band (its thickness,
//! along its whole axis line): a band piece that reaches the wall's start or end is a junction
//! at that end, one in between is a junction on its path. Where the model declares its
//! junctions (`IfcRelConnectsPathElements`), [`WallGraph::with_connections`] checks the graph
//! against them.
//!
//! Candidate pairs come from a uniform grid over the plan (each wall in the cells along it, in
//! pieces at most a cell long), so a model of n walls costs about n cells and pairs, not n².

use crate::codes::Code;
use crate::compile::clip::cut_polygon;
use crate::diagnostic::Diagnostic;
use crate::elem::{ClipPlane, Connection, ConnectionEnd, ElemRep};
use serde::Serialize;
use std::collections::{BTreeMap, HashMap};
use std::fmt::Write as _;

/// How far apart (mm) two wall faces may be and still meet, by default.
pub const DEFAULT_TOLERANCE_MM: f64 = 10.0;
/// A junction within this many degrees of 90° is square.
const SQUARE_TOLERANCE_DEG: f64 = 0.5;
/// Walls whose axes are within this many degrees of each other are parallel.
const PARALLEL_TOLERANCE_DEG: f64 = 0.5;

/// The walls of one model and where they meet. Lengths are rounded to 0.001 mm and angles to
/// 0.001°, so the same model written in another unit gives the same graph.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct WallGraph {
    pub tolerance_mm: f64,
    /// By the indices of their walls.
    pub junctions: Vec<Junction>,
    /// Wall ends that meet nothing, by wall and then start before end.
    pub free_ends: Vec<FreeEnd>,
    /// W1001 for each junction that is not square (inline walls excepted).
    pub diagnostics: Vec<Diagnostic>,
}

#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Junction {
    pub kind: JunctionKind,
    /// The two walls, the lower index first.
    pub walls: [Meet; 2],
    /// The angle between the two walls' axes as lines, 0–90° (90 is square, 0 in line): the
    /// corner of a pentagon is 72° here, whichever way round its walls run.
    pub angle_deg: f64,
    /// Within 0.5° of 90°.
    pub square: bool,
    /// World mm, at the base of the higher wall: where the walls' centre lines cross, or for
    /// walls in line the middle of the gap between their ends.
    pub point: [f64; 3],
    /// The model declares it (`IfcRelConnectsPathElements`); written only then.
    #[serde(default, skip_serializing_if = "std::ops::Not::not")]
    pub declared: bool,
}

#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum JunctionKind {
    /// An L: both walls end there.
    Corner,
    /// One wall ends on the other's side.
    Tee,
    /// Both walls pass through.
    Cross,
    /// Two parallel walls in line, end to end (angle 0).
    Inline,
}

impl JunctionKind {
    /// As the graph's JSON, its table and `building.json` write it.
    pub fn name(self) -> &'static str {
        match self {
            JunctionKind::Corner => "corner",
            JunctionKind::Tee => "tee",
            JunctionKind::Cross => "cross",
            JunctionKind::Inline => "inline",
        }
    }
}

/// One wall at a junction.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Meet {
    /// Its index in the walls the graph was made of.
    pub wall: usize,
    pub id: String,
    pub at: At,
    /// Which face the other wall is on.
    pub side: Side,
}

/// Where along a wall.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum At {
    /// Its local x = 0.
    Start,
    /// Its local x = length.
    End,
    /// Between its ends: where the other wall's centre line crosses its own, local x in mm.
    Path { x: f64 },
}

/// The face of a wall, looking along its x from its start (its y = z × x points left).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Side {
    /// The y = thickness face.
    Left,
    /// The y = 0 face.
    Right,
    /// Both: the other wall passes through this one.
    Both,
    /// Neither: the other wall is in line with this one.
    Neither,
}

/// A wall end that meets no other wall.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FreeEnd {
    pub wall: usize,
    pub id: String,
    /// `Start` or `End`.
    pub at: At,
    /// The end of its centre line at its base, world mm.
    pub point: [f64; 3],
}

/// A wall in plan: its frame's x and y directions projected on the world x/y plane.
#[derive(Clone, Copy)]
struct Footprint {
    origin: [f64; 2],
    u: [f64; 2],
    v: [f64; 2],
    length: f64,
    thickness: f64,
    base: f64,
    top: f64,
}

impl Footprint {
    /// `None` for a wall whose axis is vertical: it has no plan to meet others in.
    fn of(rep: &ElemRep) -> Option<Footprint> {
        let wall = &rep.wall;
        let u = unit([wall.x_axis[0], wall.x_axis[1]])?;
        let v = unit([wall.y_axis[0], wall.y_axis[1]])?;
        let rise = wall.z_axis[2] * wall.height;
        Some(Footprint {
            origin: [wall.origin[0], wall.origin[1]],
            u,
            v,
            length: wall.length,
            thickness: wall.thickness,
            base: wall.origin[2].min(wall.origin[2] + rise),
            top: wall.origin[2].max(wall.origin[2] + rise),
        })
    }

    fn corners(&self) -> [[f64; 2]; 4] {
        let along = scale(self.u, self.length);
        let across = scale(self.v, self.thickness);
        let o = self.origin;
        [o, add(o, along), add(add(o, along), across), add(o, across)]
    }

    /// World x/y of local x on the centre line.
    fn centre(&self, x: f64) -> [f64; 2] {
        add(
            add(self.origin, scale(self.v, self.thickness / 2.0)),
            scale(self.u, x),
        )
    }

    fn local(&self, p: [f64; 2]) -> [f64; 2] {
        let d = sub(p, self.origin);
        [dot(d, self.u), dot(d, self.v)]
    }

    /// min x, min y, max x, max y.
    fn bounds(&self) -> [f64; 4] {
        let corners = self.corners();
        let xs = corners.map(|c| c[0]);
        let ys = corners.map(|c| c[1]);
        [min(&xs), min(&ys), max(&xs), max(&ys)]
    }
}

impl WallGraph {
    /// The junctions and free ends of `walls`, faces within `tolerance_mm` meeting.
    pub fn of(walls: &[ElemRep], tolerance_mm: f64) -> WallGraph {
        let footprints: Vec<Option<Footprint>> = walls.iter().map(Footprint::of).collect();
        let (pairs, _) = candidate_pairs(&footprints, tolerance_mm);
        let mut junctions = Vec::new();
        for (i, j) in pairs {
            let (Some(a), Some(b)) = (&footprints[i], &footprints[j]) else {
                continue;
            };
            if let Some(junction) = junction(walls, (i, a), (j, b), tolerance_mm) {
                junctions.push(junction);
            }
        }
        let free_ends = free_ends(walls, &footprints, &junctions);
        let diagnostics = junctions.iter().filter_map(not_square).collect();
        WallGraph {
            tolerance_mm,
            junctions,
            free_ends,
            diagnostics,
        }
    }

    /// The graph of `walls` checked against the junctions the model declares (`connections`,
    /// from `IfcRelConnectsPathElements`): a junction the model declares is marked so; one
    /// whose ends the model gives otherwise than the geometry is laid as the geometry has it,
    /// with W1003. A declared one the geometry does not find within the tolerance is laid as
    /// declared, the gap closed, when the walls' faces are less than the thicker wall's
    /// thickness apart (authoring tools connect walls whose bodies stop short), with W1005;
    /// farther apart it is not laid, with W1004.
    pub fn with_connections(mut self, walls: &[ElemRep], connections: &[Connection]) -> WallGraph {
        let mut added = false;
        // Each junction by its pair of wall ids, lower first: one lookup a connection, not a
        // scan of every junction (a model may declare all of its thousands).
        let key = |x: &str, y: &str| {
            if x <= y {
                (x.to_string(), y.to_string())
            } else {
                (y.to_string(), x.to_string())
            }
        };
        let mut by_pair: HashMap<(String, String), usize> = self
            .junctions
            .iter()
            .enumerate()
            .map(|(k, j)| (key(&j.walls[0].id, &j.walls[1].id), k))
            .collect();
        let wall_index: HashMap<&str, usize> = walls
            .iter()
            .enumerate()
            .map(|(k, w)| (w.wall.id.as_str(), k))
            .collect();
        for c in connections {
            let pair = key(&c.relating, &c.related);
            let k = match by_pair.get(&pair) {
                Some(&k) => k,
                None => match self.declared_apart(walls, &wall_index, c) {
                    Some(junction) => {
                        self.diagnostics.push(Diagnostic::warning(
                            Code::W1005,
                            None,
                            format!(
                                "the model connects walls {} and {}, which do not meet within {} mm: laid as the model declares, the gap closed",
                                c.relating, c.related, self.tolerance_mm
                            ),
                        ));
                        self.diagnostics.extend(not_square(&junction));
                        self.junctions.push(junction);
                        added = true;
                        by_pair.insert(pair, self.junctions.len() - 1);
                        self.junctions.len() - 1
                    }
                    None => {
                        self.diagnostics.push(
                            Diagnostic::warning(
                                Code::W1004,
                                None,
                                format!(
                                    "the model connects walls {} and {}, but they are farther apart than a wall is thick: no junction is laid there",
                                    c.relating, c.related
                                ),
                            )
                            .with_hint("move the walls to touch, or give a larger --junction-tolerance"),
                        );
                        continue;
                    }
                },
            };
            let junction = &mut self.junctions[k];
            junction.declared = true;
            for (id, end) in [(&c.relating, c.relating_end), (&c.related, c.related_end)] {
                let meet = junction
                    .walls
                    .iter()
                    .find(|m| &m.id == id)
                    .expect("the pair's wall");
                let agrees = matches!(
                    (end, meet.at),
                    (ConnectionEnd::NotDefined, _)
                        | (ConnectionEnd::AtStart, At::Start)
                        | (ConnectionEnd::AtEnd, At::End)
                        | (ConnectionEnd::AtPath, At::Path { .. })
                );
                if !agrees {
                    self.diagnostics.push(Diagnostic::warning(
                        Code::W1003,
                        None,
                        format!(
                            "the model connects wall {id} to {} {}, but its geometry meets it at {}: laid as the geometry has it",
                            if id == &c.relating { &c.related } else { &c.relating },
                            end_text(end),
                            at_text(meet.at)
                        ),
                    ));
                }
            }
        }
        if added {
            // In the order `of` gives, by the walls' indices; the ends they hold are no longer free.
            self.junctions.sort_by_key(|j| (j.walls[0].wall, j.walls[1].wall));
            let footprints: Vec<Option<Footprint>> = walls.iter().map(Footprint::of).collect();
            self.free_ends = free_ends(walls, &footprints, &self.junctions);
        }
        self
    }

    /// The junction the connection `c` declares between walls that do not meet within the
    /// tolerance, found again with the thicker wall's thickness as the tolerance.
    fn declared_apart(
        &self,
        walls: &[ElemRep],
        index: &HashMap<&str, usize>,
        c: &Connection,
    ) -> Option<Junction> {
        let (i, j) = (*index.get(c.relating.as_str())?, *index.get(c.related.as_str())?);
        let (i, j) = (i.min(j), i.max(j));
        let (a, b) = (Footprint::of(&walls[i])?, Footprint::of(&walls[j])?);
        let reach = a.thickness.max(b.thickness).max(self.tolerance_mm);
        let mut found = junction(walls, (i, &a), (j, &b), reach)?;
        found.declared = true;
        Some(found)
    }

    /// What `asmc elem --junctions` prints.
    pub fn to_json(&self) -> String {
        let mut text = serde_json::to_string_pretty(self).expect("a wall graph serializes");
        text.push('\n');
        text
    }

    /// A summary to read.
    pub fn to_table(&self) -> String {
        let mut out = format!(
            "{} junction(s), {} free end(s), faces within {} mm meet\n",
            self.junctions.len(),
            self.free_ends.len(),
            self.tolerance_mm
        );
        for j in &self.junctions {
            let square = if j.square { "square" } else { "not square" };
            let _ = writeln!(
                out,
                "\n{:<7} {}°  {square}  at {}",
                j.kind.name(),
                j.angle_deg,
                point_text(j.point)
            );
            for meet in &j.walls {
                let side = serde_json::to_value(meet.side).expect("a side serializes");
                let _ = writeln!(
                    out,
                    "  #{:<4} {:<24} {:<14} {} side",
                    meet.wall,
                    meet.id,
                    at_text(meet.at),
                    side.as_str().unwrap_or_default()
                );
            }
        }
        if !self.free_ends.is_empty() {
            out.push_str("\nfree ends\n");
            for end in &self.free_ends {
                let _ = writeln!(
                    out,
                    "  #{:<4} {:<24} {:<14} at {}",
                    end.wall,
                    end.id,
                    at_text(end.at),
                    point_text(end.point)
                );
            }
        }
        for d in &self.diagnostics {
            let _ = writeln!(out, "\nwarning[{}]: {}", d.code, d.message);
        }
        out
    }
}

fn end_text(end: ConnectionEnd) -> &'static str {
    match end {
        ConnectionEnd::AtStart => "at its start",
        ConnectionEnd::AtEnd => "at its end",
        ConnectionEnd::AtPath => "along its path",
        ConnectionEnd::NotDefined => "somewhere",
    }
}

fn at_text(at: At) -> String {
    match at {
        At::Start => "start".to_string(),
        At::End => "end".to_string(),
        At::Path { x } => format!("path x={x}"),
    }
}

fn point_text(p: [f64; 3]) -> String {
    format!("({}, {}, {})", p[0], p[1], p[2])
}

/// The stretch of wall `a`'s local x (mm) that wall `b`'s band, its footprint drawn out along
/// its axis without end, covers within a's thickness: where `b` stands across `a`, whichever
/// of b's faces reaches further. `None` for parallel walls or a wall with a vertical axis.
pub fn band_across(a: &ElemRep, b: &ElemRep) -> Option<[f64; 2]> {
    let (fa, fb) = (Footprint::of(a)?, Footprint::of(b)?);
    if cross(fa.u, fb.u).abs() < (PARALLEL_TOLERANCE_DEG.to_radians()).sin() {
        return None;
    }
    // Far enough to cross any building's walls, near enough to keep micrometres in f64.
    let far = 1e7 + fa.length + fb.length;
    let drawn = Footprint {
        origin: sub(fb.origin, scale(fb.u, far)),
        length: fb.length + 2.0 * far,
        ..fb
    };
    let in_band = clip_to_band(&drawn.corners().map(|c| fa.local(c)), 0.0, fa.thickness);
    let xs: Vec<f64> = in_band.iter().map(|c| c[0]).collect();
    (!xs.is_empty()).then(|| [min(&xs), max(&xs)])
}

/// Wall `b`'s two faces as vertical planes in wall `a`'s frame (mm), the one crossing a's centre
/// line nearer a's start first, each normal pointing along a's axis (towards its end): what a
/// wall meeting `b` at an angle other than 90° is cut to. `None` as for [`band_across`].
pub fn faces_across(a: &ElemRep, b: &ElemRep) -> Option<[ClipPlane; 2]> {
    let (fa, fb) = (Footprint::of(a)?, Footprint::of(b)?);
    let d = [dot(fb.u, fa.u), dot(fb.u, fa.v)];
    if d[1].abs() < (PARALLEL_TOLERANCE_DEG.to_radians()).sin() {
        return None;
    }
    let sign = if d[1] > 0.0 { 1.0 } else { -1.0 };
    let normal = [sign * d[1], -sign * d[0], 0.0];
    let face = |offset: f64| {
        let p = fa.local(add(fb.origin, scale(fb.v, offset)));
        // Where the face crosses a's centre line.
        let x = p[0] + (fa.thickness / 2.0 - p[1]) * d[0] / d[1];
        (
            x,
            ClipPlane {
                point: [p[0], p[1], 0.0],
                normal,
            },
        )
    };
    let (near, far) = (face(0.0), face(fb.thickness));
    Some(if near.0 <= far.0 {
        [near.1, far.1]
    } else {
        [far.1, near.1]
    })
}

/// The pairs of walls whose bounding boxes, grown by half the tolerance each, overlap (lower
/// index first, in order), and how many pairs sharing a grid cell were looked at to find them.
/// Cells are as large as the median wall's box (or larger, so that the plan has at most 4096
/// cells a side); a wall is entered in the cells of its pieces, each at most a cell long, so a
/// long wall at an angle covers a strip of cells, not its whole bounding box.
fn candidate_pairs(footprints: &[Option<Footprint>], tolerance: f64) -> (Vec<(usize, usize)>, usize) {
    let grow = |[x0, y0, x1, y1]: [f64; 4]| {
        let g = tolerance / 2.0;
        [x0 - g, y0 - g, x1 + g, y1 + g]
    };
    let boxes: Vec<Option<[f64; 4]>> = footprints
        .iter()
        .map(|f| f.as_ref().map(|f| grow(f.bounds())))
        .collect();
    let present: Vec<[f64; 4]> = boxes.iter().flatten().copied().collect();
    if present.len() < 2 {
        return (Vec::new(), 0);
    }
    let left = min(&present.iter().map(|b| b[0]).collect::<Vec<_>>());
    let bottom = min(&present.iter().map(|b| b[1]).collect::<Vec<_>>());
    let span = max(&present
        .iter()
        .map(|b| (b[2] - left).max(b[3] - bottom))
        .collect::<Vec<_>>());
    let mut extents: Vec<f64> = present.iter().map(|b| (b[2] - b[0]).max(b[3] - b[1])).collect();
    extents.sort_by(f64::total_cmp);
    let cell = extents[extents.len() / 2].max(span / 4096.0).max(1.0);
    let index = |value: f64, from: f64| ((value - from) / cell).floor() as i64;
    let mut cells: BTreeMap<(i64, i64), Vec<usize>> = BTreeMap::new();
    for (wall, footprint) in footprints.iter().enumerate() {
        let Some(f) = footprint else { continue };
        let pieces = (f.length / cell).ceil().max(1.0) as usize;
        let mut covered = Vec::new();
        for k in 0..pieces {
            let piece = Footprint {
                origin: add(f.origin, scale(f.u, f.length * k as f64 / pieces as f64)),
                length: f.length / pieces as f64,
                ..*f
            };
            let b = grow(piece.bounds());
            for cx in index(b[0], left)..=index(b[2], left) {
                for cy in index(b[1], bottom)..=index(b[3], bottom) {
                    covered.push((cx, cy));
                }
            }
        }
        covered.sort_unstable();
        covered.dedup();
        for c in covered {
            cells.entry(c).or_default().push(wall);
        }
    }
    let mut pairs = Vec::new();
    let mut examined = 0;
    for walls in cells.values() {
        for (k, &i) in walls.iter().enumerate() {
            for &j in &walls[k + 1..] {
                examined += 1;
                let (a, b) = (boxes[i].expect("in a cell"), boxes[j].expect("in a cell"));
                if a[0] <= b[2] && b[0] <= a[2] && a[1] <= b[3] && b[1] <= a[3] {
                    pairs.push((i.min(j), i.max(j)));
                }
            }
        }
    }
    // Walls sharing several cells are found in each.
    pairs.sort_unstable();
    pairs.dedup();
    (pairs, examined)
}

/// Where walls `a` and `b` meet, if they do.
fn junction(
    walls: &[ElemRep],
    (i, a): (usize, &Footprint),
    (j, b): (usize, &Footprint),
    tolerance: f64,
) -> Option<Junction> {
    let overlap_z = a.top.min(b.top) - a.base.max(b.base);
    if overlap_z <= tolerance || separated(a, b, tolerance) {
        return None;
    }
    let sin = cross(a.u, b.u);
    let angle = sin.abs().atan2(dot(a.u, b.u).abs()).to_degrees();
    let z = a.base.max(b.base);
    let meet = |wall: usize, at: At, side: Side| Meet {
        wall,
        id: walls[wall].wall.id.clone(),
        at,
        side,
    };
    if angle < PARALLEL_TOLERANCE_DEG {
        // Parallel walls meet only end to end, in line; side by side (touching along their
        // length) or lying over each other they are not a junction.
        let at_a = inline_end(a, b, tolerance)?;
        let at_b = inline_end(b, a, tolerance)?;
        let end_point = |f: &Footprint, at: At| f.centre(if at == At::Start { 0.0 } else { f.length });
        let [x, y] = scale(add(end_point(a, at_a), end_point(b, at_b)), 0.5);
        return Some(Junction {
            kind: JunctionKind::Inline,
            walls: [meet(i, at_a, Side::Neither), meet(j, at_b, Side::Neither)],
            angle_deg: round(angle),
            square: false,
            point: [round(x), round(y), round(z)],
            declared: false,
        });
    }
    // The centre lines cross at a's local x `s` and b's local x `t`.
    let d = sub(b.centre(0.0), a.centre(0.0));
    let s = cross(d, b.u) / sin;
    let t = cross(d, a.u) / sin;
    let (at_a, side_a) = meet_along(a, b, s, tolerance)?;
    let (at_b, side_b) = meet_along(b, a, t, tolerance)?;
    let ends = [at_a, at_b]
        .iter()
        .filter(|at| !matches!(at, At::Path { .. }))
        .count();
    let kind = [JunctionKind::Cross, JunctionKind::Tee, JunctionKind::Corner][ends];
    let [x, y] = a.centre(s);
    Some(Junction {
        kind,
        walls: [meet(i, at_a, side_a), meet(j, at_b, side_b)],
        angle_deg: round(angle),
        square: (angle - 90.0).abs() <= SQUARE_TOLERANCE_DEG,
        point: [round(x), round(y), round(z)],
        declared: false,
    })
}

/// W1001 for a junction not at 90° (walls in line are not a junction to bond).
fn not_square(j: &Junction) -> Option<Diagnostic> {
    (!j.square && j.kind != JunctionKind::Inline).then(|| {
        Diagnostic::warning(
            Code::W1001,
            None,
            format!(
                "walls {} and {} meet at {}°, not 90°: the junction will be laid as a butt joint",
                j.walls[0].id, j.walls[1].id, j.angle_deg
            ),
        )
        .with_hint("a bonded corner or tee needs walls at right angles; a butt joint needs ties across it")
    })
}

/// Whether a line separates the two footprints by more than `tolerance` (the separating axis
/// test: for rectangles, one of their four edge directions does if any line does).
fn separated(a: &Footprint, b: &Footprint, tolerance: f64) -> bool {
    let (ca, cb) = (a.corners(), b.corners());
    [a.u, a.v, b.u, b.v].into_iter().any(|axis| {
        let pa = ca.map(|c| dot(c, axis));
        let pb = cb.map(|c| dot(c, axis));
        min(&pa) - max(&pb) > tolerance || min(&pb) - max(&pa) > tolerance
    })
}

/// Which end of `a` the parallel wall `other` continues in line from, if it does: their bands
/// overlap across, and along they overlap by no more than the tolerance.
fn inline_end(a: &Footprint, other: &Footprint, tolerance: f64) -> Option<At> {
    let corners = other.corners().map(|c| a.local(c));
    let xs = corners.map(|c| c[0]);
    let ys = corners.map(|c| c[1]);
    let across = max(&ys).min(a.thickness) - min(&ys).max(0.0);
    let along = max(&xs).min(a.length) - min(&xs).max(0.0);
    if across <= tolerance || along > tolerance {
        return None;
    }
    Some(if min(&xs) >= a.length / 2.0 {
        At::End
    } else {
        At::Start
    })
}

/// Where along `a` the non-parallel wall `other` meets it, and on which face; `s` is where
/// their centre lines cross, a's local x.
fn meet_along(a: &Footprint, other: &Footprint, s: f64, tolerance: f64) -> Option<(At, Side)> {
    let corners = other.corners().map(|c| a.local(c));
    let in_band = clip_to_band(&corners, -tolerance, a.thickness + tolerance);
    if in_band.is_empty() {
        return None;
    }
    let xs: Vec<f64> = in_band.iter().map(|c| c[0]).collect();
    let (x0, x1) = (min(&xs), max(&xs));
    if x1 < -tolerance || x0 > a.length + tolerance {
        return None;
    }
    let reaches_start = x0 <= tolerance;
    let reaches_end = x1 >= a.length - tolerance;
    let at = match (reaches_start, reaches_end) {
        // A wall shorter than the other's width: the end nearer the crossing.
        (true, true) if s < a.length / 2.0 => At::Start,
        (true, true) => At::End,
        (true, false) => At::Start,
        (false, true) => At::End,
        (false, false) => At::Path {
            x: round(s.clamp(0.0, a.length)),
        },
    };
    let ys = corners.map(|c| c[1]);
    let side = match (max(&ys) > a.thickness + tolerance, min(&ys) < -tolerance) {
        (true, true) => Side::Both,
        (true, false) => Side::Left,
        (false, true) => Side::Right,
        (false, false) => Side::Neither,
    };
    Some((at, side))
}

/// The convex polygon `corners` cut to `low <= y <= high` (Sutherland–Hodgman, two edges).
fn clip_to_band(corners: &[[f64; 2]], low: f64, high: f64) -> Vec<[f64; 2]> {
    let above = cut_polygon(corners, |p| low - p[1]);
    cut_polygon(&above, |p| p[1] - high)
}

/// Each wall end that no junction holds.
fn free_ends(walls: &[ElemRep], footprints: &[Option<Footprint>], junctions: &[Junction]) -> Vec<FreeEnd> {
    // Whether each wall's start and end are held: one pass, not one per end.
    let mut held = vec![[false; 2]; walls.len()];
    for meet in junctions.iter().flat_map(|j| &j.walls) {
        match meet.at {
            At::Start => held[meet.wall][0] = true,
            At::End => held[meet.wall][1] = true,
            At::Path { .. } => {}
        }
    }
    let mut ends = Vec::new();
    for (wall, (rep, footprint)) in walls.iter().zip(footprints).enumerate() {
        let Some(f) = footprint else { continue };
        for (end, (at, x)) in [(At::Start, 0.0), (At::End, f.length)].into_iter().enumerate() {
            if !held[wall][end] {
                let [px, py] = f.centre(x);
                ends.push(FreeEnd {
                    wall,
                    id: rep.wall.id.clone(),
                    at,
                    point: [round(px), round(py), round(f.base)],
                });
            }
        }
    }
    ends
}

/// To 0.001, and never -0.
fn round(value: f64) -> f64 {
    (value * 1000.0).round() / 1000.0 + 0.0
}

fn unit(v: [f64; 2]) -> Option<[f64; 2]> {
    let norm = v[0].hypot(v[1]);
    (norm > 1e-9).then(|| scale(v, 1.0 / norm))
}

fn add(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] + b[0], a[1] + b[1]]
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

fn scale(a: [f64; 2], k: f64) -> [f64; 2] {
    [a[0] * k, a[1] * k]
}

fn dot(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[0] + a[1] * b[1]
}

fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

fn min(values: &[f64]) -> f64 {
    values.iter().copied().fold(f64::INFINITY, f64::min)
}

fn max(values: &[f64]) -> f64 {
    values.iter().copied().fold(f64::NEG_INFINITY, f64::max)
}

#[cfg(test)]
mod tests;
