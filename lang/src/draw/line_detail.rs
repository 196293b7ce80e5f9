//! Enlarged details of what the elevation shows in a few pixels (a 10 mm shift is 0.4 mm of
//! paper at 1:25), each a few courses of the face at a scale of its own:
//! * the **foot of the layout line**: the bottom courses around LL, the anchor mark drawn large,
//!   and the line's shift from what it is set on dimensioned;
//! * in a bond of stretchers, the **perpends** of three regular courses away from ends and
//!   openings: the step of each course's perpend from the one below it, dimensioned in its course
//!   and joined by a stepping arrow, so that the offset's size and its direction read at a
//!   glance (⅓ and ⅔ step opposite ways).
//!
//! Drawn in the column right of the elevation ([`super::sheet::COLUMN_LEFT`]); the elevation
//! circles each place enlarged and labels it with the detail's letter.

use super::dimension::{self, Axis, Point};
use super::elevation::{anchor_mark, Picture, LAYOUT_LINE_DASHES};
use super::locale::fill;
use super::sheet::{fitting_scale, scale_text, COLUMN_LEFT, RIGHT, TOP};
use super::svg::{Align, Svg, Text, CUT_FILL, HATCH, MEDIUM, THIN, WIDE};
use crate::asmrep::Align as Line;
use crate::compile::{CourseKind, Unit, UnitKind, EPS};
use std::ops::Range;

/// How many courses a detail shows: enough for two steps of the perpends.
const COURSES: usize = 3;
/// How much wall a detail shows along the courses, in modules (unit and head joint).
const WINDOW: f64 = 1.2;
/// How many bottom courses and how many places along them the perpends' detail may start at.
const MOST_STARTS: usize = 24;
const MOST_PLACES: i64 = 96;
/// The anchor mark's size in the foot's detail, relative to the elevation's.
pub(super) const MARK_SCALE: f64 = 2.5;
/// Paper room of a detail's courses: the column less its margins.
const ROOM: (f64, f64) = (RIGHT - COLUMN_LEFT - 4.0, 55.0);
/// Paper y of each detail's title, and the room between it and the detail's top course line
/// (above the foot: the LL tag and the shift's dimension).
const TITLES: [f64; 2] = [TOP + 6.0, TOP + 100.0];
const ABOVE: [f64; 2] = [24.0, 10.0];

/// What a detail enlarges.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Subject {
    Foot,
    Perpends,
}

pub(super) struct Enlarged {
    pub letter: char,
    pub scale: f64,
    subject: Subject,
    /// The wall shown, wall mm: `x` along it, `courses` up it.
    x: [f64; 2],
    courses: Range<usize>,
    /// Paper y of the title.
    title: f64,
}

/// The details of `picture`, lettered from `first`: the foot of LL, and the perpends when the
/// wall has three regular courses of a stretcher bond with room for them.
pub(super) fn details(picture: &Picture, first: char) -> Vec<Enlarged> {
    let mut details = Vec::new();
    let mut letter = first;
    let mut next = |subject: Subject, x: [f64; 2], courses: Range<usize>| {
        let top = picture.layout.courses[courses.end - 1].z_max;
        let bottom = picture.layout.courses[courses.start].z_min;
        let detail = Enlarged {
            letter,
            scale: fitting_scale(x[1] - x[0], top - bottom, ROOM),
            subject,
            x,
            courses,
            title: TITLES[slot(subject)],
        };
        letter = char::from_u32(letter as u32 + 1).unwrap_or(letter);
        detail
    };
    let layout = picture.layout;
    let module = picture.rules.block.length + picture.rules.pattern.head_joint;
    if layout.courses.is_empty() || module <= EPS {
        return details;
    }
    let line = layout.layout_line_x;
    // With a face beside the line, the detail shows mostly the wall that is laid from it.
    let (left, right) = match layout.reference_face_x {
        Some(face) if face > line + EPS => (0.9, 0.3),
        Some(face) if face < line - EPS => (0.3, 0.9),
        _ => (0.6, 0.6),
    };
    let foot = [line - left * module, line + right * module];
    details.push(next(Subject::Foot, foot, 0..layout.courses.len().min(COURSES)));
    let stretchers = picture.rules.pattern.courses.is_empty() && picture.rules.pattern.bond.keeps_overlap();
    if let Some((x, courses)) = stretchers.then(|| regular_patch(picture, module, foot)).flatten() {
        details.push(next(Subject::Perpends, x, courses));
    }
    details
}

/// Which place in the column a subject takes.
fn slot(subject: Subject) -> usize {
    match subject {
        Subject::Foot => 0,
        Subject::Perpends => 1,
    }
}

/// Three regular courses (or two) and a window along them where every unit is whole and no opening or
/// structure is near: the bond as it runs, away from ends. From the base up, from the wall's
/// middle outwards. The window starts just left of a perpend of its bottom course, so that the
/// steps up from it stay inside.
fn regular_patch(picture: &Picture, module: f64, foot: [f64; 2]) -> Option<([f64; 2], Range<usize>)> {
    // Two courses, one step, where a low wall has no three.
    (2..=COURSES)
        .rev()
        .find_map(|courses| regular_patch_of(picture, module, courses, foot))
}

/// As [`regular_patch`], `courses` high, clear of the foot's detail (`foot`, in the bottom
/// courses) so that the elevation's two circles do not overlap.
fn regular_patch_of(
    picture: &Picture,
    module: f64,
    courses: usize,
    foot: [f64; 2],
) -> Option<([f64; 2], Range<usize>)> {
    let layout = picture.layout;
    let width = WINDOW * module;
    let lead = 0.1 * module;
    let last = layout.courses.len().checked_sub(courses)?;
    let longest_joint = 3.0 * picture.rules.pattern.head_joint.max(1.0);
    // Bounded, so that the search stays a small part of drawing however large the wall: the
    // lowest courses, and places from the middle out.
    let steps = ((layout.length / module * 2.0) as i64).min(MOST_PLACES);
    for k in (0..=last.min(MOST_STARTS)).filter(|&k| {
        layout.courses[k..k + courses]
            .iter()
            .all(|c| c.kind == CourseKind::Regular)
    }) {
        for j in 0..=steps {
            let side = if j % 2 == 0 { 1.0 } else { -1.0 };
            let centre = layout.length / 2.0 + side * ((j + 1) / 2) as f64 * module / 2.0;
            // What is checked: the window, and a module to its left where its start may move.
            let checked = [centre - width / 2.0 - module, centre + width / 2.0];
            let over_foot = k < COURSES && checked[0] < foot[1] + module && checked[1] > foot[0] - module;
            if checked[0] < 0.0 || checked[1] > layout.length || over_foot {
                continue;
            }
            let whole = |c: usize| {
                let units: Vec<&Unit> = picture
                    .face_units(c)
                    .filter(|u| u.x[1] > checked[0] && u.x[0] < checked[1])
                    .collect();
                units.iter().all(|u| u.kind == UnitKind::Whole)
                    && units.windows(2).all(|p| p[1].x[0] - p[0].x[1] < longest_joint)
                    && units
                        .first()
                        .is_some_and(|u| u.x[0] <= checked[0] + longest_joint)
                    && units.last().is_some_and(|u| u.x[1] >= checked[1] - longest_joint)
            };
            if !(k..k + courses).all(whole) {
                continue;
            }
            let start = perpends(picture, k)
                .into_iter()
                .rfind(|&x| x > checked[0] + lead && x <= centre - width / 2.0 + lead);
            if let Some(start) = start {
                return Some(([start - lead, start - lead + width], k..k + courses));
            }
        }
    }
    None
}

/// The middles of course `c`'s head joints on the face, along the wall.
fn perpends(picture: &Picture, c: usize) -> Vec<f64> {
    let units: Vec<&Unit> = picture.face_units(c).collect();
    units
        .windows(2)
        .map(|pair| (pair[0].x[1] + pair[1].x[0]) / 2.0)
        .collect()
}

impl Enlarged {
    /// The wall the detail enlarges, wall mm: x from, x to, z from, z to.
    pub fn window(&self, picture: &Picture) -> [f64; 4] {
        [self.x[0], self.x[1], self.bottom(picture), self.top(picture)]
    }

    fn top(&self, picture: &Picture) -> f64 {
        picture.layout.courses[self.courses.end - 1].z_max
    }

    fn bottom(&self, picture: &Picture) -> f64 {
        picture.layout.courses[self.courses.start].z_min
    }

    fn px(&self, x: f64) -> f64 {
        (COLUMN_LEFT + RIGHT) / 2.0 + (x - (self.x[0] + self.x[1]) / 2.0) / self.scale
    }

    /// Paper y of wall height `z`, given the top of the courses shown.
    fn py(&self, top: f64, z: f64) -> f64 {
        self.title + ABOVE[slot(self.subject)] + (top - z) / self.scale
    }

    pub fn draw(&self, svg: &mut Svg, picture: &Picture) {
        let words = picture.locale.words();
        let title = match self.subject {
            Subject::Foot => words.detail_foot,
            Subject::Perpends => words.detail_perpends,
        };
        svg.text_group("enlarged-title");
        svg.text(
            Text::at(COLUMN_LEFT + 3.0, self.title, 2.8, Align::Start),
            &fill(title, &[&self.letter.to_string()]),
        );
        svg.text(
            Text::at(RIGHT - 3.0, self.title, 2.5, Align::End),
            &scale_text(self.scale),
        );
        svg.end();
        if self.subject == Subject::Foot {
            self.draw_structure(svg, picture);
        }
        self.draw_units(svg, picture);
        self.draw_breaks(svg, picture);
        match self.subject {
            Subject::Foot => {
                self.draw_line(svg, picture);
                let layout = picture.layout;
                let course = &layout.courses[0];
                let top = self.top(picture);
                anchor_mark(
                    svg,
                    picture,
                    self.px(layout.layout_line_x),
                    self.py(top, (course.z_min + course.z_max) / 2.0),
                    MARK_SCALE,
                    "foot-anchor-mark",
                );
            }
            Subject::Perpends => self.draw_steps(svg, picture),
        }
    }

    /// The part of `(from, to)` inside the window, if any.
    fn clip(&self, from: f64, to: f64) -> Option<(f64, f64)> {
        let (a, b) = (from.max(self.x[0]), to.min(self.x[1]));
        (b - a > EPS).then_some((a, b))
    }

    fn draw_structure(&self, svg: &mut Svg, picture: &Picture) {
        let Some((a, b)) = picture
            .structure
            .as_ref()
            .and_then(|s| self.clip(s.x_min, s.x_max))
        else {
            return;
        };
        let (top, bottom) = (self.top(picture), self.bottom(picture));
        svg.group("enlarged-structure", WIDE, HATCH);
        svg.rect(
            self.px(a),
            self.py(top, top),
            (b - a) / self.scale,
            (top - bottom) / self.scale,
        );
        svg.end();
    }

    fn draw_units(&self, svg: &mut Svg, picture: &Picture) {
        let top = self.top(picture);
        let shown: Vec<(&Unit, f64, f64)> = self
            .courses
            .clone()
            .flat_map(|c| picture.face_units(c))
            .filter_map(|u| self.clip(u.x[0], u.x[1]).map(|(a, b)| (u, a, b)))
            .collect();
        for (class, fill, cut) in [
            ("enlarged-units", "none", false),
            ("enlarged-cut-units", CUT_FILL, true),
        ] {
            svg.group(class, MEDIUM, fill);
            for &(u, a, b) in shown.iter().filter(|(u, ..)| (u.kind != UnitKind::Whole) == cut) {
                svg.rect(
                    self.px(a),
                    self.py(top, u.z[1]),
                    (b - a) / self.scale,
                    (u.z[1] - u.z[0]) / self.scale,
                );
            }
            svg.end();
        }
    }

    /// Break lines down both sides: the wall goes on beyond the detail.
    fn draw_breaks(&self, svg: &mut Svg, picture: &Picture) {
        let top = self.top(picture);
        let (y0, y1) = (self.py(top, top) - 2.0, self.py(top, self.bottom(picture)) + 2.0);
        let zig = 1.5;
        svg.group("enlarged-breaks", THIN, "none");
        for x in [self.px(self.x[0]), self.px(self.x[1])] {
            let mid = (y0 + y1) / 2.0;
            svg.path(
                &[
                    (x, y0),
                    (x, mid - zig),
                    (x - zig, mid - zig / 2.0),
                    (x + zig, mid + zig / 2.0),
                    (x, mid + zig),
                    (x, y1),
                ],
                false,
            );
        }
        svg.end();
    }

    /// LL with its tag, and when it is shifted, what it is set on and the shift dimensioned.
    fn draw_line(&self, svg: &mut Svg, picture: &Picture) {
        let layout = picture.layout;
        let top = self.top(picture);
        let line = layout.layout_line_x;
        let x = self.px(line);
        let (upper, lower) = (self.py(top, top) - 9.0, self.py(top, 0.0) + 4.0);
        svg.dashed_line((x, upper), (x, lower), MEDIUM, &LAYOUT_LINE_DASHES);
        let tag = 3.2;
        svg.group("enlarged-tag", MEDIUM, "#fff");
        svg.circle(x, upper - tag, tag);
        svg.end();
        svg.text_group("enlarged-tag-text");
        svg.text(Text::at(x, upper - tag + 1.05, 3.0, Align::Middle), "LL");
        svg.end();
        let shift = picture.rules.layout.shift;
        if shift.abs() <= EPS {
            return;
        }
        let reference = match (picture.rules.layout.align, layout.reference_face_x) {
            (Line::FinishFace, Some(face)) => face,
            _ => line - shift,
        };
        let rx = self.px(reference);
        // A face is drawn by the structure; a centre line is drawn thin, as centre lines are.
        if picture.rules.layout.align != Line::FinishFace {
            svg.dashed_line((rx, upper + 3.0), (rx, lower), THIN, &LAYOUT_LINE_DASHES);
            svg.text_group("enlarged-centre");
            let tag = picture.locale.words().centre_line;
            svg.text(Text::at(rx, upper + 2.0, 2.5, Align::Middle).halo(), tag);
            svg.end();
        }
        let at = self.py(top, top) - 4.0;
        let (a, b) = if rx < x { (rx, x) } else { (x, rx) };
        let feature = self.py(top, top);
        dimension::chain(
            svg,
            Axis::Horizontal,
            at,
            &[Point { along: a, feature }, Point { along: b, feature }],
            &[picture.locale.figure(shift.abs())],
        );
    }

    /// From the perpend nearest the window's left in the bottom course shown, each course's
    /// nearest perpend to the right of the one below: dimensioned in its course and joined by a
    /// stepping arrow. The step is the offset α × module, measured to the right.
    fn draw_steps(&self, svg: &mut Svg, picture: &Picture) {
        let layout = picture.layout;
        let top = self.top(picture);
        let joints = |c: usize| -> Vec<f64> {
            perpends(picture, c)
                .into_iter()
                .filter(|&x| self.clip(x - 1.0, x + 1.0).is_some())
                .collect()
        };
        let first = self.courses.start;
        let Some(mut below) = joints(first).into_iter().next() else {
            return;
        };
        let mut path = vec![(self.px(below), self.py(top, layout.courses[first].z_max))];
        for c in first + 1..self.courses.end {
            let Some(next) = joints(c).into_iter().find(|&x| x > below + EPS) else {
                break;
            };
            let course = &layout.courses[c];
            let height = course.z_max - course.z_min;
            let at = self.py(top, course.z_min + 0.7 * height);
            dimension::chain(
                svg,
                Axis::Horizontal,
                at,
                &[
                    Point {
                        along: self.px(below),
                        feature: self.py(top, layout.courses[c - 1].z_max),
                    },
                    Point {
                        along: self.px(next),
                        feature: self.py(top, course.z_min),
                    },
                ],
                &[picture.locale.figure(next - below)],
            );
            path.push((self.px(next), self.py(top, course.z_min + 0.3 * height)));
            below = next;
        }
        if path.len() < 2 {
            return;
        }
        svg.group("enlarged-steps", MEDIUM, "none");
        svg.path(&path, false);
        svg.end();
        let (&(x1, y1), &(x0, y0)) = (&path[path.len() - 1], &path[path.len() - 2]);
        let length = (x1 - x0).hypot(y1 - y0).max(EPS);
        let (ux, uy) = ((x1 - x0) / length, (y1 - y0) / length);
        let (head, wing) = (2.2, 0.9);
        svg.group("enlarged-steps-arrow", THIN, "#000");
        svg.path(
            &[
                (x1, y1),
                (x1 - head * ux - wing * uy, y1 - head * uy + wing * ux),
                (x1 - head * ux + wing * uy, y1 - head * uy - wing * ux),
            ],
            true,
        );
        svg.end();
    }
}
