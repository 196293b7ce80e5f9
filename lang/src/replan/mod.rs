//! Re-planning from the measured wall (issue 15): a compiled task spec and what was measured of
//! the units laid so far ([`asbuilt`]) in, the spec of the rest of the wall out. Pure and
//! deterministic, no I/O: `asmc replan` reads and writes the files.
//!
//! How:
//! 1. **Rebuild.** The spec carries its rules (`asmrep`) and its wall (frame, size, openings,
//!    reference face): they are compiled again ([`crate::compile::compile`] is deterministic),
//!    and the layout written back with the spec's own `source` and `diagnostics` must be the
//!    spec's bytes, or its numbers within a micrometre (the spec keeps the wall to the
//!    micrometre, a model need not). A spec that was edited, corrupted or re-planned already is refused (E0802):
//!    re-planning always starts from the compiled spec, and the as-built file holds every
//!    measurement so far. A rule naming its opening by the IFC name (which the spec does not
//!    keep) is given the opening whose centre line is the spec's layout line.
//! 2. **Measurements.** Every id must be a unit of the spec, listed once (E0803); a pose is a
//!    position and a quaternion of unit length (within 1e-3, then normalised) no further than
//!    [`MAX_DEVIATION_MM`] from the unit's plan on any axis (E0805); the built set is closed
//!    downwards: every unit a built one rests on is built (E0804). A built unit keeps its
//!    measured pose: its `local` box is its planned size centred at the measured centre.
//! 3. **Gauge rod.** A course's measured top is its `courses[].top`, else the mean of its
//!    measured units' tops, else (built as planned) the planned top; a course with nothing
//!    measured takes the courses below back to their planned course lines by changing its bed
//!    joint inside `layout.gauge.bed_joint_range`, so the residual shrinks course by course to 0.
//!    The planned units of a course, lintels too, move with its band. A residual beyond
//!    `layout.gauge.tolerance` at a course line that carries something (a sill, a head, a
//!    lintel, the closed top) is E0806, reported at the first such line.
//! 4. **Along the wall**, per course and per row (the y-extents of a course's units that hold no
//!    other unit's): a built unit off its planned x moves the planned units between it and the
//!    next fixed piece (a built unit, a piece through several rows — a header, a lintel — which
//!    the other row holds, or a stopped end: a gap wider than J_range's maximum, the wall's end).
//!    The deviation goes into the head joints nearest to it first, each kept inside
//!    `layout.edge.joint_range`, sweeping outwards. What the joints cannot take re-cuts the run's
//!    planned unit at a stopped end, or the one planned unit between two fixed pieces, to the
//!    length left (`min_cut` to a whole unit); what still remains is E0807, naming the units and
//!    the amount. Pieces through several rows are never moved for one row, so two rows cannot
//!    ask one header for different shifts.
//! 5. **Output.** Supports are found again, the sequence is the built units in their planned
//!    order, then the planned ones in theirs (the rules' strategy's), kept wherever moved units'
//!    supports allow ([`sequence::reorder`]), with its `laying` report measured again; ids stay,
//!    and a unit whose plan did not change is the same record. The replan's diagnostics (W0821 says what moved) are appended to the
//!    spec's. With nothing measured the output is the input, byte for byte.

pub mod asbuilt;

use crate::asmrep::{Align, AsmRep, RuleSpans, Top};
use crate::codes::Code;
use crate::compile::{self, leaves, sequence, Built, Facing, Unit, UnitKind, WallLayout, EPS};
use crate::diagnostic::Diagnostic;
use crate::elem::{ElemRep, Opening, Reference, Wall};
use crate::format_length::in_message;
use crate::source::SourceFile;
use crate::spec::{self, SpecDiagnostic, TaskSpec};
use asbuilt::AsBuilt;
use std::collections::HashMap;

/// The furthest, mm on any wall axis, a measured unit or course top may be from its plan: a
/// brick laid 5 cm off is another brick, or a pose in another frame or unit.
pub const MAX_DEVIATION_MM: f64 = 50.0;
/// How far from 1 a measured quaternion's length may be (rounding by the measuring tool).
const QUATERNION_TOLERANCE: f64 = 1e-3;
/// At most this many failures of one kind are reported.
const SHOWN: usize = 20;

/// What re-planning gives.
#[derive(Debug, Clone, PartialEq)]
pub struct Replanned {
    /// The new spec's bytes; `None` when an error stopped re-planning.
    pub spec: Option<Vec<u8>>,
    /// Re-planning's own diagnostics, errors and reports (the new spec carries them too).
    pub diagnostics: Vec<Diagnostic>,
}

/// A measured pose in the wall frame: the centre (mm) and the world rotation (x, y, z, w).
#[derive(Debug, Clone, Copy)]
struct Pose {
    centre: [f64; 3],
    orientation: [f64; 4],
}

/// Per unit: `None` not laid, `Some(None)` laid as planned, `Some(Some(pose))` measured.
type Laid = Vec<Option<Option<Pose>>>;

/// Re-plans `spec` (parsed from `spec_text`, byte-order mark stripped) for what `as_built` says
/// was laid.
pub fn replan(spec_text: &str, spec: &TaskSpec, as_built: &AsBuilt) -> Replanned {
    let mut diagnostics = Vec::new();
    let spec_out = rebuild(spec_text, spec, &mut diagnostics).and_then(|mut layout| {
        let rules = &spec.asmrep;
        let (laid, tops) = read_measurements(&layout, as_built, &mut diagnostics)?;
        if laid.iter().all(Option::is_none) && tops.iter().all(Option::is_none) {
            return Some(spec_text.as_bytes().to_vec());
        }
        let plan = layout.units.clone();
        let raised = gauge(&mut layout, rules, &laid, &tops, &mut diagnostics);
        let mut moved = Moved::default();
        for (u, pose) in laid.iter().enumerate() {
            if let Some(Some(p)) = pose {
                place(&mut layout.units[u], p.centre);
            }
        }
        along(&mut layout, rules, &plan, &laid, &mut moved, &mut diagnostics);
        if diagnostics.iter().any(Diagnostic::is_error) {
            return None;
        }
        finish(&mut layout, rules, &laid);
        if let Some(report) = moved.report(&laid, raised) {
            diagnostics.push(report);
        }
        let mut all = spec.diagnostics.clone();
        all.extend(SpecDiagnostic::from_diagnostics(
            &SourceFile::new("", ""),
            &diagnostics,
        ));
        Some(written(spec, &layout, &all))
    });
    Replanned {
        spec: spec_out,
        diagnostics,
    }
}

fn written(spec: &TaskSpec, layout: &WallLayout, diagnostics: &[SpecDiagnostic]) -> Vec<u8> {
    let mut out = Vec::new();
    spec::write(&mut out, &spec.source, &spec.asmrep, layout, diagnostics)
        .expect("writing to memory cannot fail");
    out
}

/// The spec's layout, compiled again from the rules and the wall it carries; `None` (with
/// E0802) when that does not give the spec back.
fn rebuild(spec_text: &str, spec: &TaskSpec, diagnostics: &mut Vec<Diagnostic>) -> Option<WallLayout> {
    let refuse = |why: String| {
        Diagnostic::error(Code::E0802, None, format!("the spec is not what its rules lay: {why}"))
            .with_hint("compile it again from its rules and model, and re-plan the compiled spec with every measurement so far in the as-built file")
    };
    if spec.units.iter().any(|u| u.status.is_some()) {
        diagnostics.push(refuse("it is re-planned already (it has built units)".into()));
        return None;
    }
    // Its layout depends on the walls joining it, which the spec does not carry.
    if !spec.wall.joins.is_empty() {
        diagnostics.push(refuse(
            "it is a wall of a building (`wall.joins`): re-planning walls laid by `asmc build` is not supported yet".into(),
        ));
        return None;
    }
    let compiled = compile::compile(&spec.asmrep, &RuleSpans::default(), &elem_of(spec));
    let layout = match compiled.layout {
        Some(layout) if !compiled.has_errors() => layout,
        _ => {
            let first = compiled.diagnostics.iter().find(|d| d.is_error());
            let why = first.map_or("they lay nothing".into(), |d| {
                format!("they do not compile ({}: {})", d.code, d.message)
            });
            diagnostics.push(refuse(why));
            return None;
        }
    };
    let again = written(spec, &layout, &spec.diagnostics);
    if again != spec_text.as_bytes() {
        let (ours, theirs) = (
            serde_json::from_slice::<serde_json::Value>(&again),
            serde_json::from_str::<serde_json::Value>(spec_text),
        );
        // The travel sums a distance over every unit: so may its differences.
        let travel = REBUILT_TOLERANCE * layout.units.len() as f64;
        let tolerance = |at: &str| {
            if at == "$.laying.travel" {
                travel
            } else {
                REBUILT_TOLERANCE
            }
        };
        let differs = match (ours, theirs) {
            (Ok(ours), Ok(theirs)) => difference(&theirs, &ours, "$", &tolerance),
            _ => Some("$".into()),
        };
        if let Some(at) = differs {
            diagnostics.push(refuse(format!("`{at}` differs")));
            return None;
        }
    }
    Some(layout)
}

/// How far, metres, a number of the compiled spec may be from the spec's own: the spec keeps the
/// wall to the micrometre, so a model that was not (an IFC wall 2999.9999997 mm long) may lay
/// a record a micrometre apart when compiled again.
const REBUILT_TOLERANCE: f64 = 2e-6;

/// The JSON path of the first place where `ours` is not `theirs`, numbers within the
/// `tolerance` of their path; `None` when nowhere.
fn difference(
    theirs: &serde_json::Value,
    ours: &serde_json::Value,
    at: &str,
    tolerance: &dyn Fn(&str) -> f64,
) -> Option<String> {
    use serde_json::Value;
    match (theirs, ours) {
        (Value::Number(a), Value::Number(b)) => {
            let near = match (a.as_f64(), b.as_f64()) {
                (Some(a), Some(b)) => (a - b).abs() <= tolerance(at),
                _ => a == b,
            };
            (!near).then(|| at.to_string())
        }
        (Value::Array(a), Value::Array(b)) if a.len() == b.len() => a
            .iter()
            .zip(b)
            .enumerate()
            .find_map(|(i, (a, b))| difference(a, b, &format!("{at}[{i}]"), tolerance)),
        (Value::Object(a), Value::Object(b)) if a.keys().eq(b.keys()) => a
            .iter()
            .zip(b.values())
            .find_map(|((key, a), b)| difference(a, b, &format!("{at}.{key}"), tolerance)),
        _ => (theirs != ours).then(|| at.to_string()),
    }
}

/// The ElemRep the spec's wall describes (mm: the spec's metres to the micrometre, so that round
/// millimetres come back exactly).
fn elem_of(spec: &TaskSpec) -> ElemRep {
    let w = &spec.wall;
    let mm = |m: f64| (m * 1e6).round() / 1e3;
    let mut openings: Vec<Opening> = w
        .openings
        .iter()
        .map(|o| Opening {
            id: o.id.clone(),
            name: None,
            filling: None,
            x_min: mm(o.x_min),
            x_max: mm(o.x_max),
            z_min: mm(o.z_min),
            z_max: mm(o.z_max),
        })
        .collect();
    let layout = &spec.asmrep.layout;
    if layout.align == Align::OpeningCenter {
        let line = mm(w.layout_line_x) - layout.shift;
        let on_line = |o: &Opening| ((o.x_min + o.x_max) / 2.0 - line).abs() <= 1e-3;
        // The opening the compiler chooses: by id, by name (which the spec does not keep: the
        // one on the line), or the first along the wall.
        let chosen = match &layout.opening {
            Some(wanted) => openings
                .iter()
                .position(|o| &o.id == wanted)
                .or_else(|| openings.iter().position(on_line)),
            None => (0..openings.len()).min_by(|&a, &b| {
                let (oa, ob) = (&openings[a], &openings[b]);
                oa.x_min.total_cmp(&ob.x_min).then_with(|| oa.id.cmp(&ob.id))
            }),
        };
        match chosen {
            Some(k) if on_line(&openings[k]) => openings[k].name = layout.opening.clone(),
            // The spec keeps the openings clipped to the wall, and not those outside it: an
            // opening over the wall's top (ignored by the layout, W0518) centred on the line,
            // first along the wall and first listed, is chosen instead.
            _ => {
                let first = openings.iter().map(|o| o.x_min).fold(line, f64::min);
                let half = line - first + 1.0;
                let above = mm(w.height) + 1.0;
                openings.insert(
                    0,
                    Opening {
                        id: layout.opening.clone().unwrap_or_else(|| "layout-line".into()),
                        name: layout.opening.clone(),
                        filling: None,
                        x_min: line - half,
                        x_max: line + half,
                        z_min: above,
                        z_max: above + 1.0,
                    },
                );
            }
        }
    }
    ElemRep {
        wall: Wall {
            id: w.id.clone(),
            name: None,
            ifc_class: "IfcWall".into(),
            storey: None,
            origin: w.origin.map(mm),
            x_axis: w.x_axis,
            y_axis: w.y_axis,
            z_axis: w.z_axis,
            length: mm(w.length),
            height: mm(w.height),
            thickness: mm(w.thickness),
        },
        openings,
        // Only its face matters to the layout.
        reference: w.reference_face_x.map(|x| Reference {
            id: "reference".into(),
            ifc_class: "IfcBuildingElement".into(),
            centroid: [0.0; 3],
            axis: [0.0, 0.0, 1.0],
            offset: 0.0,
            face_x: mm(x),
        }),
        // The clipped top, to lay what is left under it as the compiler did.
        clips: w.clips.iter().map(|p| w.local_plane(p)).collect(),
    }
}

fn id(u: &Unit) -> String {
    crate::spec::unit_id(u.course, u.index)
}

/// What was laid, per unit, and the measured course tops (wall-local z, mm); `None` when the
/// measurements cannot be used (the errors are in `diagnostics`).
fn read_measurements(
    layout: &WallLayout,
    as_built: &AsBuilt,
    diagnostics: &mut Vec<Diagnostic>,
) -> Option<(Laid, Vec<Option<f64>>)> {
    let errors = diagnostics.len();
    let ids: HashMap<String, usize> = layout.units.iter().enumerate().map(|(i, u)| (id(u), i)).collect();
    let mut laid: Laid = vec![None; layout.units.len()];
    let mut listed_at: Vec<Option<usize>> = vec![None; layout.units.len()];
    let frame = &layout.frame;
    for (k, m) in as_built.units.iter().enumerate() {
        let Some(&u) = ids.get(&m.id) else {
            diagnostics.push(
                Diagnostic::error(
                    Code::E0803,
                    None,
                    format!("units[{k}]: the spec has no unit {:?}", m.id),
                )
                .with_hint(unknown_id_hint(layout, &m.id)),
            );
            continue;
        };
        if let Some(first) = listed_at[u] {
            diagnostics.push(
                Diagnostic::error(
                    Code::E0803,
                    None,
                    format!("units[{k}]: {} is listed twice (first as units[{first}])", m.id),
                )
                .with_hint("list each unit laid once, with its last measured pose"),
            );
            continue;
        }
        listed_at[u] = Some(k);
        let unit = &layout.units[u];
        let pose = match (m.position, m.orientation) {
            (None, None) => None,
            (Some(p), Some(q)) => {
                let centre = frame.point_to_local(p.map(|c| c * 1000.0));
                let planned = unit.centre();
                // A NaN (from an infinite coordinate) is as far as can be.
                let off = (0..3)
                    .map(|a| (centre[a] - planned[a]).abs())
                    .fold(
                        0.0,
                        |most, d| if d.is_nan() { f64::INFINITY } else { most.max(d) },
                    );
                let norm = q.iter().map(|c| c * c).sum::<f64>().sqrt();
                if off.is_nan() || off > MAX_DEVIATION_MM {
                    diagnostics.push(bad_pose(
                        k,
                        &m.id,
                        "position",
                        format!(
                            "is {} from the unit's plan, more than {}",
                            if off.is_finite() {
                                in_message(off)
                            } else {
                                "infinitely far".into()
                            },
                            in_message(MAX_DEVIATION_MM)
                        ),
                    ));
                    continue;
                }
                if norm.is_nan() || (norm - 1.0).abs() > QUATERNION_TOLERANCE {
                    diagnostics.push(bad_pose(
                        k,
                        &m.id,
                        "orientation",
                        format!("has length {norm}, not 1"),
                    ));
                    continue;
                }
                // q and −q are one rotation: the spec writes w ≥ 0.
                let sign = if q[3] < 0.0 { -1.0 } else { 1.0 };
                Some(Pose {
                    centre,
                    orientation: q.map(|c| sign * c / norm),
                })
            }
            _ => {
                diagnostics.push(bad_pose(
                    k,
                    &m.id,
                    if m.position.is_some() {
                        "orientation"
                    } else {
                        "position"
                    },
                    "is missing: a measured pose has both".into(),
                ));
                continue;
            }
        };
        laid[u] = Some(pose);
    }
    let count = layout.courses.len();
    let mut tops = vec![None; count];
    for (k, c) in as_built.courses.iter().enumerate() {
        let i = c.course as usize;
        if i >= count {
            diagnostics.push(
                Diagnostic::error(
                    Code::E0803,
                    None,
                    format!("courses[{k}]: the spec has no course {i}"),
                )
                .with_hint(format!("the wall's courses are 0 to {}", count.saturating_sub(1))),
            );
            continue;
        }
        if tops[i].is_some() {
            diagnostics.push(
                Diagnostic::error(
                    Code::E0803,
                    None,
                    format!("courses[{k}]: course {i} is listed twice"),
                )
                .with_hint("give each course's top once"),
            );
            continue;
        }
        let origin = frame.origin();
        let top = frame.point_to_local([origin[0], origin[1], c.top * 1000.0])[2];
        let off = (top - layout.courses[i].z_max).abs();
        if off.is_nan() || off > MAX_DEVIATION_MM {
            diagnostics.push(
                Diagnostic::error(
                    Code::E0805,
                    None,
                    format!(
                        "courses[{k}].top: course {i}'s top is measured {} from its plan, more than {}",
                        if off.is_finite() {
                            in_message(off)
                        } else {
                            "infinitely far".into()
                        },
                        in_message(MAX_DEVIATION_MM)
                    ),
                )
                .with_hint("the top is world z in metres, in the spec's frame"),
            );
            continue;
        }
        tops[i] = Some(top);
    }
    // What is built rests on what is built.
    let mut open = 0;
    for unit in layout
        .units
        .iter()
        .enumerate()
        .filter(|(u, _)| laid[*u].is_some())
        .map(|(_, unit)| unit)
    {
        for &s in &layout.supports[unit.supports.start as usize..unit.supports.end as usize] {
            if laid[s as usize].is_none() {
                open += 1;
                if open <= SHOWN {
                    let (built, under) = (id(unit), id(&layout.units[s as usize]));
                    diagnostics.push(
                        Diagnostic::error(
                            Code::E0804,
                            None,
                            format!("{built} is listed as built, but {under}, which carries it, is not"),
                        )
                        .with_hint(format!(
                            "list {under} too (`{{\"id\": \"{under}\"}}` if it was laid as planned)"
                        )),
                    );
                }
            }
        }
    }
    (diagnostics.len() == errors).then_some((laid, tops))
}

fn unknown_id_hint(layout: &WallLayout, id: &str) -> String {
    let course = id
        .strip_prefix('c')
        .and_then(|rest| rest.split_once('u'))
        .and_then(|(c, _)| c.parse::<usize>().ok());
    match course.and_then(|c| layout.courses.get(c).map(|k| (c, k))) {
        Some((c, k)) => format!(
            "course {c} has units c{c}u0 to c{c}u{}",
            (k.units.end - k.units.start).saturating_sub(1)
        ),
        None => format!(
            "ids are c{{course}}u{{index}} as the spec's `units` name them; the wall's courses are 0 to {}",
            layout.courses.len().saturating_sub(1)
        ),
    }
}

fn bad_pose(k: usize, id: &str, field: &str, problem: String) -> Diagnostic {
    Diagnostic::error(Code::E0805, None, format!("units[{k}].{field} ({id}) {problem}"))
        .with_hint("a pose is `position` (world, metres) and `orientation` (a unit quaternion x, y, z, w) in the spec's frame; leave both out for a unit laid as planned")
}

/// Centres `u`'s planned box at `centre`.
fn place(u: &mut Unit, centre: [f64; 3]) {
    for (axis, c) in [&mut u.x, &mut u.y, &mut u.z].into_iter().zip(centre) {
        let half = (axis[1] - axis[0]) / 2.0;
        *axis = [c - half, c + half];
    }
}

/// The gauge rod after the measurements: moves each course's band and the units of it that have
/// no measured pose (laid as planned, they lie on its measured band); returns the largest shift
/// of such a unit (mm), for the report.
fn gauge(
    layout: &mut WallLayout,
    rules: &AsmRep,
    laid: &Laid,
    tops: &[Option<f64>],
    diagnostics: &mut Vec<Diagnostic>,
) -> f64 {
    let gauge = &rules.layout.gauge;
    let (range, tolerance) = (gauge.bed_joint_range, gauge.tolerance);
    let (mut planned_below, mut top_below, mut residual) = (0.0, 0.0, 0.0f64);
    let mut raised = 0.0f64;
    let mut reported = false;
    for (c, top_given) in tops.iter().enumerate() {
        let course = &layout.courses[c];
        let (z0, z1) = (course.z_min, course.z_max);
        let units = course.units.start as usize..course.units.end as usize;
        let measured_tops: Vec<f64> = units
            .clone()
            .filter(|&u| layout.units[u].kind != UnitKind::Lintel)
            .filter_map(|u| {
                laid[u]
                    .flatten()
                    .map(|p| p.centre[2] + (layout.units[u].z[1] - layout.units[u].z[0]) / 2.0)
            })
            .collect();
        let measured = top_given.or_else(|| {
            (!measured_tops.is_empty())
                .then(|| measured_tops.iter().sum::<f64>() / measured_tops.len() as f64)
        });
        let top = match measured {
            Some(top) => top,
            None if units.clone().any(|u| laid[u].is_some()) => z1,
            None => {
                // The bed joint takes back what it can of the residual, inside its range (a
                // joint outside it already is not made worse).
                let joint = z0 - planned_below;
                let wanted = joint - residual;
                let bed = if residual > 0.0 {
                    wanted.max(range.min.min(joint))
                } else {
                    wanted.min(range.max.max(joint))
                };
                top_below + bed + (z1 - z0)
            }
        };
        residual = top - z1;
        // A course with built units is where it was measured: only planned lines are re-planned.
        let planned = !units.clone().any(|u| laid[u].is_some());
        let worse = carried_lines(layout, rules, c)
            .into_iter()
            .find(|line| line.outside(line.planned + residual) > line.outside(line.planned) + EPS);
        if let Some(line) = worse.filter(|_| planned && !reported) {
            reported = true;
            diagnostics.push(
                Diagnostic::error(
                    Code::E0806,
                    None,
                    format!(
                        "course {c} is {} {} against the gauge rod at {}, which it then meets {} off, more than the rules allow there (the tolerance {}): the bed joints below it, inside {} .. {}, cannot bring it back",
                        in_message(residual.abs()),
                        if residual > 0.0 { "high" } else { "low" },
                        line.what,
                        in_message((line.planned + residual).abs()),
                        in_message(tolerance),
                        in_message(range.min),
                        in_message(range.max),
                    ),
                )
                .with_hint("check the measured course heights; a course this far off needs a levelling course cut by hand"),
            );
        }
        if residual != 0.0 {
            let course = &mut layout.courses[c];
            course.z_min += residual;
            course.z_max += residual;
            for u in units {
                if laid[u].flatten().is_none() {
                    raised = raised.max(residual.abs());
                    let unit = &mut layout.units[u];
                    unit.z = [unit.z[0] + residual, unit.z[1] + residual];
                }
            }
        }
        (planned_below, top_below) = (z1, top);
    }
    raised
}

/// A course line that carries something, as far as the verifier allows it from what it
/// carries.
struct Carried {
    what: String,
    /// The line's planned height over what it carries (mm; negative below it).
    planned: f64,
    /// How far below and above what it carries the line may be.
    below: f64,
    above: f64,
}

impl Carried {
    /// How far a line `off` over what it carries is outside the allowed range.
    fn outside(&self, off: f64) -> f64 {
        (off - self.above).max(-self.below - off).max(0.0)
    }
}

/// What course `c`'s lines carry: a head at its bottom, a lintel starting in it, a sill at its
/// top, the wall's closed top. The course must not lie in an opening by more than the gauge
/// tolerance, nor leave more than a bed joint and the tolerance under a sill, over a head or at
/// the top.
fn carried_lines(layout: &WallLayout, rules: &AsmRep, c: usize) -> Vec<Carried> {
    let course = &layout.courses[c];
    let gauge = &rules.layout.gauge;
    let (tolerance, widest) = (gauge.tolerance, gauge.bed_joint_range.max + gauge.tolerance);
    let near = |a: f64, b: f64| (a - b).abs() <= tolerance + EPS;
    // A bottom line may be the tolerance into the opening under it, a bed joint and it over it;
    // a top line the other way round.
    let bottom = |what: String, planned: f64| Carried {
        what,
        planned,
        below: tolerance,
        above: widest,
    };
    let top = |what: String, planned: f64| Carried {
        what,
        planned,
        below: widest,
        above: tolerance,
    };
    let mut lines: Vec<Carried> = layout
        .openings
        .iter()
        .filter(|o| near(o.z_max, course.z_min))
        .map(|o| {
            bottom(
                format!("its bottom, the head of opening {}", o.id),
                course.z_min - o.z_max,
            )
        })
        .collect();
    let units = &layout.units[course.units.start as usize..course.units.end as usize];
    for u in units.iter().filter(|u| u.kind == UnitKind::Lintel) {
        for &o in &layout.lintel_openings[u.openings.start as usize..u.openings.end as usize] {
            let o = &layout.openings[o as usize];
            let what = format!(
                "its bottom, where lintel {} bears on the head of opening {}",
                id(u),
                o.id
            );
            lines.push(bottom(what, u.z[0] - o.z_max));
        }
    }
    lines.extend(
        layout
            .openings
            .iter()
            .filter(|o| near(o.z_min, course.z_max))
            .map(|o| {
                top(
                    format!("its top, the sill of opening {}", o.id),
                    course.z_max - o.z_min,
                )
            }),
    );
    if c + 1 == layout.courses.len() && gauge.top == Top::Closed {
        lines.push(top(
            "its top, the wall's top".into(),
            course.z_max - layout.height,
        ));
    }
    lines
}

/// What moved, for the report.
#[derive(Default)]
struct Moved {
    units: usize,
    recut: usize,
    most: f64,
}

impl Moved {
    fn report(&self, laid: &Laid, raised: f64) -> Option<Diagnostic> {
        if self.units == 0 && raised <= EPS {
            return None;
        }
        let built = laid.iter().filter(|l| l.is_some()).count();
        Some(Diagnostic::warning(
            Code::W0821,
            None,
            format!(
                "re-planned around {built} built units: {} planned units moved along the wall (at most {}), {} re-cut; courses brought back to the gauge rod by up to {}",
                self.units,
                in_message(self.most),
                self.recut,
                in_message(raised)
            ),
        ))
    }
}

/// The rows of `units` (a course's): the y-extents that hold no other unit's.
fn rows(units: &[Unit]) -> Vec<[f64; 2]> {
    let mut extents: Vec<[f64; 2]> = units
        .iter()
        .filter(|u| u.kind != UnitKind::Lintel)
        .map(|u| u.y)
        .collect();
    extents.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    extents.dedup();
    let holds = |a: &[f64; 2], b: &[f64; 2]| a != b && a[0] <= b[0] + EPS && b[1] <= a[1] + EPS;
    extents
        .iter()
        .filter(|a| !extents.iter().any(|b| holds(a, b)))
        .copied()
        .collect()
}

/// Moves and re-cuts the planned units of every row beside the built ones (step 4 of the module
/// doc). `plan` is the layout as compiled.
fn along(
    layout: &mut WallLayout,
    rules: &AsmRep,
    plan: &[Unit],
    laid: &Laid,
    moved: &mut Moved,
    diagnostics: &mut Vec<Diagnostic>,
) {
    let joints = rules.layout.edge.joint_range;
    for c in 0..layout.courses.len() {
        let range = layout.courses[c].units.start as usize..layout.courses[c].units.end as usize;
        if !range.clone().any(|u| laid[u].flatten().is_some()) {
            continue;
        }
        let rows = rows(&plan[range.clone()]);
        let in_row = |u: usize, r: &[f64; 2]| plan[u].y[0] < r[1] - EPS && r[0] < plan[u].y[1] - EPS;
        for row in &rows {
            let members: Vec<usize> = range.clone().filter(|&u| in_row(u, row)).collect();
            // Fixed: built, or through several rows (another row holds it), or a lintel.
            let fixed = |u: usize| {
                laid[u].is_some()
                    || plan[u].kind == UnitKind::Lintel
                    || rows.iter().filter(|r| in_row(u, r)).count() > 1
            };
            // Chains of pieces joined by head joints; a wider gap is a stopped end.
            for chain in members.chunk_by(|&a, &b| plan[b].x[0] - plan[a].x[1] <= joints.max + EPS) {
                let mut left = None;
                let mut start = 0;
                for (k, &u) in chain.iter().enumerate() {
                    if fixed(u) {
                        let run = Run {
                            left,
                            pieces: &chain[start..k],
                            right: Some(u),
                        };
                        run.absorb(layout, rules, (plan, laid), moved, diagnostics);
                        left = Some(u);
                        start = k + 1;
                    }
                }
                let run = Run {
                    left,
                    pieces: &chain[start..],
                    right: None,
                };
                run.absorb(layout, rules, (plan, laid), moved, diagnostics);
            }
        }
    }
}

/// Planned pieces of a row between two fixed pieces or a fixed piece and a stopped end (`None`).
struct Run<'a> {
    left: Option<usize>,
    pieces: &'a [usize],
    right: Option<usize>,
}

impl Run<'_> {
    fn absorb(
        &self,
        layout: &mut WallLayout,
        rules: &AsmRep,
        (plan, laid): (&[Unit], &Laid),
        moved: &mut Moved,
        diagnostics: &mut Vec<Diagnostic>,
    ) {
        let units = &layout.units;
        let dl = self.left.map_or(0.0, |u| units[u].x[1] - plan[u].x[1]);
        let dr = self.right.map_or(0.0, |u| units[u].x[0] - plan[u].x[0]);
        // Between two built units nothing is planned: the joint is as built, for verify to judge
        // within its tolerance.
        let built = |u: Option<usize>| u.is_some_and(|u| laid[u].is_some());
        if (dl.abs() <= EPS && dr.abs() <= EPS)
            || (self.pieces.is_empty()
                && (self.left.is_none() || self.right.is_none() || (built(self.left) && built(self.right))))
        {
            return;
        }
        let seq: Vec<usize> = self
            .left
            .into_iter()
            .chain(self.pieces.iter().copied())
            .chain(self.right)
            .collect();
        let mut widths: Vec<f64> = seq
            .windows(2)
            .map(|p| plan[p[1]].x[0] - plan[p[0]].x[1])
            .collect();
        let range = rules.layout.edge.joint_range;
        let n = widths.len();
        // A built unit moved right narrows the space after it, one moved left widens it.
        let left_over = sweep(&mut widths, 0..n, -dl, (range.min, range.max))
            + sweep(&mut widths, (0..n).rev(), dr, (range.min, range.max));
        let mut lengths: Vec<f64> = self.pieces.iter().map(|&u| plan[u].x[1] - plan[u].x[0]).collect();
        let mut recut = None;
        if left_over.abs() > EPS {
            let at = match (self.left, self.right, self.pieces.len()) {
                (_, _, 0) => None,
                (None, _, _) => Some(0),
                (_, None, k) => Some(k - 1),
                (_, _, 1) => Some(0),
                _ => None,
            };
            let fits = at.and_then(|i| {
                let u = &plan[self.pieces[i]];
                let whole = match u.facing {
                    Facing::Stretcher => rules.block.length,
                    Facing::Header => rules.block.width,
                };
                let length = lengths[i] + left_over;
                (length >= rules.layout.edge.min_cut - EPS && length <= whole + EPS).then_some((i, length))
            });
            match fits {
                Some((i, length)) => {
                    lengths[i] = length;
                    recut = Some(i);
                }
                None => {
                    diagnostics.push(self.cannot_absorb(
                        plan,
                        rules,
                        (dr - dl, dr - dl - left_over),
                        at.map(|i| lengths[i] + left_over),
                    ));
                    return;
                }
            }
        }
        let mut x = match self.left {
            Some(u) => layout.units[u].x[1],
            None => plan[self.pieces[0]].x[0],
        };
        let mut joint = widths.iter();
        if self.left.is_some() {
            x += joint.next().copied().unwrap_or(0.0);
        }
        for (i, &u) in self.pieces.iter().enumerate() {
            let unit = &mut layout.units[u];
            unit.x = [x, x + lengths[i]];
            x = unit.x[1] + joint.next().copied().unwrap_or(0.0);
            let shift = (unit.x[0] - plan[u].x[0])
                .abs()
                .max((unit.x[1] - plan[u].x[1]).abs());
            if shift > EPS {
                moved.units += 1;
                moved.most = moved.most.max(shift);
            }
            if recut == Some(i) {
                unit.kind = UnitKind::Cut;
                unit.cut = Some(leaves::cut_of(rules, unit.facing, lengths[i]));
                moved.recut += 1;
            }
        }
    }

    /// E0807 for `wanted` mm more room than planned (less when negative), of which the joints
    /// took `taken`, and the length a re-cut would have needed.
    fn cannot_absorb(
        &self,
        plan: &[Unit],
        rules: &AsmRep,
        (wanted, taken): (f64, f64),
        recut: Option<f64>,
    ) -> Diagnostic {
        let ids =
            |us: &mut dyn Iterator<Item = usize>| us.map(|u| id(&plan[u])).collect::<Vec<_>>().join(", ");
        let fixed = ids(&mut self.left.into_iter().chain(self.right));
        let between = match self.pieces {
            [] => "the joint between them".to_string(),
            p => ids(&mut p.iter().copied()),
        };
        let edge = &rules.layout.edge;
        let cut = match recut {
            Some(length) => format!(
                ", and a re-cut to {} is outside {} .. a whole unit",
                in_message(length),
                in_message(edge.min_cut)
            ),
            None => ", and no single unit there can be re-cut".into(),
        };
        Diagnostic::error(
            Code::E0807,
            None,
            format!(
                "course {}: {fixed} as built leave {} {} than planned for {between}: the head joints, inside {} .. {}, take {} of it{cut}",
                plan[self.pieces.first().or(self.left.as_ref()).copied().unwrap_or_default()].course,
                in_message(wanted.abs()),
                if wanted > 0.0 { "more" } else { "less" },
                in_message(edge.joint_range.min),
                in_message(edge.joint_range.max),
                in_message(taken.abs()),
            ),
        )
        .with_hint("measure these units again; if they are where they were measured, cut the unit between them by hand")
    }
}

/// Changes the joint `widths` in `order` by `want` in all, each inside `lo .. hi` (a joint outside
/// already is not made worse); returns what they could not take.
fn sweep(widths: &mut [f64], order: impl Iterator<Item = usize>, mut want: f64, (lo, hi): (f64, f64)) -> f64 {
    for t in order {
        if want.abs() <= EPS {
            break;
        }
        let w = &mut widths[t];
        let take = if want > 0.0 {
            want.min((hi - *w).max(0.0))
        } else {
            want.max(-(*w - lo).max(0.0))
        };
        *w += take;
        want -= take;
    }
    want
}

/// Supports found again, the built units marked, and the sequence: built first, then planned,
/// each in the planned order (where moved units' supports allow), with what it asks.
fn finish(layout: &mut WallLayout, rules: &AsmRep, laid: &Laid) {
    compile::fill_supports(&layout.courses, &mut layout.units, &mut layout.supports);
    layout.built = laid
        .iter()
        .enumerate()
        .filter_map(|(u, l)| {
            l.map(|pose| Built {
                unit: u as u32,
                orientation: pose.map(|p| p.orientation),
            })
        })
        .collect();
    let (mut wanted, planned): (Vec<u32>, Vec<u32>) =
        layout.sequence.iter().partition(|&&u| laid[u as usize].is_some());
    wanted.extend(planned);
    layout.sequence.clear();
    layout.laying = sequence::reorder(
        &rules.sequence,
        (&layout.courses, &layout.units, &layout.supports),
        &wanted,
        &mut layout.sequence,
    );
}
