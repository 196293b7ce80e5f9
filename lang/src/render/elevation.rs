//! The wall elevation (the paper's Figure 3) as SVG: every unit to scale in the wall's (x, z)
//! plane, cut units in red (lighter in a levelling course, which a marker left of the wall
//! names), lintels in grey with a dark outline, units measured as built (a re-planned spec)
//! hatched in blue, each labelled with its place in the laying sequence; the openings, the layout line, the wall's dimensions and a legend with bond,
//! layout and counts. A clipped top (a gable, a sloped top) is drawn as its raking line over the
//! wall's box, and a unit cut to it (a raked unit) as the part of its face the cut keeps. In a
//! building, the stretches another wall lays in its courses (a bonded corner's quoins) are
//! hatched, and the wall ties of a butt joint marked in their bed joints.
//!
//! Drawn from a [`TaskSpec`] alone, so any spec can be drawn. One SVG user unit is one
//! millimetre of wall; coordinates are printed with one decimal, so the output is deterministic.

use super::escape;
use crate::asmrep::{Align, Anchor, Mode};
use crate::compile::{clip, Cut};
use crate::format_length::{figure_on_drawing, on_drawing, svg_number};
use crate::spec::{SpecCourseKind, SpecKind, SpecUnit, TaskSpec};
use crate::syntax::format::enum_text;
use std::fmt::Write as _;

const MARGIN: f64 = 300.0;
const LEGEND_HEIGHT: f64 = 420.0;
const FONT: f64 = 24.0;
/// Width of the marker left of a levelling course, mm.
const LEVELLING_MARK: f64 = 40.0;
// The unit colours, shared with the 3D view (`asmc view`).
pub const WHOLE_FILL: &str = "#e9d3b0";
pub const CUT_FILL: &str = "#e04a3a";
/// A levelling course's units are cut to height: a lighter red than units cut to length.
pub const LEVELLING_FILL: &str = "#f2b0a6";
pub const LINTEL_FILL: &str = "#9a9a9a";
/// Units measured as built (a re-planned spec) are hatched over their kind's fill.
const BUILT_HATCH: &str = "built-hatch";
const BUILT_FILL: &str = "url(#built-hatch)";
pub const BUILT_STROKE: &str = "#1d3f8a";
/// Another wall's units in this wall's courses (a bonded junction), and wall ties.
const JOIN_HATCH: &str = "join-hatch";
const JOIN_FILL: &str = "url(#join-hatch)";
const JOIN_STROKE: &str = "#7a5a2e";
/// How far a wall tie's mark reaches into the wall from its end, mm.
const TIE_MARK: f64 = 150.0;

/// A coordinate in wall millimetres, to 0.1 mm.
fn n(v: f64) -> String {
    svg_number(v, 1)
}

/// An elevation polygon (x, z) as SVG `points`, z drawn at `y(z)`.
fn points(polygon: &[clip::Point], y: impl Fn(f64) -> f64) -> String {
    let pairs: Vec<String> = polygon
        .iter()
        .map(|p| format!("{},{}", n(p[0]), n(y(p[1]))))
        .collect();
    pairs.join(" ")
}

fn align_name(align: Align) -> &'static str {
    match align {
        Align::WallCenter => "wall_center",
        Align::OpeningCenter => "opening_center",
        Align::FinishFace => "finish_face",
    }
}

fn anchor_name(anchor: Anchor) -> &'static str {
    match anchor {
        Anchor::UnitCenter => "unit_center",
        Anchor::UnitEdge => "unit_edge",
        Anchor::JointCenter => "joint_center",
    }
}

fn mode_name(mode: Mode) -> &'static str {
    match mode {
        Mode::Grid => "grid",
        Mode::Linear => "linear",
    }
}

pub fn elevation_svg(spec: &TaskSpec) -> String {
    let m = |metres: f64| metres * 1000.0;
    let (length, height) = (m(spec.wall.length), m(spec.wall.height));
    // SVG y grows downwards: a wall-local z is drawn at y = height − z.
    let y = |z: f64| height - z;
    let (width_total, height_total) = (length + 2.0 * MARGIN, height + 2.0 * MARGIN + LEGEND_HEIGHT);
    let mut s = String::with_capacity(256 + spec.units.len() * 200);
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="{} {} {} {}" width="{}" height="{}" font-family="sans-serif">"#,
        n(-MARGIN),
        n(-MARGIN),
        n(width_total),
        n(height_total),
        n(width_total / 5.0),
        n(height_total / 5.0)
    );
    let _ = writeln!(s, "<title>wall {} elevation</title>", escape(&spec.wall.id));
    let _ = writeln!(
        s,
        r##"<rect x="0" y="0" width="{}" height="{}" fill="#f6f6f6" stroke="#333" stroke-width="4"/>"##,
        n(length),
        n(height)
    );
    let clips: Vec<_> = spec.wall.clips.iter().map(|p| spec.wall.local_plane(p)).collect();
    if !clips.is_empty() {
        let outline = clip::outline(&clips, length, m(spec.wall.thickness), height);
        let _ = writeln!(
            s,
            r##"<polygon id="clipped-top" points="{}" fill="none" stroke="#333" stroke-width="6" stroke-dasharray="30 12"><title>the wall's clipped top</title></polygon>"##,
            points(&outline, y)
        );
    }

    let _ = writeln!(s, r#"<g id="openings">"#);
    for o in &spec.wall.openings {
        let (x0, x1, z0, z1) = (m(o.x_min), m(o.x_max), m(o.z_min), m(o.z_max));
        let _ = writeln!(
            s,
            r##"<rect x="{}" y="{}" width="{}" height="{}" fill="#cfe3f5" stroke="#2a6bb0" stroke-width="4"/><line x1="{}" y1="{}" x2="{}" y2="{}" stroke="#2a6bb0" stroke-width="2"/><line x1="{}" y1="{}" x2="{}" y2="{}" stroke="#2a6bb0" stroke-width="2"/><text x="{}" y="{}" font-size="{}" text-anchor="middle" fill="#2a6bb0">{}</text>"##,
            n(x0),
            n(y(z1)),
            n(x1 - x0),
            n(z1 - z0),
            n(x0),
            n(y(z1)),
            n(x1),
            n(y(z0)),
            n(x0),
            n(y(z0)),
            n(x1),
            n(y(z1)),
            n((x0 + x1) / 2.0),
            n(y((z0 + z1) / 2.0) - 2.0 * FONT),
            n(FONT * 1.5),
            escape(&o.id)
        );
    }
    let _ = writeln!(s, "</g>");

    joins_and_ties(&mut s, spec, y);

    let any_built = spec.units.iter().any(|u| u.status.is_some());
    if any_built {
        let _ = writeln!(
            s,
            r#"<defs><pattern id="{BUILT_HATCH}" width="24" height="24" patternUnits="userSpaceOnUse" patternTransform="rotate(45)"><line x1="0" y1="0" x2="0" y2="24" stroke="{BUILT_STROKE}" stroke-width="6"/></pattern></defs>"#
        );
    }
    let mut step = std::collections::HashMap::with_capacity(spec.sequence.len());
    for (i, id) in spec.sequence.iter().enumerate() {
        step.insert(id.as_str(), i + 1);
    }
    let _ = writeln!(
        s,
        r##"<g id="units" stroke="#444" stroke-width="1.5" font-size="{}" text-anchor="middle">"##,
        n(FONT)
    );
    let levelling = levelling_courses(spec);
    // Seen from the face at y = 0: a leaf behind is drawn first, so the face's units are on top.
    let mut units: Vec<&SpecUnit> = spec.units.iter().collect();
    units.sort_by(|a, b| b.local.y_min.total_cmp(&a.local.y_min));
    for u in units {
        let l = &u.local;
        let (x0, x1, z0, z1) = (m(l.x_min), m(l.x_max), m(l.z_min), m(l.z_max));
        let in_levelling = levelling.get(u.course as usize).copied().unwrap_or(false);
        let (fill, outline) = match u.kind {
            SpecKind::Whole => (WHOLE_FILL, ""),
            SpecKind::Cut if in_levelling => (LEVELLING_FILL, ""),
            SpecKind::Cut => (CUT_FILL, ""),
            SpecKind::Lintel => (LINTEL_FILL, r##" stroke="#222" stroke-width="4""##),
        };
        if u.cut_planes.is_empty() {
            let _ = write!(
                s,
                r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{fill}"{outline}><title>{}</title></rect>"#,
                n(x0),
                n(y(z1)),
                n(x1 - x0),
                n(z1 - z0),
                escape(&unit_title(u))
            );
        } else {
            // The face seen, at its y_min, as its raking cuts leave it.
            let planes: Vec<_> = u.cut_planes.iter().map(|p| spec.wall.local_plane(p)).collect();
            let kept =
                clip::cut_rectangle(&planes.iter().collect::<Vec<_>>(), [x0, x1], m(l.y_min), [z0, z1]);
            let _ = write!(
                s,
                r#"<polygon points="{}" fill="{fill}"{outline}><title>{}</title></polygon>"#,
                points(&kept, y),
                escape(&unit_title(u))
            );
        }
        if u.status.is_some() {
            let _ = write!(
                s,
                r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{BUILT_FILL}" stroke="{BUILT_STROKE}" stroke-width="3"/>"#,
                n(x0),
                n(y(z1)),
                n(x1 - x0),
                n(z1 - z0)
            );
        }
        if let Some(k) = step.get(u.id.as_str()) {
            let _ = write!(
                s,
                r#"<text x="{}" y="{}" stroke="none">{k}</text>"#,
                n((x0 + x1) / 2.0),
                n(y((z0 + z1) / 2.0) + FONT * 0.35)
            );
        }
        s.push('\n');
    }
    let _ = writeln!(s, "</g>");

    // Levelling units are cut like others; the marker says which courses they make up and how
    // high those are.
    let _ = writeln!(
        s,
        r##"<g id="levelling" stroke="#444" stroke-width="1.5" fill="{LEVELLING_FILL}">"##
    );
    for c in spec
        .courses
        .iter()
        .filter(|c| c.kind == SpecCourseKind::Levelling)
    {
        let (z0, z1) = (m(c.z_min), m(c.z_max));
        let _ = writeln!(
            s,
            r#"<rect x="{}" y="{}" width="{}" height="{}"><title>levelling course {}</title></rect>"#,
            n(-LEVELLING_MARK - 10.0),
            n(y(z1)),
            n(LEVELLING_MARK),
            n(z1 - z0),
            on_drawing(z1 - z0)
        );
    }
    let _ = writeln!(s, "</g>");

    let line = m(spec.wall.layout_line_x);
    let _ = writeln!(
        s,
        r##"<g id="layout-line"><line x1="{x}" y1="{}" x2="{x}" y2="{}" stroke="#1a8f3c" stroke-width="5" stroke-dasharray="40 20"/><text x="{x}" y="{}" font-size="{}" text-anchor="middle" fill="#1a8f3c">layout line x = {} mm</text></g>"##,
        n(-60.0),
        n(height + 60.0),
        n(-80.0),
        n(FONT * 1.5),
        n(line),
        x = n(line)
    );

    dimensions(&mut s, length, height);
    legend(&mut s, spec, length, height);
    s.push_str("</svg>\n");
    s
}

/// Where another wall of the building lays its units in this wall's courses (a bonded
/// junction's shared square, `wall.joins`): hatched in each course it takes, so the alternate
/// courses of a quoin do not read as holes; and the wall ties of a butt joint (`wall.ties`) as
/// short marks in their bed joints.
fn joins_and_ties(s: &mut String, spec: &TaskSpec, y: impl Fn(f64) -> f64) {
    let m = |metres: f64| metres * 1000.0;
    let (joins, ties) = (&spec.wall.joins, &spec.wall.ties);
    if joins.is_empty() && ties.is_empty() {
        return;
    }
    let _ = writeln!(
        s,
        r##"<defs><pattern id="{JOIN_HATCH}" width="30" height="30" patternUnits="userSpaceOnUse" patternTransform="rotate(-45)"><rect width="30" height="30" fill="#ffffff"/><line x1="0" y1="0" x2="0" y2="30" stroke="{JOIN_STROKE}" stroke-width="5"/></pattern></defs>"##
    );
    let _ = writeln!(s, r##"<g id="joins" stroke="{JOIN_STROKE}" stroke-width="1.5">"##);
    for join in joins {
        for course in spec.courses.iter().filter(|c| join.holds(c.index)) {
            let (x0, x1, z0, z1) = (m(join.x_min), m(join.x_max), m(course.z_min), m(course.z_max));
            let _ = write!(
                s,
                r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{JOIN_FILL}"><title>course {}: wall {}'s units</title></rect>"#,
                n(x0),
                n(y(z1)),
                n(x1 - x0),
                n(z1 - z0),
                course.index,
                escape(&join.with)
            );
        }
    }
    let _ = writeln!(s, "</g>");
    let _ = writeln!(s, r##"<g id="ties" stroke="{JOIN_STROKE}" stroke-width="12">"##);
    for tie in ties {
        let (x, z) = (m(tie.x), m(tie.z));
        // Into the wall from its end, as the tie lies in the bed joint.
        let inwards = if x < m(spec.wall.length) / 2.0 { 1.0 } else { -1.0 };
        let _ = write!(
            s,
            r#"<line x1="{}" y1="{}" x2="{}" y2="{}"><title>wall tie to wall {} at {}</title></line>"#,
            n(x),
            n(y(z)),
            n(x + inwards * TIE_MARK),
            n(y(z)),
            escape(&tie.with),
            on_drawing(z)
        );
    }
    let _ = writeln!(s, "</g>");
}

/// Whether each course (by index) is a levelling course.
fn levelling_courses(spec: &TaskSpec) -> Vec<bool> {
    let mut levelling = vec![false; spec.courses.len()];
    for c in &spec.courses {
        if let Some(slot) = levelling.get_mut(c.index as usize) {
            *slot = c.kind == SpecCourseKind::Levelling;
        }
    }
    levelling
}

/// `c0u3 cut 145 mm`; a lintel names what it spans: `c12u3 lintel 1450 mm over W1`.
fn unit_title(u: &SpecUnit) -> String {
    // The length on the face: a header shows its width, a closer what it was cut to.
    let along = (u.local.x_max - u.local.x_min) * 1000.0;
    let mut title = format!("{} {} {}", u.id, u.kind.name(), on_drawing(along));
    if u.status.is_some() {
        title.push_str(" built (measured)");
    }
    if let Some(cut) = u.cut.filter(|c| !matches!(c, Cut::Length | Cut::Height)) {
        title = format!("{title} {}", cut.name().replace('_', " "));
    }
    if u.openings.is_empty() {
        title
    } else {
        format!("{title} over {}", u.openings.join(" and "))
    }
}

/// Dimension lines: the length under the wall, the height to its left.
fn dimensions(s: &mut String, length: f64, height: f64) {
    let below = height + 140.0;
    let left = -140.0;
    let _ = writeln!(
        s,
        r##"<g id="dimensions" stroke="#333" stroke-width="2" font-size="{f}" fill="#333"><line x1="0" y1="{b}" x2="{l}" y2="{b}"/><line x1="0" y1="{t0}" x2="0" y2="{t1}"/><line x1="{l}" y1="{t0}" x2="{l}" y2="{t1}"/><text x="{lm}" y="{bt}" text-anchor="middle" stroke="none">{l} mm</text><line x1="{left}" y1="0" x2="{left}" y2="{h}"/><line x1="{u0}" y1="0" x2="{u1}" y2="0"/><line x1="{u0}" y1="{h}" x2="{u1}" y2="{h}"/><text x="{lt}" y="{hm}" text-anchor="middle" stroke="none" transform="rotate(-90 {lt} {hm})">{h} mm</text></g>"##,
        f = n(FONT * 1.5),
        b = n(below),
        l = n(length),
        t0 = n(below - 25.0),
        t1 = n(below + 25.0),
        lm = n(length / 2.0),
        bt = n(below + 60.0),
        left = n(left),
        h = n(height),
        u0 = n(left - 25.0),
        u1 = n(left + 25.0),
        lt = n(left - 30.0),
        hm = n(height / 2.0),
    );
}

fn legend(s: &mut String, spec: &TaskSpec, length: f64, height: f64) {
    let r = &spec.asmrep;
    let g = &r.layout.gauge;
    // A stack bond's head joints line up by design: it has no overlap.
    let overlap = if r.pattern.bond.keeps_overlap() {
        format!(", overlap {} mm", figure_on_drawing(r.pattern.overlap))
    } else {
        String::new()
    };
    let count = |kind: SpecKind| spec.units.iter().filter(|u| u.kind == kind).count();
    let (whole, cut, lintels) = (
        count(SpecKind::Whole),
        count(SpecKind::Cut),
        count(SpecKind::Lintel),
    );
    let courses = spec.units.iter().map(|u| u.course).max().map_or(0, |c| c + 1);
    let levelling = spec
        .courses
        .iter()
        .filter(|c| c.kind == SpecCourseKind::Levelling)
        .count();
    let mut layout = format!(
        "layout: {}, anchor {}, {} mode, shift {} mm",
        align_name(r.layout.align),
        anchor_name(r.layout.anchor),
        mode_name(r.layout.mode),
        figure_on_drawing(r.layout.shift)
    );
    if let Some(opening) = &r.layout.opening {
        let _ = write!(layout, ", opening {opening}");
    }
    let lines = [
        format!(
            "wall {} — {} × {} × {} mm",
            spec.wall.id,
            figure_on_drawing(length),
            figure_on_drawing(height),
            figure_on_drawing(spec.wall.thickness * 1000.0)
        ),
        format!(
            "bond: {} ({}{overlap}), unit {} × {} × {} mm, head joint {} mm, bed joint {} mm",
            r.pattern.bond.name(),
            // A bond with headers is its courses; the offset is a stretcher bond's.
            match r.pattern.courses.len() {
                0 => format!("offset {}", r.pattern.offset),
                n => format!("{n} courses"),
            },
            figure_on_drawing(r.block.length),
            figure_on_drawing(r.block.width),
            figure_on_drawing(r.block.height),
            figure_on_drawing(r.pattern.head_joint),
            figure_on_drawing(r.pattern.bed_joint)
        ),
        layout,
        format!(
            "edge: min cut {} mm, joints {} .. {} mm, absorb {} mm, narrow piers {}",
            figure_on_drawing(r.layout.edge.min_cut),
            figure_on_drawing(r.layout.edge.joint_range.min),
            figure_on_drawing(r.layout.edge.joint_range.max),
            figure_on_drawing(r.layout.edge.absorb),
            enum_text(&r.layout.edge.narrow_pier)
        ),
        format!(
            "gauge: bed joints {} .. {} mm, levelling at the {} (min {} mm), tolerance {} mm, top {}; lintels {} course(s), bearing {} mm",
            figure_on_drawing(g.bed_joint_range.min),
            figure_on_drawing(g.bed_joint_range.max),
            enum_text(&g.levelling),
            figure_on_drawing(g.levelling_min),
            figure_on_drawing(g.tolerance),
            enum_text(&g.top),
            r.lintel.courses,
            figure_on_drawing(r.lintel.bearing)
        ),
        format!(
            "{} units: {whole} whole, {cut} cut, {lintels} lintel(s), in {courses} courses ({levelling} levelling); numbers give the laying order",
            spec.units.len()
        ),
    ];
    let top = height + 260.0;
    let _ = writeln!(
        s,
        r##"<g id="legend" font-size="{}" fill="#222">"##,
        figure_on_drawing(FONT * 1.6)
    );
    let swatches = [
        (0.0, WHOLE_FILL, "#444", "whole"),
        (260.0, CUT_FILL, "#444", "cut"),
        (500.0, LEVELLING_FILL, "#444", "levelling course"),
        (980.0, LINTEL_FILL, "#222", "lintel"),
        (1260.0, "#cfe3f5", "#2a6bb0", "opening"),
    ];
    // Only a re-planned spec has built units to tell apart.
    let built = spec.units.iter().any(|u| u.status.is_some());
    // Then what only some specs have, each after the last.
    let optional = [
        (built, BUILT_FILL, BUILT_STROKE, "built (measured)", 460.0),
        (
            !spec.wall.joins.is_empty(),
            JOIN_FILL,
            JOIN_STROKE,
            "another wall's units",
            520.0,
        ),
        (
            !spec.wall.ties.is_empty(),
            JOIN_STROKE,
            JOIN_STROKE,
            "wall tie",
            300.0,
        ),
    ];
    let mut x = 1560.0;
    let mut placed = Vec::new();
    for (shown, fill, stroke, label, width) in optional {
        if shown {
            placed.push((x, fill, stroke, label));
            x += width;
        }
    }
    for (x, fill, stroke, label) in swatches.into_iter().chain(placed) {
        let _ = write!(
            s,
            r#"<rect x="{}" y="{}" width="60" height="36" fill="{fill}" stroke="{stroke}"/><text x="{}" y="{}">{label}</text>"#,
            n(x),
            n(top),
            n(x + 80.0),
            n(top + 30.0)
        );
    }
    s.push('\n');
    for (i, text) in lines.iter().enumerate() {
        let _ = writeln!(
            s,
            r#"<text x="0" y="{}">{}</text>"#,
            figure_on_drawing(top + 90.0 + i as f64 * 50.0),
            escape(text)
        );
    }
    let _ = writeln!(s, "</g>");
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A hand-made spec with a lintel over its opening, its base course cut to 50 mm as a
    /// levelling course (the compiler lays no lintels yet).
    fn wall_with_lintel_and_levelling() -> TaskSpec {
        let mut spec: TaskSpec = serde_json::from_str(include_str!(
            "../../../tests/verify/clean_wall_with_lintel/spec.json"
        ))
        .expect("the verify case parses");
        spec.courses[0].kind = SpecCourseKind::Levelling;
        spec.courses[0].z_max = 0.05;
        for u in spec.units.iter_mut().filter(|u| u.course == 0) {
            u.kind = SpecKind::Cut;
            u.size[2] = 0.05;
            u.local.z_max = 0.05;
        }
        spec
    }

    #[test]
    fn lintels_and_levelling_courses_are_drawn_titled_and_counted() {
        let svg = elevation_svg(&wall_with_lintel_and_levelling());
        assert!(
            svg.contains(r##"fill="#9a9a9a" stroke="#222" stroke-width="4"><title>c2u3 lintel 1000 mm over O-1</title>"##),
            "{svg}"
        );
        assert!(svg.contains("<title>levelling course 50 mm</title>"));
        assert!(svg.contains(&format!(
            r#"fill="{LEVELLING_FILL}"><title>c0u0 cut 240 mm</title>"#
        )));
        assert!(svg.contains(&format!(r#"fill="{CUT_FILL}"><title>c1u0 cut"#)));
        assert!(svg.contains(" 1 lintel(s), in 4 courses (1 levelling);"), "{svg}");
        insta::assert_snapshot!(svg);
    }

    #[test]
    fn another_walls_units_are_hatched_in_the_courses_it_takes_and_ties_are_marked() {
        let mut spec: TaskSpec = serde_json::from_str(include_str!(
            "../../../tests/verify/clean_wall_with_lintel/spec.json"
        ))
        .expect("the verify case parses");
        assert!(!elevation_svg(&spec).contains("another wall's units"));
        spec.wall.joins = vec![crate::spec::SpecJoin {
            with: "B".into(),
            x_min: 0.0,
            x_max: 0.125,
            courses: crate::spec::SpecCourses::Odd,
            below_course: None,
        }];
        spec.wall.ties = vec![crate::spec::SpecTie {
            with: "C".into(),
            x: spec.wall.length,
            z: 0.083,
        }];
        let svg = elevation_svg(&spec);
        let odd = spec.courses.iter().filter(|c| c.index % 2 == 1).count();
        assert!(odd > 0);
        assert_eq!(svg.matches("'s units</title>").count(), odd, "{svg}");
        for c in spec.courses.iter().filter(|c| c.index % 2 == 1) {
            assert!(svg.contains(&format!("<title>course {}: wall B's units</title>", c.index)));
        }
        assert_eq!(
            svg.matches("<title>wall tie to wall C at 83 mm</title>").count(),
            1,
            "{svg}"
        );
        // The tie reaches into the wall from its end.
        let end = n(spec.wall.length * 1000.0);
        let into = n(spec.wall.length * 1000.0 - TIE_MARK);
        assert!(svg.contains(&format!(r#"<line x1="{end}" y1="#)), "{svg}");
        assert!(svg.contains(&format!(r#"x2="{into}""#)), "{svg}");
        assert!(svg.contains("another wall's units") && svg.contains(">wall tie<"));
    }
}
