//! The IR compiler (paper §3.3): an AsmRep and an ElemRep in, the units of the task spec out.
//!
//! One module per step, in the order they run: [`frame`] (world ↔ wall), [`grid`] (layout line
//! and the gauge rod's courses), [`pattern`] (nominal units of a course), [`edge`] (the edge policy),
//! [`openings`] (subtraction), [`sequence`] (supports and order); [`checks`] holds every
//! wall-dependent diagnostic. All layout is in wall-local millimetres (f64); the spec writer
//! converts to metres.

pub mod checks;
pub mod edge;
pub mod frame;
pub mod grid;
pub mod input;
pub mod openings;
pub mod pattern;
pub mod sequence;

use crate::asmrep::{AsmRep, RuleSpans};
use crate::diagnostic::Diagnostic;
use crate::elem::ElemRep;
use std::ops::Range;

pub use frame::WallFrame;
pub use openings::LocalOpening;

/// Geometric tolerance, mm: lengths closer than this are equal. Far below any masonry tolerance
/// and far above f64 rounding on building-sized coordinates.
pub const EPS: f64 = 1e-6;

/// The narrowest gap that is reported, mm: the spec prints lengths to a micrometre
/// ([`crate::spec::LENGTH_DECIMALS`] decimals of a metre), so a narrower one would read as a gap of
/// no width.
pub const MIN_GAP: f64 = 1e-3;

/// Whether a unit is of its nominal length or cut.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum UnitKind {
    Whole,
    Cut,
}

/// How a unit lies in the wall. Only stretchers are laid today; headers (Flemish, English bond)
/// lie across the wall, their length along wall-local y.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Facing {
    /// Length along the wall axis.
    Stretcher,
    /// Length across the wall (rotated 90° about z).
    Header,
}

/// One unit: its box in the wall frame (mm), what it is, and what carries it.
#[derive(Debug, Clone, PartialEq)]
pub struct Unit {
    pub course: u32,
    /// Position in its course, counted from x = 0; with `course` it names the unit (`c3u7`).
    pub index: u32,
    pub kind: UnitKind,
    pub facing: Facing,
    pub x: [f64; 2],
    pub y: [f64; 2],
    pub z: [f64; 2],
    /// Range into [`WallLayout::supports`]: the units of the course below that carry this one.
    pub supports: Range<u32>,
    /// Index into [`WallLayout::openings`] of the opening whose lintel carries (part of) it.
    pub lintel: Option<u32>,
}

impl Unit {
    /// Size (length, width, height) in the unit's own frame.
    pub fn size(&self) -> [f64; 3] {
        let (dx, dy, dz) = (
            self.x[1] - self.x[0],
            self.y[1] - self.y[0],
            self.z[1] - self.z[0],
        );
        match self.facing {
            Facing::Stretcher => [dx, dy, dz],
            Facing::Header => [dy, dx, dz],
        }
    }

    pub fn centre(&self) -> [f64; 3] {
        [
            (self.x[0] + self.x[1]) / 2.0,
            (self.y[0] + self.y[1]) / 2.0,
            (self.z[0] + self.z[1]) / 2.0,
        ]
    }
}

/// Whether a course is of the unit's height or cut to the gauge rod's levelling height.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CourseKind {
    Regular,
    /// Every unit cut to one height h' (`levelling_min` ≤ h' < h_u).
    Levelling,
}

/// One course: its height band, its kind and its units (a range of [`WallLayout::units`], by x).
#[derive(Debug, Clone, PartialEq)]
pub struct Course {
    pub z_min: f64,
    pub z_max: f64,
    pub kind: CourseKind,
    pub units: Range<u32>,
}

/// Why part of a course is left empty.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum GapKind {
    /// Beside an opening: a jamb in a head joint, or a dropped sliver with its joint.
    Jamb,
    /// At a wall end: a run shorter than s_min.
    End,
    /// Linear mode: between the reference face and the shifted layout line.
    Shift,
}

/// An empty stretch of a course band that is neither a head joint nor an opening.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Gap {
    pub course: u32,
    pub kind: GapKind,
    pub x_min: f64,
    pub x_max: f64,
}

/// The compiled wall: everything the spec writer and the renderer need.
#[derive(Debug, Clone, PartialEq)]
pub struct WallLayout {
    pub wall_id: String,
    pub frame: WallFrame,
    pub length: f64,
    pub height: f64,
    pub thickness: f64,
    /// l_u: the length of a whole unit (whole units are written with exactly this size).
    pub unit_length: f64,
    pub openings: Vec<LocalOpening>,
    /// x_ref after δ.
    pub layout_line_x: f64,
    /// The reference structure's face, wall-local x, when the wall has one.
    pub reference_face_x: Option<f64>,
    pub courses: Vec<Course>,
    pub units: Vec<Unit>,
    pub supports: Vec<u32>,
    /// The laying order π: indices into `units`.
    pub sequence: Vec<u32>,
    pub gaps: Vec<Gap>,
}

/// The compiler's result: a layout unless an error stopped it, and every diagnostic.
#[derive(Debug, Clone, PartialEq)]
pub struct Compiled {
    pub layout: Option<WallLayout>,
    pub diagnostics: Vec<Diagnostic>,
}

impl Compiled {
    pub fn has_errors(&self) -> bool {
        self.diagnostics.iter().any(Diagnostic::is_error)
    }
}

/// Compiles one wall. Deterministic: the same inputs give the same layout and diagnostics.
/// Never panics on bad input: unusable rules or geometry give errors and no layout.
pub fn compile(rules: &AsmRep, spans: &RuleSpans, elem: &ElemRep) -> Compiled {
    let mut diagnostics = Vec::new();
    checks::preconditions(rules, spans, elem, &mut diagnostics);
    let frame = match WallFrame::new(&elem.wall) {
        Ok(frame) => Some(frame),
        Err(d) => {
            diagnostics.push(*d);
            None
        }
    };
    let openings = openings::local_openings(elem, &mut diagnostics);
    let line = grid::layout_line(rules, spans, elem, &mut diagnostics);
    let layout = match (frame, line) {
        (Some(frame), Some(line)) if !diagnostics.iter().any(Diagnostic::is_error) => Some(lay_wall(
            rules,
            spans,
            elem,
            frame,
            openings,
            line,
            &mut diagnostics,
        )),
        _ => None,
    };
    Compiled { layout, diagnostics }
}

fn lay_wall(
    rules: &AsmRep,
    spans: &RuleSpans,
    elem: &ElemRep,
    frame: WallFrame,
    openings: Vec<LocalOpening>,
    line: grid::LayoutLine,
    diagnostics: &mut Vec<Diagnostic>,
) -> WallLayout {
    let wall = &elem.wall;
    let grid = grid::CourseGrid::new(&grid::GaugeRules::new(rules), wall.height, &openings);
    let run = pattern::Run::new(&line, wall.length);
    let edge_rules = edge::EdgeRules::new(rules);
    let (unit, module) = (rules.block.length, rules.block.module_x(&rules.pattern));
    let y0 = (wall.thickness - rules.block.width) / 2.0;
    let y = [y0, y0 + rules.block.width];

    let per_course = (wall.length / module).ceil() as usize + 2;
    let mut units = Vec::with_capacity(grid.count * per_course);
    let mut courses = Vec::with_capacity(grid.count);
    let mut gaps = Vec::new();
    let mut slivers = Vec::new();
    let mut outcomes = Vec::with_capacity(grid.count);
    let (mut pieces, mut cuts, mut kept) = (Vec::new(), Vec::new(), Vec::new());
    for c in 0..grid.count {
        let ((z0, z1), kind) = (grid.band(c), grid.kind(c));
        pieces.clear();
        let whole = pattern::WholeUnits::new(&run, pattern::course_phase(rules, c), unit, module);
        outcomes.push(edge::apply(&run, &whole, &edge_rules, &mut pieces));
        for piece in pieces.iter_mut() {
            *piece = run.to_x(piece.0, piece.1);
        }
        if run.dir < 0.0 {
            pieces.reverse();
        }
        openings::course_cuts(&openings, z0, z1, grid.rules.tolerance, &mut cuts);
        kept.clear();
        openings::subtract(
            c,
            &pieces,
            &cuts,
            rules.layout.edge.min_cut,
            &mut kept,
            &mut slivers,
        );
        openings::fill_piers(c, wall.length, &cuts, &edge_rules, &mut kept, &mut slivers);
        let first = units.len() as u32;
        units.extend(kept.iter().enumerate().map(|(i, &(x0, x1))| Unit {
            course: c as u32,
            index: i as u32,
            // A levelling course's units are all cut (to height).
            kind: if kind == CourseKind::Regular && (x1 - x0 - unit).abs() <= EPS {
                UnitKind::Whole
            } else {
                UnitKind::Cut
            },
            facing: Facing::Stretcher,
            x: [x0, x1],
            y,
            z: [z0, z1],
            supports: 0..0,
            lintel: None,
        }));
        course_gaps(c as u32, &kept, &cuts, wall.length, &line, &mut gaps);
        courses.push(Course {
            z_min: z0,
            z_max: z1,
            kind,
            units: first..units.len() as u32,
        });
    }
    let mut supports = Vec::with_capacity(units.len() * 2);
    sequence::supports(
        &courses,
        &openings,
        grid.rules.tolerance,
        &mut units,
        &mut supports,
    );
    let mut order = Vec::with_capacity(units.len());
    sequence::order(&courses, &units, line.x_ref, &mut order);

    checks::after_layout(
        rules,
        spans,
        elem,
        &checks::LayoutFacts {
            grid: &grid,
            openings: &openings,
            outcomes: &outcomes,
            slivers: &slivers,
            courses: &courses,
            units: &units,
        },
        diagnostics,
    );
    WallLayout {
        wall_id: wall.id.clone(),
        frame,
        length: wall.length,
        height: wall.height,
        thickness: wall.thickness,
        unit_length: unit,
        openings,
        layout_line_x: line.x_ref,
        reference_face_x: line.face_x,
        courses,
        units,
        supports,
        sequence: order,
        gaps,
    }
}

/// Whether `[x0, x1]` lies between the reference face and the layout line (both clipped to the
/// wall): the stretch linear mode leaves empty.
fn behind_line(line: &grid::LayoutLine, length: f64, x0: f64, x1: f64) -> bool {
    let clip = |x: f64| x.clamp(0.0, length);
    let (line_x, face) = (clip(line.x_ref), clip(line.face_x.unwrap_or(line.x_ref)));
    x0 >= line_x.min(face) - EPS && x1 <= line_x.max(face) + EPS
}

/// The empty stretches of one course: the complement of its units (with the head joints
/// between neighbours) and its opening cuts in [0, length].
fn course_gaps(
    course: u32,
    units: &[(f64, f64)],
    cuts: &[(f64, f64)],
    length: f64,
    line: &grid::LayoutLine,
    gaps: &mut Vec<Gap>,
) {
    // Walk units and cuts together by x; a space is a joint only between two units.
    let (mut u, mut c) = (0, 0);
    let mut cursor = 0.0;
    let mut left_is_unit = false;
    loop {
        let next_unit = units.get(u).copied();
        let next_cut = cuts.get(c).copied();
        let (span, is_unit) = match (next_unit, next_cut) {
            (Some(a), Some(b)) if a.0 <= b.0 => (a, true),
            (Some(a), None) => (a, true),
            (_, Some(b)) => (b, false),
            (None, None) => ((length, length), false),
        };
        let at_end = next_unit.is_none() && next_cut.is_none();
        if span.0 > cursor + MIN_GAP && !(left_is_unit && is_unit) {
            let opening_left = !left_is_unit && cursor > EPS;
            let opening_right = !is_unit && !at_end;
            // In linear mode the stretch behind the line is its own gap, even where a dropped
            // piece beside an opening continues it.
            let line_x = line.x_ref.clamp(0.0, length);
            let split = line.starts_at_line && line_x > cursor + EPS && line_x < span.0 - EPS;
            let stretches = if split {
                [
                    (cursor, line_x, opening_left, false),
                    (line_x, span.0, false, opening_right),
                ]
            } else {
                [(cursor, span.0, opening_left, opening_right); 2]
            };
            for &(x_min, x_max, left, right) in &stretches[..if split { 2 } else { 1 }] {
                let kind = if line.starts_at_line && behind_line(line, length, x_min, x_max) {
                    GapKind::Shift
                } else if left || right {
                    GapKind::Jamb
                } else {
                    GapKind::End
                };
                gaps.push(Gap {
                    course,
                    kind,
                    x_min,
                    x_max,
                });
            }
        }
        if at_end {
            break;
        }
        if is_unit {
            u += 1;
        } else {
            c += 1;
        }
        cursor = span.1.max(cursor);
        left_is_unit = is_unit;
    }
}

#[cfg(test)]
pub(crate) mod tests {
    /// Configuration (b) of the paper: running bond ½, wall centre, NF, joints 10/12.
    pub const RULES_B: &str = r#"{
        "format": "asmrep/1", "length_unit": "mm",
        "block": {"format": "NF", "length": 240, "width": 115, "height": 71, "material": "clay brick"},
        "pattern": {"bond": "running", "offset": 0.5, "head_joint": 10, "bed_joint": 12},
        "layout": {"align": "wall_center", "opening": null, "anchor": "unit_center", "mode": "grid",
                   "shift": 0, "edge": {"min_cut": 60, "joint_range": {"min": 8, "max": 14}, "absorb": 5}}
    }"#;
}
