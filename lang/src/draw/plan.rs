//! Detail B, for a bond with headers: the plan of one course of each kind at the wall's start,
//! as laid, so that the bond through the wall (which an elevation cannot show: two leaves, or
//! headers through both) can be read from the drawing. Drawn in a strip under the elevation.

use super::locale::{fill, Locale};
use super::sheet::{fitting_scale, scale_text, LEFT, RIGHT};
use super::svg::{Align, Svg, Text, CUT_FILL, MEDIUM};
use crate::asmrep::{AsmRep, CourseLay};
use crate::compile::leaves::CourseRule;
use crate::compile::{CourseKind, UnitKind, WallLayout};

/// The strip's height on the sheet, mm: what the elevation's field gives up for it.
pub(super) const STRIP: f64 = 30.0;
/// How much of the wall each plan shows: a few bonds' repeats, mm of wall.
const SHOWN: f64 = 1500.0;
/// Room beside and between the plans for their titles, mm of paper.
const TITLE: f64 = 7.0;
const GAP: f64 = 10.0;

pub(super) struct Plans<'l> {
    layout: &'l WallLayout,
    /// The first regular course of each kind, with its words.
    courses: Vec<(usize, &'static str)>,
    scale: f64,
    locale: Locale,
}

impl<'l> Plans<'l> {
    /// The plans of `layout`; `None` for a bond of one leaf of stretchers, which the elevation
    /// shows whole.
    pub fn new(rules: &AsmRep, layout: &'l WallLayout, locale: Locale) -> Option<Plans<'l>> {
        if rules.pattern.courses.is_empty() {
            return None;
        }
        let mut courses = Vec::new();
        for lay in [CourseLay::Stretcher, CourseLay::Header, CourseLay::Flemish] {
            let first = (0..layout.courses.len()).find(|&c| {
                layout.courses[c].kind == CourseKind::Regular && CourseRule::of(rules, c).lay == lay
            });
            if let Some(c) = first {
                courses.push((c, locale.words().course(lay)));
            }
        }
        let width = (RIGHT - LEFT - GAP) / courses.len().max(1) as f64 - GAP;
        let shown = SHOWN.min(layout.length);
        let scale = fitting_scale(shown, layout.thickness, (width, STRIP - TITLE - 4.0));
        Some(Plans {
            layout,
            courses,
            scale,
            locale,
        })
    }

    /// Draws the plans in the strip whose top is `top`.
    pub fn draw(&self, svg: &mut Svg, top: f64) {
        let s = self.scale;
        let shown = SHOWN.min(self.layout.length);
        let width = (RIGHT - LEFT - GAP) / self.courses.len().max(1) as f64;
        for (k, &(c, words)) in self.courses.iter().enumerate() {
            let left = LEFT + GAP + k as f64 * width;
            svg.text_group("plan-title");
            svg.text(
                Text::at(left, top + 4.0, 2.5, Align::Start),
                &fill(
                    self.locale.words().plan_title,
                    &[&(k + 1).to_string(), &(c + 1).to_string(), words, &scale_text(s)],
                ),
            );
            svg.end();
            let y0 = top + TITLE;
            svg.group("plan-units", MEDIUM, "none");
            let course = &self.layout.courses[c];
            for u in &self.layout.units[course.units.start as usize..course.units.end as usize] {
                if u.x[0] >= shown {
                    break;
                }
                let x1 = u.x[1].min(shown);
                // The face at y = 0 is drawn at the bottom, as a plan is read from outside.
                let (px, py) = (left + u.x[0] / s, y0 + (self.layout.thickness - u.y[1]) / s);
                let (w, h) = ((x1 - u.x[0]) / s, (u.y[1] - u.y[0]) / s);
                if u.kind == UnitKind::Whole {
                    svg.rect(px, py, w, h);
                } else {
                    svg.filled_rect(px, py, w, h, CUT_FILL);
                }
            }
            svg.end();
        }
    }
}
