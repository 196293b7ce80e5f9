//! Walls that are not boxes: a clipped top (a gable, a sloped or stepped top) laid up to the
//! clip, and ends cut to the face of a wall met at an angle other than 90° (the building's plan
//! adds those as vertical clips).
//!
//! The wall's clips (the ElemRep's `clips`, planes in the wall frame) are applied to the units
//! laid as for the wall's box: a unit wholly beyond a clip is not laid (it would stand above the
//! wall's real top); a unit a clip crosses is cut to it (`rake = cut`: it keeps its box and
//! gains the planes, its cut a raking cut, [`Cut::Rake`]) or left out, its stretch of the course
//! reported as a `rake` gap (`rake = leave`). A raked piece that keeps less than `min_cut` on its
//! bed (its longer edge), or is a sliver (less than [`SLIVER`] of its face), is left out and reported too; a
//! lintel the slope crosses is cut, never left out for it (it carries what is over its
//! opening). Last, a unit that bears on less than half its bed now (what carried it was left
//! out or cut), or a lintel resting on nothing (its opening reaches through the slope) and
//! everything over it, is left out, course by course upwards.

use super::{fill_supports, Course, Cut, Gap, GapKind, Unit, UnitKind};
use crate::asmrep::{AsmRep, Rake};
use crate::elem::ifc::shape::polygon_area;
use crate::elem::ClipPlane;
use nalgebra::Point2;

/// mm: how far a unit may reach beyond a clip and still count as under it: below the spec's
/// micrometres, and far inside the 0.01 mm a cut unit is held to.
pub const CLIP_TOLERANCE: f64 = 1e-4;

/// A raked piece keeping less of its face than this share of its box's is a sliver.
pub const SLIVER: f64 = 0.1;

/// An elevation point (x, z), wall-local mm.
pub type Point = [f64; 2];

/// The part of the polygon `points` (x, z) where `beyond` ≤ 0, `beyond` affine (a plane seen
/// in an elevation): Sutherland–Hodgman against one edge.
pub fn cut_polygon(points: &[Point], beyond: impl Fn(Point) -> f64) -> Vec<Point> {
    let mut out = Vec::with_capacity(points.len() + 1);
    for (i, &p) in points.iter().enumerate() {
        let q = points[(i + 1) % points.len()];
        let (bp, bq) = (beyond(p), beyond(q));
        if bp <= 0.0 {
            out.push(p);
        }
        if (bp < 0.0 && bq > 0.0) || (bp > 0.0 && bq < 0.0) {
            let t = bp / (bp - bq);
            out.push([p[0] + t * (q[0] - p[0]), p[1] + t * (q[1] - p[1])]);
        }
    }
    // A corner on the plane, to rounding (a spec's planes are to the micrometre), comes out
    // twice.
    let same = |a: &Point, b: &Point| (a[0] - b[0]).abs() < 1e-3 && (a[1] - b[1]).abs() < 1e-3;
    out.dedup_by(|a, b| same(a, b));
    if out.len() > 1 && same(&out[0], &out[out.len() - 1]) {
        out.pop();
    }
    out
}

/// A polygon's area, mm²: the reader's shoelace.
pub fn area(points: &[Point]) -> f64 {
    let points: Vec<Point2<f64>> = points.iter().map(|p| Point2::new(p[0], p[1])).collect();
    polygon_area(&points)
}

/// `clip` seen in the elevation at `y` across the wall.
fn at_y(clip: &ClipPlane, y: f64) -> impl Fn(Point) -> f64 + '_ {
    move |p| clip.beyond([p[0], y, p[1]])
}

/// The rectangle `x` × `z` in the elevation at `y`, cut by every clip.
pub fn cut_rectangle(clips: &[&ClipPlane], x: [f64; 2], y: f64, z: [f64; 2]) -> Vec<Point> {
    let mut polygon = vec![[x[0], z[0]], [x[1], z[0]], [x[1], z[1]], [x[0], z[1]]];
    for clip in clips {
        polygon = cut_polygon(&polygon, at_y(clip, y));
    }
    polygon
}

/// The wall's elevation under its clips, at the face (y = 0 or the thickness) each clip leaves
/// the most of: the outline the drawing shows, whose highest point is the wall's apex.
pub fn outline(clips: &[ClipPlane], length: f64, thickness: f64, height: f64) -> Vec<Point> {
    let mut polygon = vec![[0.0, 0.0], [length, 0.0], [length, height], [0.0, height]];
    for clip in clips {
        let y = if clip.normal[1] > 0.0 { 0.0 } else { thickness };
        polygon = cut_polygon(&polygon, at_y(clip, y));
    }
    polygon
}

/// The highest point of the wall under its clips, mm: where its course grid stops.
pub fn apex(clips: &[ClipPlane], length: f64, thickness: f64, height: f64) -> f64 {
    outline(clips, length, thickness, height)
        .iter()
        .map(|p| p[1])
        .fold(0.0, f64::max)
}

/// How far the corners of `u`'s box lie beyond `clip`: the lowest and the highest.
pub fn reach(u_x: [f64; 2], u_y: [f64; 2], u_z: [f64; 2], clip: &ClipPlane) -> (f64, f64) {
    let mut range = (f64::MAX, f64::MIN);
    for i in 0..8 {
        let pick = |bit: usize, v: [f64; 2]| v[usize::from(i & bit != 0)];
        let b = clip.beyond([pick(1, u_x), pick(2, u_y), pick(4, u_z)]);
        range = (range.0.min(b), range.1.max(b));
    }
    range
}

/// What becomes of one unit under the clips.
enum Fate {
    Kept,
    /// Not laid: wholly beyond a clip, outside the wall.
    Beyond,
    /// Cut to these clips (indices into the wall's).
    Raked(Vec<u32>),
    /// Left out, its stretch reported.
    LeftOut,
}

/// The part of `x` that every clip keeps along the edges at height `z` on both faces `y`: of
/// a unit's bed (`z` its bottom) or top. Empty (`[x, x]`) where nothing is kept.
pub fn kept_x<'c>(
    x: [f64; 2],
    y: [f64; 2],
    z: f64,
    clips: impl IntoIterator<Item = &'c ClipPlane>,
) -> [f64; 2] {
    let (mut lo, mut hi) = (x[0], x[1]);
    for clip in clips {
        for y in y {
            // n_x (x − p_x) + rest ≤ 0 along the edge.
            let [nx, ny, nz] = clip.normal;
            let rest = ny * (y - clip.point[1]) + nz * (z - clip.point[2]);
            if nx.abs() < 1e-12 {
                if rest > CLIP_TOLERANCE {
                    return [x[0], x[0]];
                }
                continue;
            }
            let edge = clip.point[0] - rest / nx;
            if nx > 0.0 {
                hi = hi.min(edge);
            } else {
                lo = lo.max(edge);
            }
        }
    }
    if hi > lo {
        [lo, hi]
    } else {
        [lo, lo]
    }
}

/// How much of `u`'s bed, kept by `clips`, rests on the kept tops of `carriers` (along the
/// wall, each by the share of `u`'s width it is under), and the length of that bed: a unit
/// bears when the first is at least half the second.
pub fn bearing<'u>(
    u: &Unit,
    carriers: impl IntoIterator<Item = &'u Unit>,
    clips: &[ClipPlane],
) -> (f64, f64) {
    let common = |a: [f64; 2], b: [f64; 2]| (a[1].min(b[1]) - a[0].max(b[0])).max(0.0);
    let bed = kept_x(u.x, u.y, u.z[0], clips);
    let borne = carriers
        .into_iter()
        .map(|s| common(bed, kept_x(s.x, s.y, s.z[1], clips)) * common(u.y, s.y))
        .sum::<f64>()
        / (u.y[1] - u.y[0]);
    (borne, bed[1] - bed[0])
}

fn fate(u: &Unit, clips: &[ClipPlane], rules: &AsmRep) -> Fate {
    let mut crossing = Vec::new();
    for (i, clip) in clips.iter().enumerate() {
        let (low, high) = reach(u.x, u.y, u.z, clip);
        if low >= -CLIP_TOLERANCE {
            return Fate::Beyond;
        }
        if high > CLIP_TOLERANCE {
            crossing.push(i as u32);
        }
    }
    if crossing.is_empty() {
        return Fate::Kept;
    }
    if u.kind == UnitKind::Lintel {
        return Fate::Raked(crossing);
    }
    let planes: Vec<&ClipPlane> = crossing.iter().map(|&i| &clips[i as usize]).collect();
    // The bed's longer edge and the larger face: a piece cut to an angle across the wall (at a
    // junction not at 90°) tapers from one face to the other, to nothing on one at a sharp
    // angle, and is as long to handle and lay as its longer face (under a top clip both faces
    // keep the same).
    let face = (u.x[1] - u.x[0]) * (u.z[1] - u.z[0]);
    let kept_face =
        u.y.iter()
            .map(|&y| area(&cut_rectangle(&planes, u.x, y, u.z)))
            .fold(0.0, f64::max);
    let bed =
        u.y.map(|y| kept_x(u.x, [y, y], u.z[0], planes.iter().copied()))
            .map(|x| x[1] - x[0]);
    let short = bed[0].max(bed[1]) < rules.layout.edge.min_cut;
    if rules.layout.gauge.rake == Rake::Leave || short || kept_face < SLIVER * face {
        Fate::LeftOut
    } else {
        Fate::Raked(crossing)
    }
}

/// Lays the units of `courses` up to `clips` (see the module's doc): drops and cuts units,
/// renumbers each course's units, adds the `rake` gaps and each raked unit's planes
/// (`cut_planes`: indices into `clips`). Leaves the supports filled.
pub fn lay_to_clips(
    clips: &[ClipPlane],
    rules: &AsmRep,
    courses: &mut [Course],
    units: &mut Vec<Unit>,
    supports: &mut Vec<u32>,
    gaps: &mut Vec<Gap>,
    cut_planes: &mut Vec<u32>,
) {
    if clips.is_empty() {
        return;
    }
    let mut left_out = Vec::new();
    // The stretches of each course the clips took units out of.
    let mut removed: Vec<Vec<[f64; 2]>> = vec![Vec::new(); courses.len()];
    let mut keep = Vec::with_capacity(units.len());
    for u in units.iter_mut() {
        match fate(u, clips, rules) {
            Fate::Kept => keep.push(true),
            Fate::Beyond => {
                taken(courses, &mut removed, u);
                keep.push(false);
            }
            Fate::Raked(planes) => {
                let from = cut_planes.len() as u32;
                cut_planes.extend(planes);
                u.cut_planes = from..cut_planes.len() as u32;
                if u.kind != UnitKind::Lintel {
                    u.kind = UnitKind::Cut;
                    u.cut = Some(Cut::Rake);
                }
                keep.push(true);
            }
            Fate::LeftOut => {
                left_out.push((u.course, u.x));
                taken(courses, &mut removed, u);
                keep.push(false);
            }
        }
    }
    retain(courses, units, &keep);
    // What was taken out, or cut, may have carried units above it: those that bear on less
    // than half their bed now (a lintel carries what is over its opening) are left out in
    // turn. A unit the clips do not touch so is the compiler's to report (E0514), not theirs.
    // Over a lintel left out nothing is laid (its opening would carry it).
    let mut unlintelled: Vec<(u32, [f64; 2])> = Vec::new();
    loop {
        fill_supports(courses, units, supports);
        let bears = |u: &Unit| {
            let carriers = supports[u.supports.start as usize..u.supports.end as usize]
                .iter()
                .map(|&s| &units[s as usize]);
            let overlaps = |x: &[f64; 2]| x[0] < u.x[1] - super::EPS && u.x[0] < x[1] - super::EPS;
            if unlintelled.iter().any(|(c, x)| u.course > *c && overlaps(x)) {
                return false;
            }
            let on_lintel = carriers.clone().any(|s| s.kind == UnitKind::Lintel);
            let below_taken = u.course > 0 && removed[u.course as usize - 1].iter().any(overlaps);
            let touched =
                !u.cut_planes.is_empty() || below_taken || carriers.clone().any(|s| !s.cut_planes.is_empty());
            // A lintel bears at its ends, not over its opening: it needs something under it.
            if u.kind == UnitKind::Lintel {
                return !touched || u.course == 0 || !u.supports.is_empty();
            }
            let (borne, bed) = bearing(u, carriers, clips);
            !touched || u.course == 0 || on_lintel || borne >= bed / 2.0 - super::EPS
        };
        let keep: Vec<bool> = units.iter().map(bears).collect();
        if keep.iter().all(|k| *k) {
            break;
        }
        for (u, _) in units.iter().zip(&keep).filter(|(_, k)| !**k) {
            left_out.push((u.course, u.x));
            taken(courses, &mut removed, u);
            if u.kind == UnitKind::Lintel {
                unlintelled.push((u.course, u.x));
            }
        }
        retain(courses, units, &keep);
    }
    // One gap for each stretch of a course left out: the pieces of every row of it, and those
    // next to each other with the joint between them.
    left_out.sort_by(|a, b| a.0.cmp(&b.0).then(a.1[0].total_cmp(&b.1[0])));
    let joint_max = rules.layout.edge.joint_range.max;
    let mut stretches: Vec<(u32, [f64; 2])> = Vec::with_capacity(left_out.len());
    for (course, x) in left_out {
        match stretches.last_mut() {
            Some((c, last)) if *c == course && x[0] <= last[1] + joint_max + super::EPS => {
                last[1] = last[1].max(x[1])
            }
            _ => stretches.push((course, x)),
        }
    }
    gaps.extend(stretches.into_iter().map(|(course, x)| Gap {
        course,
        kind: GapKind::Rake,
        x_min: x[0],
        x_max: x[1],
    }));
}

/// Notes `u`'s stretch as taken out of its course, and of every course a lintel spans.
fn taken(courses: &[Course], removed: &mut [Vec<[f64; 2]>], u: &Unit) {
    let top = courses
        .iter()
        .rposition(|c| c.z_max <= u.z[1] + super::EPS)
        .unwrap_or(0);
    for course in removed
        .iter_mut()
        .take(top.max(u.course as usize) + 1)
        .skip(u.course as usize)
    {
        course.push(u.x);
    }
}

/// Keeps the units `keep` marks, each course's range and numbering made again.
fn retain(courses: &mut [Course], units: &mut Vec<Unit>, keep: &[bool]) {
    let mut kept = 0;
    for course in courses.iter_mut() {
        let first = kept;
        let range = course.units.start as usize..course.units.end as usize;
        for i in range.filter(|&i| keep[i]) {
            // Everything between `kept` and `i` is left out already.
            units.swap(kept, i);
            units[kept].index = (kept - first) as u32;
            kept += 1;
        }
        course.units = first as u32..kept as u32;
    }
    units.truncate(kept);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_gable_outline_is_a_pentagon_with_its_apex_where_the_slopes_meet() {
        let s = std::f64::consts::FRAC_1_SQRT_2;
        let clips = [
            ClipPlane {
                point: [0.0, 0.0, 2500.0],
                normal: [-s, 0.0, s],
            },
            ClipPlane {
                point: [6000.0, 0.0, 2500.0],
                normal: [s, 0.0, s],
            },
        ];
        let outline = outline(&clips, 6000.0, 115.0, 9000.0);
        assert_eq!(outline.len(), 5, "{outline:?}");
        assert!((apex(&clips, 6000.0, 115.0, 9000.0) - 5500.0).abs() < 1e-9);
        assert!((area(&outline) - (6000.0 * 2500.0 + 3000.0 * 3000.0)).abs() < 1e-6);
    }
}
