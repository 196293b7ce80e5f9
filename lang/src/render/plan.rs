//! The storey plan of a building as SVG: the top view (world x, y; north up) of one storey in
//! two panels side by side, an even course and an odd one, each drawing every wall's units of
//! that course as their footprints (from the spec's position, orientation and size; cut units
//! in the elevation's cut colour), the walls' outlines, and at each junction its kind and bond.
//! Bonded junctions take turns by the course's parity, so the two panels show the quoins: at a
//! corner one panel has one wall running through, the other the other.
//!
//! Drawn from `building.json` and the walls' specs alone. One SVG user unit is one millimetre
//! of the building; coordinates are printed with one decimal, so the output is deterministic.

use super::elevation::{CUT_FILL, LINTEL_FILL, WHOLE_FILL};
use super::escape;
use crate::building::document::{Building, BuildingJunction, Storey};
use crate::compile::clip::cut_polygon;
use crate::format_length::svg_number;
use crate::spec::{SpecCourseKind, SpecKind, SpecPlane, SpecUnit, TaskSpec};
use nalgebra::{Quaternion, UnitQuaternion, Vector3};
use std::collections::BTreeSet;
use std::fmt::Write as _;

/// Room around each panel, and between the panels, in text heights: a junction's label fits.
const MARGIN: f64 = 10.0;
/// The width the drawing is shown at, px: any building fits.
const SHOWN_WIDTH: f64 = 1600.0;
const OUTLINE: &str = "#1a8f3c";
const JUNCTION: &str = "#2a6bb0";

/// A coordinate in building millimetres, to 0.1 mm.
fn n(v: f64) -> String {
    svg_number(v, 1)
}

/// A world point (m) on the drawing (mm, y down: north up).
fn on_plan([x, y]: [f64; 2]) -> [f64; 2] {
    [x * 1000.0, -y * 1000.0]
}

/// The course drawn in each panel: the lowest regular course of each parity (by index) of the
/// storey's walls, a course being regular when no wall lays it as a levelling course; where a
/// parity has no regular course, its lowest. A parity no wall has gives no panel.
pub fn plan_courses(specs: &[&TaskSpec]) -> Vec<u32> {
    let mut all = BTreeSet::new();
    let mut levelling = BTreeSet::new();
    for spec in specs {
        for c in &spec.courses {
            all.insert(c.index);
            if c.kind == SpecCourseKind::Levelling {
                levelling.insert(c.index);
            }
        }
    }
    (0..2)
        .filter_map(|parity| {
            let mut of_parity = all.iter().copied().filter(|c| c % 2 == parity);
            let lowest = of_parity.clone().next();
            of_parity.find(|c| !levelling.contains(c)).or(lowest)
        })
        .collect()
}

/// A unit's footprint, world m: its box turned by its orientation about its centroid, seen from
/// above, cut where its cut planes cross it at half its height (a raking cut shows as it is laid).
fn footprint(u: &SpecUnit) -> Vec<[f64; 2]> {
    let [x, y, z, w] = u.orientation;
    let q = UnitQuaternion::from_quaternion(Quaternion::new(w, x, y, z));
    let (along, across) = (q * Vector3::x(), q * Vector3::y());
    let (l, t) = (u.size[0] / 2.0, u.size[1] / 2.0);
    let [cx, cy, cz] = u.position;
    let mut corners: Vec<[f64; 2]> = [(-l, -t), (l, -t), (l, t), (-l, t)]
        .iter()
        .map(|(a, b)| [cx + along.x * a + across.x * b, cy + along.y * a + across.y * b])
        .collect();
    for plane in &u.cut_planes {
        corners = cut_polygon(&corners, |c| section(plane, c, cz));
    }
    corners
}

/// The wall's outline, world m: its box in the plane of its base, cut where its clips cross it
/// there (its ends against walls met at an angle).
fn outline(spec: &TaskSpec) -> Vec<[f64; 2]> {
    let w = &spec.wall;
    let (l, t) = (w.length, w.thickness);
    let mut corners: Vec<[f64; 2]> = [(0.0, 0.0), (l, 0.0), (l, t), (0.0, t)]
        .iter()
        .map(|(a, b)| {
            [
                w.origin[0] + w.x_axis[0] * a + w.y_axis[0] * b,
                w.origin[1] + w.x_axis[1] * a + w.y_axis[1] * b,
            ]
        })
        .collect();
    for clip in &w.clips {
        corners = cut_polygon(&corners, |c| section(clip, c, w.origin[2]));
    }
    corners
}

/// How far the point `c` at height `z` (world m) lies beyond `plane`.
fn section(plane: &SpecPlane, c: [f64; 2], z: f64) -> f64 {
    let (p, n) = (plane.point, plane.normal);
    (c[0] - p[0]) * n[0] + (c[1] - p[1]) * n[1] + (z - p[2]) * n[2]
}

fn points(corners: &[[f64; 2]]) -> String {
    corners
        .iter()
        .map(|&p| {
            let [x, y] = on_plan(p);
            format!("{},{}", n(x), n(y))
        })
        .collect::<Vec<_>>()
        .join(" ")
}

/// The plan of `storey`; `specs` are the walls' specs in the order of `building.walls` (`None`
/// for a wall errors stopped: not drawn).
pub fn storey_plan_svg(building: &Building, specs: &[Option<TaskSpec>], storey: &Storey) -> String {
    let walls: Vec<(&str, &TaskSpec)> = building
        .walls
        .iter()
        .zip(specs)
        .filter(|(wall, _)| storey.walls.contains(&wall.id))
        .filter_map(|(wall, spec)| {
            spec.as_ref()
                .map(|spec| (wall.name.as_deref().unwrap_or(&wall.id), spec))
        })
        .collect();
    let laid: Vec<&TaskSpec> = walls.iter().map(|(_, spec)| *spec).collect();
    let courses = plan_courses(&laid);
    let junctions: Vec<&BuildingJunction> = building
        .junctions
        .iter()
        .filter(|j| j.walls.iter().all(|w| storey.walls.contains(w)))
        .collect();

    // The extent of what is drawn, plan mm.
    let mut drawn: Vec<[f64; 2]> = laid.iter().flat_map(|s| outline(s)).collect();
    for spec in &laid {
        for u in spec.units.iter().filter(|u| courses.contains(&u.course)) {
            drawn.extend(footprint(u));
        }
    }
    drawn.extend(junctions.iter().map(|j| [j.point[0], j.point[1]]));
    let drawn: Vec<[f64; 2]> = drawn.into_iter().map(on_plan).collect();
    let min = |k: usize| drawn.iter().map(|p| p[k]).fold(f64::INFINITY, f64::min);
    let max = |k: usize| drawn.iter().map(|p| p[k]).fold(f64::NEG_INFINITY, f64::max);
    let (x0, y0, x1, y1) = if drawn.is_empty() {
        (0.0, 0.0, 1000.0, 1000.0)
    } else {
        (min(0), min(1), max(0), max(1))
    };
    let (width, depth) = (x1 - x0, y1 - y0);
    // Text in proportion to the building, so that it reads at any size.
    let font = (width.max(depth) / 45.0).max(40.0);
    let title = 3.0 * font;
    let margin = MARGIN * font;
    let pitch = width + 2.0 * margin;
    let total_w = pitch * courses.len().max(1) as f64;
    let legend = 3.0 * font;
    let total_h = depth + 2.0 * margin + title + legend;

    let mut s = String::with_capacity(4096 + laid.iter().map(|s| s.units.len()).sum::<usize>() * 40);
    let _ = writeln!(
        s,
        r#"<svg xmlns="http://www.w3.org/2000/svg" viewBox="0 0 {} {}" width="{}" height="{}" font-family="sans-serif">"#,
        n(total_w),
        n(total_h),
        n(SHOWN_WIDTH),
        n(SHOWN_WIDTH * total_h / total_w)
    );
    let names: Vec<String> = courses.iter().map(u32::to_string).collect();
    let _ = writeln!(
        s,
        "<title>storey {} plan, course(s) {}</title>",
        escape(&storey.name),
        names.join(" and ")
    );
    let centre = [(x0 + x1) / 2.0, (y0 + y1) / 2.0];
    for (k, &course) in courses.iter().enumerate() {
        let dx = k as f64 * pitch + margin - x0;
        let dy = margin + title - y0;
        let _ = writeln!(
            s,
            r#"<g id="course-{course}" transform="translate({} {})">"#,
            n(dx),
            n(dy)
        );
        let parity = if course % 2 == 0 { "even" } else { "odd" };
        let _ = writeln!(
            s,
            r##"<text x="{}" y="{}" font-size="{}" fill="#222">storey {}, course {course} ({parity}), north up</text>"##,
            n(x0),
            n(y0 - title),
            n(1.5 * font),
            escape(&storey.name)
        );
        let _ = writeln!(
            s,
            r#"<g class="outlines" fill="none" stroke="{OUTLINE}" stroke-width="{}" stroke-dasharray="{} {}">"#,
            n(font / 5.0),
            n(font),
            n(font / 2.0)
        );
        for (name, spec) in &walls {
            let _ = writeln!(
                s,
                r#"<polygon points="{}"><title>wall {}</title></polygon>"#,
                points(&outline(spec)),
                escape(name)
            );
        }
        let _ = writeln!(s, "</g>");
        let _ = writeln!(
            s,
            r##"<g class="units" stroke="#444" stroke-width="{}">"##,
            n(font / 10.0)
        );
        for (name, spec) in &walls {
            let _ = writeln!(s, r#"<g class="wall" data-wall="{}">"#, escape(&spec.wall.id));
            for u in spec.units.iter().filter(|u| u.course == course) {
                let fill = match u.kind {
                    SpecKind::Whole => WHOLE_FILL,
                    SpecKind::Cut => CUT_FILL,
                    SpecKind::Lintel => LINTEL_FILL,
                };
                let _ = writeln!(
                    s,
                    r#"<polygon points="{}" fill="{fill}"><title>{} {} {}</title></polygon>"#,
                    points(&footprint(u)),
                    escape(name),
                    escape(&u.id),
                    u.kind.name()
                );
            }
            let _ = writeln!(s, "</g>");
        }
        let _ = writeln!(s, "</g>");
        let _ = writeln!(
            s,
            r#"<g class="junctions" fill="{JUNCTION}" font-size="{}">"#,
            n(font)
        );
        for j in &junctions {
            let [px, py] = on_plan([j.point[0], j.point[1]]);
            // Labelled away from the middle of the storey: outside a room, clear of its walls.
            let (ax, ay) = (px - centre[0], py - centre[1]);
            let away = ax.hypot(ay);
            let (ux, uy) = if away > 0.0 {
                (ax / away, ay / away)
            } else {
                (0.0, -1.0)
            };
            let _ = writeln!(
                s,
                r#"<circle cx="{}" cy="{}" r="{}"/><text x="{}" y="{}" text-anchor="{}">{} {}</text>"#,
                n(px),
                n(py),
                n(font / 4.0),
                n(px + ux * 2.0 * font),
                n(py + uy * 2.0 * font + font / 3.0),
                if ux < 0.0 { "end" } else { "start" },
                escape(&j.kind),
                escape(&j.bond)
            );
        }
        let _ = writeln!(s, "</g>");
        let _ = writeln!(s, "</g>");
    }
    legend_and_scale(&mut s, font, margin, total_h - legend);
    s.push_str("</svg>\n");
    s
}

/// The fills' swatches and a bar of one metre, along the bottom.
fn legend_and_scale(s: &mut String, font: f64, left: f64, top: f64) {
    let swatch = 1.5 * font;
    let _ = writeln!(
        s,
        r##"<g id="legend" font-size="{}" fill="#222" stroke-width="{}">"##,
        n(font),
        n(font / 10.0)
    );
    let mut x = left;
    let swatches = [
        (WHOLE_FILL, "#444", "whole"),
        (CUT_FILL, "#444", "cut"),
        (LINTEL_FILL, "#444", "lintel"),
        ("none", OUTLINE, "wall outline"),
    ];
    for (fill, stroke, label) in swatches {
        let _ = write!(
            s,
            r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{fill}" stroke="{stroke}"/><text x="{}" y="{}">{label}</text>"#,
            n(x),
            n(top),
            n(swatch),
            n(font),
            n(x + swatch + font / 2.0),
            n(top + font * 0.9)
        );
        x += swatch + font * (label.len() as f64 * 0.6 + 2.0);
    }
    let _ = writeln!(
        s,
        r##"<line x1="{}" y1="{y}" x2="{}" y2="{y}" stroke="#222" stroke-width="{}"/><text x="{}" y="{}" text-anchor="middle">1 m</text>"##,
        n(x),
        n(x + 1000.0),
        n(font / 4.0),
        n(x + 500.0),
        n(top + 0.9 * font + font),
        y = n(top + font / 2.0)
    );
    let _ = writeln!(s, "</g>");
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec() -> TaskSpec {
        serde_json::from_str(include_str!(
            "../../../tests/verify/clean_wall_with_lintel/spec.json"
        ))
        .expect("the verify case parses")
    }

    #[test]
    fn the_panels_are_the_lowest_regular_course_of_each_parity() {
        let mut spec = spec();
        assert_eq!(plan_courses(&[&spec]), [0, 1]);
        spec.courses[0].kind = SpecCourseKind::Levelling;
        assert_eq!(plan_courses(&[&spec]), [2, 1]);
        let mut levelling = spec.clone();
        for c in &mut levelling.courses {
            c.kind = SpecCourseKind::Levelling;
        }
        // A levelling course in one wall is one in the storey; with only those, the lowest.
        assert_eq!(plan_courses(&[&spec, &levelling]), [0, 1]);
        assert_eq!(plan_courses(&[]), Vec::<u32>::new());
    }

    #[test]
    fn a_unit_along_y_has_its_length_along_y() {
        let mut u = spec().units[0].clone();
        u.position = [1.0, 2.0, 0.0];
        u.size = [0.24, 0.115, 0.071];
        // A quarter turn about z.
        let h = std::f64::consts::FRAC_1_SQRT_2;
        u.orientation = [0.0, 0.0, h, h];
        let corners = footprint(&u);
        let xs: Vec<f64> = corners.iter().map(|c| c[0]).collect();
        let ys: Vec<f64> = corners.iter().map(|c| c[1]).collect();
        assert!((spread(&xs) - 0.115).abs() < 1e-9, "{corners:?}");
        assert!((spread(&ys) - 0.24).abs() < 1e-9, "{corners:?}");
    }

    fn spread(v: &[f64]) -> f64 {
        v.iter().cloned().fold(f64::MIN, f64::max) - v.iter().cloned().fold(f64::MAX, f64::min)
    }

    #[test]
    fn a_unit_cut_at_an_angle_shows_its_cut() {
        let mut u = spec().units[0].clone();
        u.position = [0.0, 0.0, 0.5];
        u.size = [0.24, 0.115, 0.071];
        u.orientation = [0.0, 0.0, 0.0, 1.0];
        // Cut along the diagonal from (0.12, -0.0575) to (0.0, 0.0575): a triangle is gone.
        let (dx, dy): (f64, f64) = (0.12, 0.115);
        let norm = (dx * dx + dy * dy).sqrt();
        u.cut_planes = vec![crate::spec::SpecPlane {
            point: [0.12, -0.0575, 0.0],
            normal: [dy / norm, dx / norm, 0.0],
        }];
        let corners = footprint(&u);
        assert_eq!(corners.len(), 4, "{corners:?}");
        let xs: Vec<f64> = corners.iter().map(|c| c[0]).collect();
        assert!((spread(&xs) - 0.24).abs() < 1e-9, "{corners:?}");
        let area = crate::compile::clip::area(&corners);
        assert!(
            (area - (0.24 * 0.115 - 0.12 * 0.115 / 2.0)).abs() < 1e-9,
            "{area}"
        );
    }
}
