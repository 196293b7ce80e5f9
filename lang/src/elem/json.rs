//! The ElemRep's JSON form: what `asmc elem` prints, and what `asmc compile --elem` reads
//! back, so that geometry that did not come from IFC can be compiled too.

use super::codes;
use super::rep::{ElemFile, ElemRep};
use crate::diagnostic::{Diagnostic, Span};
use crate::format_length::figure_in_message;
use crate::source::{LineCol, LineIndex};

/// Pretty-printed, with a final newline. Deterministic: fields in declaration order, floats
/// in their shortest round-trip form (the extractor rounds them first).
pub fn to_json(file: &ElemFile) -> String {
    let mut s = serde_json::to_string_pretty(file).expect("an ElemFile always serialises");
    s.push('\n');
    s
}

/// Reads an [`ElemFile`] or a single [`ElemRep`] (`{"wall": …}`, given schema `"none"` and
/// millimetres), and checks that every wall is possible: positive finite sizes, an orthonormal
/// frame, openings inside the wall.
pub fn from_json(text: &str) -> Result<ElemFile, Diagnostic> {
    let value: serde_json::Value = serde_json::from_str(text).map_err(|e| json_error(text, &e))?;
    let file = if value.get("walls").is_some() {
        serde_json::from_str::<ElemFile>(text).map_err(|e| json_error(text, &e))?
    } else if value.get("wall").is_some() {
        ElemFile {
            schema: "none".into(),
            length_unit_m: 0.001,
            walls: vec![serde_json::from_str::<ElemRep>(text).map_err(|e| json_error(text, &e))?],
            warnings: Vec::new(),
            connections: Vec::new(),
        }
    } else {
        return Err(Diagnostic::error(
            codes::BAD_ELEM_JSON,
            Span::new(0, text.len().min(1)),
            "this JSON is neither an ElemRep file (`{\"walls\": […]}`) nor one ElemRep (`{\"wall\": …}`)",
        )
        .with_hint("`asmc elem MODEL.ifc` prints the expected form"));
    };
    for rep in &file.walls {
        check(rep).map_err(|message| {
            let needle = format!("\"{}\"", rep.wall.id);
            let span = text
                .find(&needle)
                .map_or(Span::new(0, 0), |at| Span::new(at, at + needle.len()));
            Diagnostic::error(
                codes::BAD_ELEM_JSON,
                span,
                format!("wall {}: {message}", rep.wall.id),
            )
        })?;
    }
    Ok(file)
}

fn json_error(text: &str, e: &serde_json::Error) -> Diagnostic {
    let index = LineIndex::new(text);
    let at = index.offset(
        text,
        LineCol {
            line: e.line().max(1),
            column: e.column().max(1),
        },
    );
    let at = at.min(text.len());
    // The character before the position serde names (a whole character: one byte back may be
    // inside one, which no renderer can cut; found by the fuzz target `ifc`).
    let before = text[..at].chars().next_back().map_or(0, char::len_utf8);
    Diagnostic::error(
        codes::BAD_ELEM_JSON,
        Span::new(at - before, at),
        format!("not a valid ElemRep file: {e}"),
    )
    .with_hint("`asmc elem MODEL.ifc` prints the expected form")
}

/// Tolerance for unit and orthogonal axes read from JSON (they are rounded to 1e-12 when
/// written, but people write them by hand too).
const AXIS_TOLERANCE: f64 = 1e-6;

/// The largest coordinate or size a model may have, mm: 1,000 km. Beyond it a number is a unit
/// or export mistake, and the layout's arithmetic (mm to the micrometre) would lose precision.
pub const MAX_COORDINATE: f64 = 1e9;

/// Whether `rep` describes a wall a layout can be made for: finite numbers no larger than
/// [`MAX_COORDINATE`], positive sizes, an orthonormal frame, openings inside the wall. Both
/// readers (JSON and IFC) hold walls to it, so that what `elem` writes `compile` reads.
pub fn check(rep: &ElemRep) -> Result<(), String> {
    let w = &rep.wall;
    let numbers = w.origin.iter().chain(&w.x_axis).chain(&w.y_axis).chain(&w.z_axis);
    if !numbers
        .chain([&w.length, &w.height, &w.thickness])
        .all(|x| x.is_finite())
    {
        return Err("every number must be finite".into());
    }
    let in_range = |x: &f64| x.abs() <= MAX_COORDINATE;
    if !w
        .origin
        .iter()
        .chain([&w.length, &w.height, &w.thickness])
        .all(in_range)
    {
        return Err(format!(
            "its origin and sizes must lie within {} mm (1,000 km)",
            figure_in_message(MAX_COORDINATE)
        ));
    }
    for (name, size) in [
        ("length", w.length),
        ("height", w.height),
        ("thickness", w.thickness),
    ] {
        if size <= 0.0 {
            return Err(format!("its {name} must be positive, not {size} mm"));
        }
    }
    let dot = |a: &[f64; 3], b: &[f64; 3]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let axes = [
        ("x_axis", &w.x_axis),
        ("y_axis", &w.y_axis),
        ("z_axis", &w.z_axis),
    ];
    for (name, axis) in axes {
        if (dot(axis, axis) - 1.0).abs() > AXIS_TOLERANCE {
            return Err(format!("its {name} must be a unit vector"));
        }
    }
    for (i, j) in [(0, 1), (0, 2), (1, 2)] {
        if dot(axes[i].1, axes[j].1).abs() > AXIS_TOLERANCE {
            return Err(format!(
                "its {} and {} must be perpendicular",
                axes[i].0, axes[j].0
            ));
        }
    }
    for o in &rep.openings {
        let inside = 0.0 <= o.x_min
            && o.x_min < o.x_max
            && o.x_max <= w.length
            && 0.0 <= o.z_min
            && o.z_min < o.z_max
            && o.z_max <= w.height;
        if !inside {
            return Err(format!(
                "opening {} must satisfy 0 <= x_min < x_max <= length and 0 <= z_min < z_max <= height",
                o.id
            ));
        }
    }
    for (i, c) in rep.clips.iter().enumerate() {
        let finite = c.point.iter().all(|x| x.is_finite() && x.abs() <= MAX_COORDINATE);
        let unit = c.normal.iter().all(|x| x.is_finite())
            && (dot(&c.normal, &c.normal) - 1.0).abs() <= AXIS_TOLERANCE;
        if !finite || !unit || c.normal[2] <= 0.0 {
            return Err(format!(
                "clip {i} must have a finite point within {} mm and a unit normal with an upward part (it cuts the top)",
                figure_in_message(MAX_COORDINATE)
            ));
        }
    }
    if let Some(r) = &rep.reference {
        if !r
            .centroid
            .iter()
            .chain(&r.axis)
            .chain([&r.offset, &r.face_x])
            .all(|x| x.is_finite() && x.abs() <= MAX_COORDINATE)
        {
            return Err(format!(
                "its reference's numbers must be finite and within {} mm (1,000 km)",
                figure_in_message(MAX_COORDINATE)
            ));
        }
    }
    Ok(())
}
