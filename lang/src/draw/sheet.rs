//! The sheet: A3 landscape with a filing margin (ISO 5457), the elevation's field and its scale,
//! the bottom band of notes, unit detail, legend and title block.

use super::dimension::DIM_TEXT;
use super::locale::{fill, Locale};
use super::svg::{Align, Svg, Text, CUT_FILL, FRAME, HATCH, LINTEL_FILL, MEDIUM, THIN, WIDE};
use crate::format_length::svg_number;

pub(super) const WIDTH: f64 = 420.0;
pub(super) const HEIGHT: f64 = 297.0;

/// The drawing frame.
pub(super) const LEFT: f64 = 20.0;
pub(super) const TOP: f64 = 10.0;
pub(super) const RIGHT: f64 = 410.0;
pub(super) const BOTTOM: f64 = 287.0;
/// The top of the bottom band.
pub(super) const BAND: f64 = 227.0;
/// The bottom band's columns: notes, unit detail, legend over title block.
pub(super) const NOTES_RIGHT: f64 = 145.0;
pub(super) const DETAIL_RIGHT: f64 = 245.0;
const LEGEND_BOTTOM: f64 = 250.0;
/// The column right of the elevation, for the enlarged detail of the layout line's foot.
pub(super) const COLUMN_LEFT: f64 = 344.0;

/// Room around the elevation for its dimension chains (left, below), the gauge rod and its
/// levels (right), the layout line's tag and the joint callouts (above), mm.
const ROOM_LEFT: f64 = 26.0;
const ROOM_RIGHT: f64 = 45.5;
const ROOM_TOP: f64 = 24.0;
const ROOM_BOTTOM: f64 = 36.0;

/// The standard scales (ISO 5455, and 1:25 and 1:250 of building practice), as denominators.
const SCALES: [f64; 16] = [
    1.0, 2.0, 5.0, 10.0, 20.0, 25.0, 50.0, 100.0, 200.0, 250.0, 500.0, 1000.0, 2000.0, 2500.0, 5000.0,
    10000.0,
];

/// The largest standard scale at which `width` × `height` (mm) fits into `room` (paper mm);
/// past the list, whatever fits.
pub(super) fn fitting_scale(width: f64, height: f64, room: (f64, f64)) -> f64 {
    let need = (width / room.0).max(height / room.1).max(f64::MIN_POSITIVE);
    SCALES
        .into_iter()
        .find(|&s| s >= need)
        .unwrap_or_else(|| need.ceil())
}

/// The part of the wall's (x, z) plane the elevation shows, wall mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Extent {
    pub x_min: f64,
    pub x_max: f64,
    pub height: f64,
}

/// Wall-local (x, z) mm → paper mm, at 1 : `scale`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct View {
    pub scale: f64,
    /// Paper x of wall x = 0.
    origin: f64,
    /// Paper y of wall z = 0.
    base: f64,
}

impl View {
    pub fn x(&self, x: f64) -> f64 {
        self.origin + x / self.scale
    }

    pub fn y(&self, z: f64) -> f64 {
        self.base - z / self.scale
    }

    pub fn len(&self, mm: f64) -> f64 {
        mm / self.scale
    }
}

/// The elevation's view: `extent` at the largest scale that fits, centred in its field, which
/// ends `below` mm over the bottom band (room for the plans of a bond with headers).
pub(super) fn elevation_view(extent: Extent, below: f64) -> View {
    let (x0, x1) = (LEFT + ROOM_LEFT, COLUMN_LEFT - ROOM_RIGHT);
    let (y0, y1) = (TOP + ROOM_TOP, BAND - ROOM_BOTTOM - below);
    let width = extent.x_max - extent.x_min;
    let scale = fitting_scale(width, extent.height, (x1 - x0, y1 - y0));
    let left = (x0 + x1) / 2.0 - width / scale / 2.0;
    View {
        scale,
        origin: left - extent.x_min / scale,
        base: (y0 + y1) / 2.0 + extent.height / scale / 2.0,
    }
}

/// `1:20`.
pub(super) fn scale_text(scale: f64) -> String {
    format!("1:{}", svg_number(scale, 2))
}

/// The frame, the bottom band's boxes and the detail column, which ends `below` mm over the
/// bottom band (the plans' strip).
pub(super) fn frame(svg: &mut Svg, below: f64) {
    svg.group("frame", FRAME, "none");
    svg.rect(LEFT, TOP, RIGHT - LEFT, BOTTOM - TOP);
    svg.line(LEFT, BAND, RIGHT, BAND);
    svg.end();
    svg.group("band", MEDIUM, "none");
    svg.line(NOTES_RIGHT, BAND, NOTES_RIGHT, BOTTOM);
    svg.line(DETAIL_RIGHT, BAND, DETAIL_RIGHT, BOTTOM);
    svg.line(DETAIL_RIGHT, LEGEND_BOTTOM, RIGHT, LEGEND_BOTTOM);
    svg.line(COLUMN_LEFT, TOP, COLUMN_LEFT, BAND - below);
    svg.end();
}

/// What each drawing convention means; nothing here depends on the rules.
pub(super) fn legend(svg: &mut Svg, locale: Locale) {
    let words = locale.words();
    let (x, y) = (DETAIL_RIGHT + 3.0, BAND + 5.0);
    svg.text_group("legend-text");
    svg.text(Text::at(x, y, 2.8, Align::Start), words.legend);
    let items = [
        (0.0, 9.5, words.whole_unit),
        (52.0, 9.5, words.cut_unit),
        (104.0, 9.5, words.opening),
        (0.0, 16.0, words.existing_structure),
        (52.0, 16.0, words.layout_line_ll),
        (104.0, 16.0, words.lintel),
    ];
    for &(dx, dy, label) in &items {
        svg.text(Text::at(x + dx + 10.0, y + dy, DIM_TEXT, Align::Start), label);
    }
    svg.end();
    let swatch = |i: usize| (x + items[i].0, y + items[i].1 - 2.8, 8.0, 3.4);
    svg.group("legend-swatches", THIN, "none");
    let (sx, sy, w, h) = swatch(0);
    svg.rect(sx, sy, w, h);
    let (sx, sy, w, h) = swatch(1);
    svg.filled_rect(sx, sy, w, h, CUT_FILL);
    svg.end();
    svg.group("legend-opening", WIDE, "none");
    let (sx, sy, w, h) = swatch(2);
    svg.rect(sx, sy, w, h);
    svg.end();
    svg.group("legend-cross", THIN, "none");
    svg.line(sx, sy, sx + w, sy + h);
    svg.line(sx, sy + h, sx + w, sy);
    svg.end();
    svg.group("legend-structure", WIDE, HATCH);
    let (sx, sy, w, h) = swatch(3);
    svg.rect(sx, sy, w, h);
    svg.end();
    svg.group("legend-lintel", WIDE, LINTEL_FILL);
    let (sx, sy, w, h) = swatch(5);
    svg.rect(sx, sy, w, h);
    svg.end();
    let (sx, sy, w, h) = swatch(4);
    svg.dashed_line(
        (sx, sy + h / 2.0),
        (sx + w, sy + h / 2.0),
        MEDIUM,
        &super::elevation::LAYOUT_LINE_DASHES,
    );
}

/// The title block's contents.
pub(super) struct Title<'a> {
    pub project: &'a str,
    pub wall: &'a str,
    pub drawing_number: &'a str,
    pub scale: f64,
    pub detail_scale: f64,
    /// The enlarged details: their letters and scales.
    pub enlarged: Vec<(char, f64)>,
    pub locale: Locale,
}

/// The title block (after ISO 7200): project; title; drawing number, scales, sheet, units.
pub(super) fn title_block(svg: &mut Svg, title: &Title) {
    let (x0, x1, y0, y1) = (DETAIL_RIGHT, RIGHT, LEGEND_BOTTOM, BOTTOM);
    let rows = [y0 + 8.0, y0 + 22.0];
    let cells = [x0, x0 + 45.0, x0 + 95.0, x0 + 125.0, x1];
    svg.group("title-block", MEDIUM, "none");
    for &y in &rows {
        svg.line(x0, y, x1, y);
    }
    for &x in &cells[1..cells.len() - 1] {
        svg.line(x, rows[1], x, y1);
    }
    svg.end();
    let (locale, words) = (title.locale, title.locale.words());
    svg.text_group("title-text");
    let small = |x: f64, y: f64| Text::at(x + 1.5, y + 2.8, 1.8, Align::Start);
    svg.text(small(x0, y0), words.project);
    svg.text(Text::at(x0 + 16.0, y0 + 5.8, 3.5, Align::Start), title.project);
    svg.text(small(x0, rows[0]), words.title);
    svg.text(
        Text::at(x0 + 3.0, rows[0] + 8.5, 4.5, Align::Start),
        &fill(words.drawing_title, &[title.wall]),
    );
    svg.text(
        Text::at(x0 + 3.0, rows[0] + 12.6, DIM_TEXT, Align::Start),
        words.drawing_contents,
    );
    let fields = [
        (words.drawing_number, title.drawing_number.to_string()),
        (
            words.scale,
            std::iter::once(format!(
                "{}, A {}",
                scale_text(title.scale),
                scale_text(title.detail_scale)
            ))
            .chain(
                title
                    .enlarged
                    .iter()
                    .map(|&(letter, scale)| format!("{letter} {}", scale_text(scale))),
            )
            .collect::<Vec<_>>()
            .join(", "),
        ),
        (words.sheet, "A3".to_string()),
        (words.dimensions, locale.dimensions().to_string()),
    ];
    for (i, (label, value)) in fields.iter().enumerate() {
        svg.text(small(cells[i], rows[1]), label);
        svg.text(Text::at(cells[i] + 3.0, rows[1] + 10.5, 3.5, Align::Start), value);
    }
    svg.end();
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_scale_is_the_largest_standard_one_that_fits() {
        assert_eq!(fitting_scale(6300.0, 3000.0, (356.0, 167.0)), 20.0);
        assert_eq!(fitting_scale(6300.0, 3000.0, (250.0, 167.0)), 50.0);
        assert_eq!(fitting_scale(100.0, 50.0, (356.0, 167.0)), 1.0);
        assert_eq!(fitting_scale(1e9, 10.0, (100.0, 100.0)), 1e7);
    }

    #[test]
    fn a_view_maps_the_wall_base_down_the_paper_and_centres_the_extent() {
        let view = elevation_view(
            Extent {
                x_min: 0.0,
                x_max: 6300.0,
                height: 3000.0,
            },
            0.0,
        );
        assert_eq!(view.scale, 25.0);
        let (x0, x1) = (view.x(0.0), view.x(6300.0));
        let centre = (LEFT + ROOM_LEFT + COLUMN_LEFT - ROOM_RIGHT) / 2.0;
        assert!(((x0 + x1) / 2.0 - centre).abs() < 1e-9);
        assert!((x1 - x0 - 252.0).abs() < 1e-9);
        assert!(
            x1 <= COLUMN_LEFT - ROOM_RIGHT + 1e-9,
            "clear of the detail column"
        );
        assert!(view.y(3000.0) < view.y(0.0) && (view.y(0.0) - view.y(3000.0) - 120.0).abs() < 1e-9);
        assert!(view.y(3000.0) >= TOP + ROOM_TOP && view.y(0.0) <= BAND - ROOM_BOTTOM);
    }
}
