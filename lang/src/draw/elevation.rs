//! The elevation of the wall with the bond as the compiler lays it (the units of the
//! [`WallLayout`], so the drawing shows exactly what the rules give on this wall), the openings,
//! the reference structure, the layout line and the anchor mark, the joint callouts and the
//! dimension chains.

use super::dimension::{self, Axis, Point};
use super::line_detail::Enlarged;
use super::locale::{fill, Locale};
use super::notes;
use super::sheet::{scale_text, Extent, View};
use super::svg::{text_width, Align, Svg, Text, CUT_FILL, HATCH, LINTEL_FILL, MEDIUM, THIN, WIDE};
use super::{Note, Notes};
use crate::asmrep::{Anchor, AsmRep};
use crate::compile::{CourseKind, Unit, UnitKind, WallLayout, EPS};
use crate::elem::ElemRep;

/// ISO 128 long-dash dotted line (type 04), the line of axes and layout lines: dash, gap, dot,
/// gap, mm.
pub(super) const LAYOUT_LINE_DASHES: [f64; 4] = [6.0, 1.0, 0.5, 1.0];
/// Radius of the layout line's tag, mm.
const TAG: f64 = 3.2;
/// Text size of labels and callouts, mm.
const LABEL_TEXT: f64 = 2.5;
/// How far the dimension chains lie below the wall base (the first and the overall), and left
/// of the picture, mm.
const CHAIN: f64 = 12.0;
const OVERALL: f64 = 20.0;
/// A structure whose centroid lies on its face has no measurable depth: draw it this wide, mm.
const UNKNOWN_DEPTH: f64 = 240.0;
/// Chain points closer than this (wall mm) are one point.
const SAME_POINT: f64 = 0.05;
/// How far right of the picture the gauge rod lies, and the size of its levels' figures and
/// of the words beside them, mm.
const ROD: f64 = 8.0;
const LEVEL_TEXT: f64 = 3.0;
const LEVEL_WORDS: f64 = 2.0;

/// An opening as drawn: its box, wall mm, and its label.
pub(super) struct OpeningView {
    pub x_min: f64,
    pub x_max: f64,
    pub z_min: f64,
    pub z_max: f64,
    pub label: String,
    /// Whether its centre (plus the shift δ) is the layout line.
    pub on_line: bool,
}

/// The reference structure as drawn: its extent along the wall (full height), its finish face,
/// what it is.
pub(super) struct Structure {
    pub x_min: f64,
    pub x_max: f64,
    pub face_x: f64,
    /// `column`, from `IfcColumn`, in the sheet's language.
    pub kind: String,
}

/// Everything the elevation shows, wall-local mm.
pub(super) struct Picture<'a> {
    pub rules: &'a AsmRep,
    pub layout: &'a WallLayout,
    pub openings: Vec<OpeningView>,
    pub structure: Option<Structure>,
    pub locale: Locale,
    /// The y of the wall's face, the front of its front row: found once, as every course's
    /// face units are looked up by it.
    front: f64,
}

impl<'a> Picture<'a> {
    pub fn new(rules: &'a AsmRep, elem: &ElemRep, layout: &'a WallLayout, locale: Locale) -> Picture<'a> {
        let line_without_shift = layout.layout_line_x - rules.layout.shift;
        let openings = layout
            .openings
            .iter()
            .map(|o| {
                let source = elem.openings.iter().find(|e| e.id == o.id);
                OpeningView {
                    x_min: o.x_min,
                    x_max: o.x_max,
                    z_min: o.z_min,
                    z_max: o.z_max,
                    label: source
                        .and_then(|e| e.name.clone())
                        .unwrap_or_else(|| o.id.clone()),
                    on_line: source
                        .is_some_and(|e| ((e.x_min + e.x_max) / 2.0 - line_without_shift).abs() <= EPS),
                }
            })
            .collect();
        let structure = elem.reference.as_ref().map(|r| {
            let centre = layout.frame.point_to_local(r.centroid)[0];
            let half = (centre - r.face_x).abs();
            let away = if half > EPS {
                (centre - r.face_x).signum()
            } else if r.face_x > layout.length / 2.0 {
                1.0
            } else {
                -1.0
            };
            let depth = if half > EPS { 2.0 * half } else { UNKNOWN_DEPTH };
            let far = r.face_x + away * depth;
            Structure {
                x_min: r.face_x.min(far),
                x_max: r.face_x.max(far),
                face_x: r.face_x,
                kind: locale.words().structure(&r.ifc_class),
            }
        });
        let front = layout.units.iter().map(|u| u.y[0]).fold(f64::INFINITY, f64::min);
        Picture {
            rules,
            layout,
            openings,
            structure,
            locale,
            front,
        }
    }

    pub fn extent(&self) -> Extent {
        let (mut x_min, mut x_max) = (0.0f64, self.layout.length);
        if let Some(s) = &self.structure {
            x_min = x_min.min(s.x_min);
            x_max = x_max.max(s.x_max);
        }
        Extent {
            x_min,
            x_max,
            height: self.layout.height,
        }
    }

    /// The opening the layout line runs through (`opening_center`), if any.
    pub fn line_opening(&self) -> Option<&OpeningView> {
        self.openings.iter().find(|o| o.on_line)
    }

    pub fn draw(&self, svg: &mut Svg, view: &View, notes: Notes, wall_name: &str, details: &[Enlarged]) {
        // Lines first, text last, so that every label's halo clears the lines under it.
        self.draw_structure(svg, view);
        self.draw_units(svg, view);
        self.draw_openings(svg, view);
        self.draw_dimensions(svg, view);
        self.draw_lintel_bearings(svg, view);
        self.draw_gauge_rod(svg, view);
        self.draw_layout_line(svg, view, notes);
        self.draw_anchor(svg, view, notes);
        self.draw_detail_marks(svg, view, details);
        self.draw_callouts(svg, view);
        self.draw_labels(svg, view, notes);
        let extent = self.extent();
        let centre = (view.x(extent.x_min) + view.x(extent.x_max)) / 2.0;
        let y = view.y(0.0) + OVERALL + 10.0;
        let title = fill(self.locale.words().elevation_title, &[wall_name]);
        let half = text_width(&title, 3.5) / 2.0;
        svg.text_group("view-title");
        svg.text(Text::at(centre, y, 3.5, Align::Middle), &title);
        svg.text(
            Text::at(centre + half + 3.0, y, LABEL_TEXT, Align::Start),
            &scale_text(view.scale),
        );
        svg.end();
        svg.group("view-title-rule", MEDIUM, "none");
        svg.line(centre - half, y + 1.2, centre + half, y + 1.2);
        svg.end();
    }

    fn draw_structure(&self, svg: &mut Svg, view: &View) {
        let Some(s) = &self.structure else {
            return;
        };
        let height = self.layout.height;
        svg.group("reference-structure", WIDE, HATCH);
        svg.rect(
            view.x(s.x_min),
            view.y(height),
            view.len(s.x_max - s.x_min),
            view.len(height),
        );
        svg.end();
    }

    fn draw_units(&self, svg: &mut Svg, view: &View) {
        let rect = |u: &Unit| {
            [
                view.x(u.x[0]),
                view.y(u.z[1]),
                view.len(u.x[1] - u.x[0]),
                view.len(u.z[1] - u.z[0]),
            ]
        };
        // The face as seen (see `face_units`), a course a line: hundreds of units stay a sheet
        // of a size to review.
        for (class, fill, kind) in [
            ("units", "none", UnitKind::Whole),
            ("cut-units", CUT_FILL, UnitKind::Cut),
        ] {
            svg.group(class, THIN, fill);
            for c in 0..self.layout.courses.len() {
                let rects: Vec<[f64; 4]> = self.face_units(c).filter(|u| u.kind == kind).map(rect).collect();
                svg.rects(&rects);
            }
            svg.end();
        }
        if self.lintels().next().is_some() {
            svg.group("lintels", WIDE, LINTEL_FILL);
            for u in self.lintels() {
                let [x, y, w, h] = rect(u);
                svg.rect(x, y, w, h);
            }
            svg.end();
        }
        svg.group("wall-outline", MEDIUM, "none");
        svg.rect(
            view.x(0.0),
            view.y(self.layout.height),
            view.len(self.layout.length),
            view.len(self.layout.height),
        );
        svg.end();
    }

    fn draw_openings(&self, svg: &mut Svg, view: &View) {
        if self.openings.is_empty() {
            return;
        }
        svg.group("openings", WIDE, "#fff");
        for o in &self.openings {
            svg.rect(
                view.x(o.x_min),
                view.y(o.z_max),
                view.len(o.x_max - o.x_min),
                view.len(o.z_max - o.z_min),
            );
        }
        svg.end();
        svg.group("opening-crosses", THIN, "none");
        for o in &self.openings {
            let (x0, x1, y0, y1) = (view.x(o.x_min), view.x(o.x_max), view.y(o.z_max), view.y(o.z_min));
            svg.line(x0, y0, x1, y1);
            svg.line(x0, y1, x1, y0);
        }
        svg.end();
    }

    fn lintels(&self) -> impl Iterator<Item = &Unit> {
        self.layout.units.iter().filter(|u| u.kind == UnitKind::Lintel)
    }

    /// The openings a lintel spans.
    fn spanned(&self, lintel: &Unit) -> impl Iterator<Item = &OpeningView> {
        let range = lintel.openings.start as usize..lintel.openings.end as usize;
        self.layout.lintel_openings[range]
            .iter()
            .filter_map(|&i| self.openings.get(i as usize))
    }

    /// Each lintel's bearings, dimensioned over it: from its ends to the jambs it spans.
    fn draw_lintel_bearings(&self, svg: &mut Svg, view: &View) {
        for u in self.lintels() {
            let jambs = self.spanned(u).fold(None, |span: Option<(f64, f64)>, o| {
                Some(span.map_or((o.x_min, o.x_max), |(a, b)| (a.min(o.x_min), b.max(o.x_max))))
            });
            let Some((left, right)) = jambs else {
                continue;
            };
            let top = view.y(u.z[1]);
            for bearing in [[u.x[0], left], [right, u.x[1]]] {
                wall_chain(
                    svg,
                    self.locale,
                    Axis::Horizontal,
                    top - 2.0,
                    &bearing,
                    |v| view.x(v),
                    top,
                );
            }
        }
    }

    /// The gauge rod right of the picture: a chain up the course lines (each course's top) from
    /// the base, equal courses grouped (`10 × 82.9 = 829`), and beside it the levels of its
    /// points, the sills, heads and the top, and the levelling courses.
    fn draw_gauge_rod(&self, svg: &mut Svg, view: &View) {
        let height = self.layout.height;
        let rod = view.x(self.extent().x_max) + ROD;
        let groups = course_groups(self.layout, self.locale);
        let mut zs = vec![0.0];
        zs.extend(groups.iter().map(|g| g.to));
        if height - zs[zs.len() - 1] > SAME_POINT {
            zs.push(height);
        }
        // A pitch that does not fit its segment would run into the next one's: the levels beside
        // the rod give it.
        let mut labels: Vec<String> = groups
            .iter()
            .map(|g| g.label(view.len(g.to - g.from), self.locale).unwrap_or_default())
            .collect();
        if zs.len() > labels.len() + 1 {
            labels.push(self.locale.figure(height - zs[zs.len() - 2]));
        }
        let feature = view.x(self.extent().x_max);
        let points: Vec<Point> = zs
            .iter()
            .rev()
            .map(|&z| Point {
                along: view.y(z),
                feature,
            })
            .collect();
        labels.reverse();
        dimension::chain(svg, Axis::Vertical, rod, &points, &labels);

        let terms = self.locale.words();
        let mut levels: Vec<(f64, Vec<String>)> = zs.iter().map(|&z| (z, Vec::new())).collect();
        for g in groups.iter().filter(|g| g.levelling) {
            levels.push((
                g.to,
                vec![fill(
                    terms.levelling_course,
                    &[&self.locale.figure(g.unit_height)],
                )],
            ));
        }
        for o in &self.openings {
            if o.z_min > SAME_POINT {
                levels.push((o.z_min, vec![terms.sill.into()]));
            }
            if o.z_max < height - SAME_POINT {
                levels.push((o.z_max, vec![terms.head.into()]));
            }
        }
        levels.push((height, vec![terms.top.into()]));
        levels.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut merged: Vec<(f64, Vec<String>)> = Vec::with_capacity(levels.len());
        for (z, words) in levels {
            match merged.last_mut() {
                Some((at, all)) if (z - *at).abs() <= SAME_POINT => {
                    for w in words {
                        if !all.contains(&w) {
                            all.push(w);
                        }
                    }
                }
                _ => merged.push((z, words)),
            }
        }
        svg.group("gauge-rod-marks", THIN, "none");
        for (z, _) in &merged {
            svg.line(rod, view.y(*z), rod + 1.5, view.y(*z));
        }
        svg.end();
        // From the base up; a label too close to the one below moves up clear of it. Clear of
        // every line: no halo needed.
        let mut below = f64::INFINITY;
        let placed: Vec<(f64, String, String)> = merged
            .iter()
            .map(|(z, words)| {
                let y = (view.y(*z) + LEVEL_TEXT * 0.35).min(below - LEVEL_TEXT * 1.2);
                below = y;
                (y, self.locale.figure(*z), words.join(" "))
            })
            .collect();
        svg.text_group("gauge-rod-levels");
        for (y, figure, _) in &placed {
            svg.text(Text::at(rod + 2.0, *y, LEVEL_TEXT, Align::Start), figure);
        }
        svg.end();
        svg.text_group("gauge-rod-words");
        for (y, figure, words) in placed.iter().filter(|(.., words)| !words.is_empty()) {
            let x = rod + 2.0 + text_width(figure, LEVEL_TEXT) + 0.8;
            svg.text(Text::at(x, *y, LEVEL_WORDS, Align::Start), words);
        }
        svg.text(
            Text::at(rod, view.y(height) - 3.0, LABEL_TEXT, Align::Middle).halo(),
            terms.gauge_rod,
        );
        svg.end();
    }

    /// The names of the openings (inside, at the head), the lintels (under them, with the
    /// bearing the rules ask when the edge note states it) and the reference structure.
    fn draw_labels(&self, svg: &mut Svg, view: &View, notes: Notes) {
        let words = self.locale.words();
        svg.text_group("labels");
        for o in &self.openings {
            let x = view.x((o.x_min + o.x_max) / 2.0);
            svg.text(
                Text::at(x, view.y(o.z_max) + LABEL_TEXT * 1.6, LABEL_TEXT, Align::Middle).halo(),
                &o.label,
            );
        }
        let lintel = if notes.contains(Note::Edge) {
            fill(
                words.lintel_bearing,
                &[&self.locale.length(self.rules.lintel.bearing)],
            )
        } else {
            words.lintel.into()
        };
        for u in self.lintels() {
            let x = view.x((u.x[0] + u.x[1]) / 2.0);
            svg.text(
                Text::at(x, view.y(u.z[0]) + LABEL_TEXT * 3.2, LABEL_TEXT, Align::Middle).halo(),
                &lintel,
            );
        }
        if let Some(s) = &self.structure {
            let height = self.layout.height;
            svg.text(
                Text::at(
                    view.x((s.x_min + s.x_max) / 2.0) + LABEL_TEXT * 0.35,
                    view.y(height / 2.0),
                    LABEL_TEXT,
                    Align::Middle,
                )
                .vertical()
                .halo(),
                &s.kind,
            );
        }
        svg.end();
    }

    /// The dash-dot line at x_ref from its tag above the wall down through the first chain,
    /// tagged `LL`; what it refers to written beside the tag when the layout is stated.
    fn draw_layout_line(&self, svg: &mut Svg, view: &View, notes: Notes) {
        let x = view.x(self.layout.layout_line_x);
        let top = view.y(self.layout.height) - 9.0;
        let bottom = view.y(0.0) + CHAIN + 2.0;
        svg.dashed_line((x, top), (x, bottom), MEDIUM, &LAYOUT_LINE_DASHES);
        let cy = top - TAG;
        svg.group("layout-line-tag", MEDIUM, "#fff");
        svg.circle(x, cy, TAG);
        svg.end();
        svg.text_group("layout-line-label");
        svg.text(Text::at(x, cy + 1.05, 3.0, Align::Middle), "LL");
        if notes.contains(Note::Layout) {
            let label = fill(
                self.locale.words().layout_line_label,
                &[&notes::line_reference(self)],
            );
            let right = x + TAG + 1.5;
            let at = if right + text_width(&label, LABEL_TEXT) <= super::sheet::COLUMN_LEFT - 2.0 {
                Text::at(right, cy + 0.9, LABEL_TEXT, Align::Start)
            } else {
                Text::at(x - TAG - 1.5, cy + 0.9, LABEL_TEXT, Align::End)
            };
            svg.text(at.halo(), &label);
        }
        svg.end();
    }

    /// The foot of the layout line (a triangle under the base) and, on the bottom course, the
    /// mark of what lies on the line, circled and lettered as the detail that enlarges it.
    fn draw_anchor(&self, svg: &mut Svg, view: &View, notes: Notes) {
        let Some(course) = self.layout.courses.first() else {
            return;
        };
        let line = self.layout.layout_line_x;
        let (x, base) = (view.x(line), view.y(0.0));
        let y = view.y((course.z_min + course.z_max) / 2.0);
        svg.group("anchor-foot", THIN, "#000");
        svg.path(&[(x, base), (x - 1.3, base + 2.2), (x + 1.3, base + 2.2)], true);
        svg.end();
        anchor_mark(svg, self, x, y, 1.0, "anchor-mark");
        if notes.contains(Note::Anchor) {
            let words = self.locale.words();
            svg.text_group("anchor-label");
            svg.text(
                Text::at(x + 2.5, base + 4.6, LABEL_TEXT, Align::Start).halo(),
                &fill(words.anchor_label, &[words.anchor(self.rules.layout.anchor)]),
            );
            svg.end();
        }
    }

    /// Each enlarged place circled, with its detail's letter at the circle's upper left.
    fn draw_detail_marks(&self, svg: &mut Svg, view: &View, details: &[Enlarged]) {
        if details.is_empty() {
            return;
        }
        let circles: Vec<(f64, f64, f64, char)> = details
            .iter()
            .map(|d| {
                let [x0, x1, z0, z1] = d.window(self);
                let r = (view.len(x1 - x0).max(view.len(z1 - z0)) / 2.0 + 1.0).max(4.5);
                (view.x((x0 + x1) / 2.0), view.y((z0 + z1) / 2.0), r, d.letter)
            })
            .collect();
        svg.group("detail-circles", THIN, "none");
        for &(x, y, r, _) in &circles {
            svg.circle(x, y, r);
        }
        svg.end();
        svg.text_group("detail-letters");
        for &(x, y, r, letter) in &circles {
            svg.text(
                Text::at(x - r * 0.71 - 1.0, y - r * 0.71 - 0.8, 3.5, Align::End).halo(),
                &letter.to_string(),
            );
        }
        svg.end();
    }

    /// The units of course `c` seen on the face: the front row. Those behind (a one-brick
    /// wall's back leaf, a thicker wall's core and back face) lie elsewhere along x in a wall of
    /// several strips, and drawn too they would cross the face's joints.
    pub fn face_units(&self, c: usize) -> impl Iterator<Item = &Unit> {
        let course = &self.layout.courses[c];
        let units = &self.layout.units[course.units.start as usize..course.units.end as usize];
        let front = self.front;
        units
            .iter()
            .filter(move |u| u.y[0] <= front + EPS && u.kind != UnitKind::Lintel)
    }

    /// +1 when the bottom-course unit whose end lies on the line is to its right, −1 when left.
    pub(super) fn edge_unit_side(&self, line: f64) -> f64 {
        let Some(course) = self.layout.courses.first() else {
            return 1.0;
        };
        let units = &self.layout.units[course.units.start as usize..course.units.end as usize];
        let near = |x: f64| (x - line).abs() <= 0.5;
        if units.iter().any(|u| near(u.x[0])) || !units.iter().any(|u| near(u.x[1])) {
            1.0
        } else {
            -1.0
        }
    }

    /// Leaders from a head joint (left part of the wall) and a bed joint (right part), in the
    /// top courses, to their nominal widths written above the wall.
    fn draw_callouts(&self, svg: &mut Svg, view: &View) {
        let length = self.layout.length;
        let line = self.layout.layout_line_x;
        // Leaders start where the layout line's tag is not.
        let target = |fractions: [f64; 2]| {
            let clear = |f: f64| view.len((f * length - line).abs()) >= 25.0;
            fractions.into_iter().find(|&f| clear(f)).unwrap_or(fractions[0]) * length
        };
        let pattern = &self.rules.pattern;
        let (words, locale) = (self.locale.words(), self.locale);
        let callouts = [
            (
                self.head_joint_near(target([0.2, 0.4])),
                1.0,
                fill(words.head_joint, &[&locale.length(pattern.head_joint)]),
            ),
            (
                self.bed_joint_near(target([0.8, 0.6])),
                -1.0,
                fill(words.bed_joint, &[&locale.length(pattern.bed_joint)]),
            ),
        ];
        let knee_y = view.y(self.layout.height) - 4.5;
        svg.group("callout-leaders", THIN, "none");
        for (point, side, _) in &callouts {
            if let Some((x, z)) = point {
                let (px, py) = (view.x(*x), view.y(*z));
                let knee = px + side * 4.0;
                svg.path(&[(px, py), (knee, knee_y), (knee + side * 2.5, knee_y)], false);
            }
        }
        svg.end();
        svg.group("callout-dots", THIN, "#000");
        for (point, ..) in &callouts {
            if let Some((x, z)) = point {
                svg.circle(view.x(*x), view.y(*z), 0.35);
            }
        }
        svg.end();
        svg.text_group("callout-text");
        for (point, side, text) in &callouts {
            if let Some((x, _)) = point {
                let end = view.x(*x) + side * 7.5;
                let align = if *side > 0.0 { Align::Start } else { Align::End };
                svg.text(Text::at(end, knee_y + 0.9, LABEL_TEXT, align).halo(), text);
            }
        }
        svg.end();
    }

    /// The centre of the head joint nearest `x` in the topmost course that has one.
    fn head_joint_near(&self, x: f64) -> Option<(f64, f64)> {
        let most = 3.0 * self.rules.pattern.head_joint.max(1.0);
        self.layout.courses.iter().rev().find_map(|course| {
            let units = &self.layout.units[course.units.start as usize..course.units.end as usize];
            units
                .windows(2)
                .filter(|pair| {
                    let gap = pair[1].x[0] - pair[0].x[1];
                    gap > EPS && gap < most
                })
                .map(|pair| {
                    (
                        (pair[0].x[1] + pair[1].x[0]) / 2.0,
                        (course.z_min + course.z_max) / 2.0,
                    )
                })
                .min_by(|a, b| (a.0 - x).abs().total_cmp(&(b.0 - x).abs()))
        })
    }

    /// A point of the bed joint under the top course, nearest `x`: the middle of an overlap of
    /// a unit above it and a unit below (a unit's centre lies over a head joint in half bond).
    fn bed_joint_near(&self, x: f64) -> Option<(f64, f64)> {
        let courses = &self.layout.courses;
        let [.., below, top] = courses.as_slice() else {
            return None;
        };
        let of =
            |c: &crate::compile::Course| &self.layout.units[c.units.start as usize..c.units.end as usize];
        let z = (below.z_max + top.z_min) / 2.0;
        of(top)
            .iter()
            .flat_map(|u| {
                of(below).iter().filter_map(move |b| {
                    let (from, to) = (u.x[0].max(b.x[0]), u.x[1].min(b.x[1]));
                    (to - from > EPS).then_some((from + to) / 2.0)
                })
            })
            .min_by(|a, b| (a - x).abs().total_cmp(&(b - x).abs()))
            .map(|at| (at, z))
    }

    /// Below: the chain through the wall ends, the jambs, the layout line and a face inside the
    /// wall, then the overall length. Left: the chain through sills and heads, then the height.
    fn draw_dimensions(&self, svg: &mut Svg, view: &View) {
        let (length, height) = (self.layout.length, self.layout.height);
        let mut xs = vec![0.0, length, self.layout.layout_line_x];
        for o in &self.openings {
            xs.extend([o.x_min, o.x_max]);
        }
        if let Some(s) = &self.structure {
            xs.push(s.face_x);
        }
        let xs = chain_values(xs, length);
        let base = view.y(0.0);
        let x = |v: f64| view.x(v);
        let locale = self.locale;
        wall_chain(svg, locale, Axis::Horizontal, base + CHAIN, &xs, x, base);
        if xs.len() > 2 {
            wall_chain(
                svg,
                locale,
                Axis::Horizontal,
                base + OVERALL,
                &[0.0, length],
                x,
                base,
            );
        }

        let mut zs = vec![0.0, height];
        for o in &self.openings {
            zs.extend([o.z_min, o.z_max]);
        }
        let mut zs = chain_values(zs, height);
        // Paper y grows downwards: the chain runs from the top of the wall to its base.
        zs.reverse();
        let left = view.x(self.extent().x_min);
        let y = |v: f64| view.y(v);
        wall_chain(svg, locale, Axis::Vertical, left - CHAIN + 2.0, &zs, y, left);
        if zs.len() > 2 {
            wall_chain(
                svg,
                locale,
                Axis::Vertical,
                left - OVERALL + 2.0,
                &[height, 0.0],
                y,
                left,
            );
        }
    }
}

/// Size of the anchor marks on the elevation, paper mm: the circle's radius, an arrowhead's
/// length and half height, the bracket's depth and half height. At 120 dpi each mark is at
/// least 20 px across in its larger extent.
const MARK_RADIUS: f64 = 2.2;
const ARROW_LENGTH: f64 = 2.6;
const ARROW_HALF: f64 = 1.4;
const BRACKET_DEPTH: f64 = 2.4;
const BRACKET_HALF: f64 = 2.2;

/// The mark of what lies on the layout line, at paper (`x`, `y`) on the line, `scale` times the
/// elevation's size: a circle with a dot for a unit centre, two arrowheads meeting on the line
/// for a head joint's centre, a bracket whose back is on the line and which opens towards the
/// unit for a unit edge. On a white ground, so that the joints behind do not break it.
pub(super) fn anchor_mark(svg: &mut Svg, picture: &Picture, x: f64, y: f64, scale: f64, class: &str) {
    let s = scale;
    match picture.rules.layout.anchor {
        Anchor::UnitCenter => {
            svg.group(class, MEDIUM, "#fff");
            svg.circle(x, y, MARK_RADIUS * s);
            svg.end();
            svg.group(class, THIN, "#000");
            svg.circle(x, y, 0.45 * s);
            svg.end();
        }
        Anchor::JointCenter => {
            svg.group(class, THIN, "#000");
            for side in [-1.0, 1.0] {
                let tip = x + side * 0.15 * s;
                let back = tip + side * ARROW_LENGTH * s;
                svg.path(
                    &[(tip, y), (back, y - ARROW_HALF * s), (back, y + ARROW_HALF * s)],
                    true,
                );
            }
            svg.end();
        }
        Anchor::UnitEdge => {
            let side = picture.edge_unit_side(picture.layout.layout_line_x);
            let (depth, half) = (side * BRACKET_DEPTH * s, BRACKET_HALF * s);
            svg.group(class, WIDE, "none");
            svg.path(
                &[
                    (x + depth, y - half),
                    (x, y - half),
                    (x, y + half),
                    (x + depth, y + half),
                ],
                false,
            );
            svg.end();
        }
    }
}

/// Consecutive courses of one kind whose pitch (top to top) reads the same on the drawing.
struct CourseGroup {
    count: usize,
    pitch: String,
    /// The course line under the first and the top of the last, mm.
    from: f64,
    to: f64,
    levelling: bool,
    unit_height: f64,
}

impl CourseGroup {
    /// `71`, `10 × 82.9 = 829`, or `10 × 82.9` when the total does not fit `paper` mm; none
    /// when even that does not.
    fn label(&self, paper: f64, locale: Locale) -> Option<String> {
        let short = match self.count {
            1 => self.pitch.clone(),
            n => format!("{n} × {}", self.pitch),
        };
        let long = format!("{short} = {}", locale.figure(self.to - self.from));
        let fits = |text: &str| dimension::fits(text, paper);
        if self.count > 1 && fits(&long) {
            Some(long)
        } else {
            fits(&short).then_some(short)
        }
    }
}

/// The gauge rod's groups of courses, from the base.
fn course_groups(layout: &WallLayout, locale: Locale) -> Vec<CourseGroup> {
    let mut groups: Vec<CourseGroup> = Vec::new();
    let mut line = 0.0;
    for c in &layout.courses {
        let pitch = locale.figure(c.z_max - line);
        let (levelling, unit_height) = (c.kind == CourseKind::Levelling, c.z_max - c.z_min);
        match groups.last_mut() {
            Some(g) if g.pitch == pitch && g.levelling == levelling => {
                g.count += 1;
                g.to = c.z_max;
            }
            _ => groups.push(CourseGroup {
                count: 1,
                pitch,
                from: line,
                to: c.z_max,
                levelling,
                unit_height,
            }),
        }
        line = c.z_max;
    }
    groups
}

/// The chain through the wall coordinates `values` (mm, in paper order), placed on the paper by
/// `to_paper`, its extension lines starting at paper `feature`, labelled with the wall lengths.
fn wall_chain(
    svg: &mut Svg,
    locale: Locale,
    axis: Axis,
    at: f64,
    values: &[f64],
    to_paper: impl Fn(f64) -> f64,
    feature: f64,
) {
    let points: Vec<Point> = values
        .iter()
        .map(|&v| Point {
            along: to_paper(v),
            feature,
        })
        .collect();
    dimension::chain(svg, axis, at, &points, &segment_labels(values, locale));
}

/// The values of a chain in `[0, end]`, sorted, without near-duplicates.
fn chain_values(mut values: Vec<f64>, end: f64) -> Vec<f64> {
    values.retain(|v| (-SAME_POINT..=end + SAME_POINT).contains(v));
    values.sort_by(f64::total_cmp);
    values.dedup_by(|a, b| (*a - *b).abs() <= SAME_POINT);
    values
}

/// Each segment's length, wall mm, as written on it.
fn segment_labels(values: &[f64], locale: Locale) -> Vec<String> {
    values
        .windows(2)
        .map(|pair| locale.figure((pair[1] - pair[0]).abs()))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn chains_are_sorted_inside_the_wall_and_without_repeats() {
        assert_eq!(
            chain_values(vec![6000.0, 0.0, 3000.0, 6000.02, 1500.0, 7000.0, -10.0], 6000.0),
            vec![0.0, 1500.0, 3000.0, 6000.0]
        );
        assert_eq!(
            segment_labels(&[0.0, 1500.0, 5990.0, 6000.0], Locale::default()),
            ["1500", "4490", "10"]
        );
    }
}
