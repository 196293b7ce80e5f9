//! The reference structure `R = (c_ref, v_ref, d_offset)`: the column, wall, slab or member
//! whose body touches an end face of the wall.
//!
//! "Touches" means, in the wall's frame: the element's extent along x ends within the
//! tolerance (default 20 mm) of x = 0 or begins within it of x = length, and it overlaps the
//! wall across the thickness and in height. Of several, the nearest face wins (ties: the
//! wall's start, then the lower STEP id). The reported values:
//! * `face_x`: the touching face's position along the wall axis, wall-local x (mm);
//! * `offset`: signed distance from the wall end it touches to that face, positive when the
//!   face lies outside the wall's length;
//! * `centroid`: the centre of the element's body (its bounding box in its own frame), global;
//! * `axis`: for a wall its axis direction, for other elements their extrusion direction
//!   (a column's is vertical), global and normalised.
//!
//! Candidates are found through a uniform grid over their world bounding boxes, so that a
//! model with thousands of walls does not compare every wall with every element.

use super::wall::{global_id, Bounds, Frame, LENGTH_TOLERANCE};
use crate::elem::rep::Reference;
use crate::elem::step::FxHashMap;
use nalgebra::{Point3, Vector3};

/// An element that may be a wall's reference, read once for all walls.
#[derive(Debug, Clone)]
pub struct Candidate {
    pub step_id: u32,
    pub global_id: String,
    pub name: Option<String>,
    pub ifc_class: &'static str,
    /// Body vertices, world coordinates (mm).
    pub vertices: Vec<Point3<f64>>,
    pub centroid: Point3<f64>,
    pub axis: Vector3<f64>,
    pub bounds: Bounds,
}

impl Candidate {
    pub fn new(
        ids: (u32, String, Option<String>),
        ifc_class: &'static str,
        vertices: Vec<Point3<f64>>,
        centroid: Point3<f64>,
        axis: Vector3<f64>,
    ) -> Option<Candidate> {
        let bounds = Bounds::of(vertices.iter().map(|p| p.coords))?;
        Some(Candidate {
            step_id: ids.0,
            global_id: ids.1,
            name: ids.2,
            ifc_class,
            vertices,
            centroid,
            axis,
            bounds,
        })
    }

    /// Does `query` name this element (GlobalId, Name or `#id`)?
    pub fn is_named(&self, query: &str) -> bool {
        self.global_id == query
            || self.name.as_deref() == Some(query)
            || query.strip_prefix('#') == Some(&self.step_id.to_string())
    }

    /// How this element meets the wall (`size` = length, thickness, height): the touching
    /// end's reference, whether or not it is within `tolerance`, and whether it is.
    pub fn against(&self, frame: &Frame, size: [f64; 3], tolerance: f64) -> Option<(Reference, bool)> {
        let [length, thickness, height] = size;
        let local = Bounds::of(self.vertices.iter().map(|v| frame.local(v)))?;
        let overlaps = local.max.y.min(thickness) - local.min.y.max(0.0) > 0.0
            && local.max.z.min(height) - local.min.z.max(0.0) > LENGTH_TOLERANCE;
        // Start: the face is the element's max x; end: its min x. Offsets positive outside.
        let at_start = -local.max.x;
        let at_end = local.min.x - length;
        let (face_x, offset) = if at_start.abs() <= at_end.abs() {
            (local.max.x, at_start)
        } else {
            (local.min.x, at_end)
        };
        let reference = Reference {
            id: self.global_id.clone(),
            ifc_class: self.ifc_class.to_string(),
            centroid: self.centroid.coords.into(),
            axis: self.axis.into(),
            offset,
            face_x,
        };
        Some((reference, overlaps && offset.abs() <= tolerance))
    }
}

/// Candidates bucketed by the grid cells (world x, y) their bounds cover.
pub struct CandidateIndex {
    candidates: Vec<Candidate>,
    cells: FxHashMap<(i32, i32), Vec<u32>>,
    /// Candidates too large for the grid (a slab over the whole building), checked always.
    large: Vec<u32>,
}

/// Grid cell size (mm): about a storey-height wall's length, so a wall covers few cells.
const CELL: f64 = 8000.0;
const MAX_CELLS: f64 = 256.0;

fn cell_range(min: f64, max: f64) -> std::ops::RangeInclusive<i32> {
    ((min / CELL).floor() as i32)..=((max / CELL).floor() as i32)
}

/// How many cells the bounds `(lo, hi)` cover in x and y, counted in floats: bounds of any size
/// (a profile of 1.E14 mm) neither overflow nor saturate the count (NaN bounds count as
/// infinitely many).
fn cells_covered(lo: &Vector3<f64>, hi: &Vector3<f64>) -> f64 {
    let across = |min: f64, max: f64| (max / CELL).floor() - (min / CELL).floor() + 1.0;
    let cells = across(lo.x, hi.x) * across(lo.y, hi.y);
    if cells.is_nan() {
        f64::INFINITY
    } else {
        cells
    }
}

impl CandidateIndex {
    pub fn new(candidates: Vec<Candidate>) -> Self {
        let mut cells: FxHashMap<(i32, i32), Vec<u32>> = FxHashMap::default();
        let mut large = Vec::new();
        for (i, c) in (0u32..).zip(&candidates) {
            if cells_covered(&c.bounds.min, &c.bounds.max) > MAX_CELLS {
                large.push(i);
                continue;
            }
            for x in cell_range(c.bounds.min.x, c.bounds.max.x) {
                for y in cell_range(c.bounds.min.y, c.bounds.max.y) {
                    cells.entry((x, y)).or_default().push(i);
                }
            }
        }
        CandidateIndex {
            candidates,
            cells,
            large,
        }
    }

    pub fn find(&self, query: &str) -> Option<&Candidate> {
        self.candidates.iter().find(|c| c.is_named(query))
    }

    /// The nearest touching candidate of a wall (`wall` is its STEP id, never its own reference).
    pub fn touching(&self, wall: u32, frame: &Frame, size: [f64; 3], tolerance: f64) -> Option<Reference> {
        let [length, thickness, height] = size;
        let corners = (0..8).map(|i| {
            let pick = |bit: usize, d: f64| if i & bit == 0 { 0.0 } else { d };
            (frame.origin
                + frame.x * pick(1, length)
                + frame.y * pick(2, thickness)
                + frame.z * pick(4, height))
            .coords
        });
        let wall_bounds = Bounds::of(corners)?;
        let (lo, hi) = (
            wall_bounds.min.add_scalar(-tolerance),
            wall_bounds.max.add_scalar(tolerance),
        );
        let mut near: Vec<u32> = self.large.clone();
        if cells_covered(&lo, &hi) <= 4.0 * MAX_CELLS {
            for x in cell_range(lo.x, hi.x) {
                for y in cell_range(lo.y, hi.y) {
                    near.extend(self.cells.get(&(x, y)).into_iter().flatten());
                }
            }
        } else {
            near.extend((0u32..).take(self.candidates.len()));
        }
        near.sort_unstable();
        near.dedup();
        let mut best: Option<(f64, bool, u32, Reference)> = None;
        for i in near {
            let c = &self.candidates[i as usize];
            let overlaps_box = (0..3).all(|k| c.bounds.min[k] <= hi[k] && c.bounds.max[k] >= lo[k]);
            if c.step_id == wall || !overlaps_box {
                continue;
            }
            if let Some((reference, true)) = c.against(frame, size, tolerance) {
                // Offsets equal to 1e-6 mm tie: rounding noise must not choose between the
                // faces at the two ends of a wall between two others.
                let distance = (reference.offset.abs() * 1e6).round();
                let key = (distance, reference.face_x > length / 2.0, c.step_id);
                let better = best.as_ref().is_none_or(|(d, end, id, _)| {
                    (key.0, key.1, key.2).partial_cmp(&(*d, *end, *id)) == Some(std::cmp::Ordering::Less)
                });
                if better {
                    best = Some((key.0, key.1, key.2, reference));
                }
            }
        }
        best.map(|b| b.3)
    }
}

/// The GlobalId helper re-exported for the extractor's candidate reading.
pub fn candidate_id(element: &super::attr::Ent<'_>) -> (u32, String, Option<String>) {
    (element.id(), global_id(element), element.string(2))
}
