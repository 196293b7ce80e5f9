//! Detail A: the unit in front view (length × height) and end view (width × height),
//! dimensioned, at a scale of its own. The elevation cannot show the unit's width.

use super::dimension::{self, Axis, Point};
use super::locale::Locale;
use super::sheet::{fitting_scale, scale_text, BAND, BOTTOM, DETAIL_RIGHT, NOTES_RIGHT};
use super::svg::{Align, Svg, Text, WIDE};
use crate::asmrep::Block;

/// Between the two views, and the room their dimensions take, mm.
const GAP: f64 = 9.0;
const DIM_ROOM: f64 = 9.0;
/// How far under the views their horizontal dimensions lie, mm.
const DIM_BELOW: f64 = 5.0;
/// The field of the views: under the heading, inside the detail's box.
const FIELD_TOP: f64 = BAND + 8.0;
const FIELD_BOTTOM: f64 = BOTTOM - 3.0;

pub(super) struct UnitDetail {
    length: f64,
    width: f64,
    height: f64,
    scale: f64,
}

impl UnitDetail {
    pub fn new(block: &Block) -> UnitDetail {
        let room = (
            DETAIL_RIGHT - NOTES_RIGHT - 2.0 * DIM_ROOM - GAP,
            FIELD_BOTTOM - FIELD_TOP - DIM_ROOM,
        );
        UnitDetail {
            length: block.length,
            width: block.width,
            height: block.height,
            scale: fitting_scale(block.length + block.width, block.height, room),
        }
    }

    pub fn scale(&self) -> f64 {
        self.scale
    }

    /// The front view's left and top edge, and the unit's length, width and height on paper.
    fn placement(&self) -> (f64, f64, f64, f64, f64) {
        let s = self.scale;
        let (l, w, h) = (self.length / s, self.width / s, self.height / s);
        let left = (NOTES_RIGHT + DETAIL_RIGHT) / 2.0 - (l + GAP + w) / 2.0 + DIM_ROOM / 2.0;
        let top = (FIELD_TOP + FIELD_BOTTOM - DIM_ROOM) / 2.0 - h / 2.0;
        (left, top, l, w, h)
    }

    /// The middle of the width's dimension line, under the end view (where a clipped sheet is
    /// cut).
    pub fn width_dimension(&self) -> (f64, f64) {
        let (left, top, l, w, h) = self.placement();
        (left + l + GAP + w / 2.0, top + h + DIM_BELOW)
    }

    pub fn draw(&self, svg: &mut Svg, locale: Locale) {
        let s = self.scale;
        let (left, top, l, w, h) = self.placement();
        let (bottom, end_left) = (top + h, left + l + GAP);
        svg.text_group("detail-title");
        svg.text(
            Text::at(NOTES_RIGHT + 3.0, BAND + 5.0, 2.8, Align::Start),
            locale.words().detail_unit,
        );
        svg.text(
            Text::at(DETAIL_RIGHT - 3.0, BAND + 5.0, 2.5, Align::End),
            &scale_text(s),
        );
        svg.end();
        svg.group("detail-unit", WIDE, "none");
        svg.rect(left, top, l, h);
        svg.rect(end_left, top, w, h);
        svg.end();
        let below = bottom + DIM_BELOW;
        let dimension = |svg: &mut Svg, axis: Axis, at: f64, (a, b): (f64, f64), feature: f64, mm: f64| {
            let points = [Point { along: a, feature }, Point { along: b, feature }];
            dimension::chain(svg, axis, at, &points, &[locale.figure(mm)]);
        };
        dimension(
            svg,
            Axis::Horizontal,
            below,
            (left, left + l),
            bottom,
            self.length,
        );
        dimension(
            svg,
            Axis::Horizontal,
            below,
            (end_left, end_left + w),
            bottom,
            self.width,
        );
        dimension(svg, Axis::Vertical, left - 5.0, (top, bottom), left, self.height);
    }
}
