//! A small SVG writer in paper millimetres: pens of ISO 128 line widths, text in the embedded
//! font, every number with two decimals (a hundredth of a paper millimetre is far below a pixel
//! at any resolution we rasterise to), so the output is byte-identical for identical inputs.

use super::look::{self, Hand, Look, HAND_FONT_FAMILY};
use super::FONT_FAMILY;
use crate::format_length::svg_number;
use crate::render::escape;
use std::fmt::Write as _;

/// A paper length, mm, as written.
pub(super) fn n(v: f64) -> String {
    svg_number(v, 2)
}

/// A line width, mm (ISO 128 series).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Pen(pub f64);

/// Hatching.
pub(super) const HAIR: Pen = Pen(0.13);
/// Unit outlines, dimension and extension lines, leaders.
pub(super) const THIN: Pen = Pen(0.18);
/// The wall's outline, dimension ticks, the layout line, inner lines of the title block.
pub(super) const MEDIUM: Pen = Pen(0.35);
/// Cut edges: openings and the reference structure.
pub(super) const WIDE: Pen = Pen(0.5);
/// The drawing frame and the title block's border.
pub(super) const FRAME: Pen = Pen(0.7);

/// The `id` of the 45° hatch pattern (see [`Svg::new`]).
pub(super) const HATCH: &str = "url(#hatch)";
/// The grey that marks a cut unit.
pub(super) const CUT_FILL: &str = "#c8c8c8";
/// A lintel's darker grey (precast concrete, as masons' drawings shade it), under a wide outline.
pub(super) const LINTEL_FILL: &str = "#8c8c8c";

/// Horizontal alignment of a text line.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Align {
    Start,
    Middle,
    End,
}

/// One text line: where, how large (the font size, mm), aligned how, turned by 90° or not.
#[derive(Debug, Clone, Copy)]
pub(super) struct Text {
    pub x: f64,
    pub y: f64,
    pub size: f64,
    pub align: Align,
    /// Reads bottom to top (a vertical dimension).
    pub vertical: bool,
    /// Drawn over a white halo so that lines behind it do not cut it.
    pub halo: bool,
}

impl Text {
    pub fn at(x: f64, y: f64, size: f64, align: Align) -> Text {
        Text {
            x,
            y,
            size,
            align,
            vertical: false,
            halo: false,
        }
    }

    pub fn halo(self) -> Text {
        Text { halo: true, ..self }
    }

    pub fn vertical(self) -> Text {
        Text {
            vertical: true,
            ..self
        }
    }
}

/// The width, mm, a line of text takes: an estimate from DejaVu Sans's mean advance (digits are
/// 0.64 em, lower case about 0.55 em), enough to keep labels clear of each other. The hand-drawn
/// look's Comic Neue is narrower (digits 0.51 em, lower case 0.46 em): the estimate holds.
pub(super) fn text_width(text: &str, size: f64) -> f64 {
    text.chars().count() as f64 * 0.6 * size
}

pub(super) struct Svg {
    out: String,
    /// The hand that draws the shapes, in the hand-drawn look.
    hand: Option<Hand>,
    /// Whether each open group fills its shapes (a hand-drawn rectangle then needs a fill under
    /// its strokes).
    filled: Vec<bool>,
    /// What the look closes after the content.
    close: String,
}

impl Svg {
    /// A sheet of `width` × `height` mm, white (a scan: off-white), with the hatch pattern
    /// defined, in `look` (a clipped sheet is cut through `cut_through`, paper mm).
    pub fn new(width: f64, height: f64, title: &str, look: Look, cut_through: (f64, f64)) -> Svg {
        let wrapping = look::wrapping(look, width, height, cut_through);
        let mut out = String::with_capacity(256 * 1024);
        let hand = Hand::new(look);
        let family = if hand.is_some() {
            format!("{HAND_FONT_FAMILY}, {FONT_FAMILY}")
        } else {
            FONT_FAMILY.to_string()
        };
        let _ = writeln!(
            out,
            r##"<svg xmlns="http://www.w3.org/2000/svg" width="{w}mm" height="{h}mm" viewBox="0 0 {w} {h}" font-family="{family}, sans-serif">"##,
            w = n(width),
            h = n(height)
        );
        let _ = writeln!(out, "<title>{}</title>", escape(title));
        let _ = writeln!(
            out,
            r##"<defs><pattern id="hatch" patternUnits="userSpaceOnUse" width="1.5" height="1.5" patternTransform="rotate(45)"><line x1="0.75" y1="0" x2="0.75" y2="1.5" stroke="#000" stroke-width="{}"/></pattern>{}</defs>"##,
            n(HAIR.0),
            wrapping.defs
        );
        out.push_str(&wrapping.open);
        let _ = writeln!(
            out,
            r##"<rect x="0" y="0" width="{}" height="{}" fill="{}"/>"##,
            n(width),
            n(height),
            wrapping.paper
        );
        out.push_str(&wrapping.open_content);
        Svg {
            out,
            hand,
            filled: Vec::new(),
            close: wrapping.close,
        }
    }

    pub fn finish(mut self) -> String {
        self.out.push_str(&self.close);
        self.out.push_str("</svg>\n");
        self.out
    }

    /// Opens a group of what `class` names, whose shapes are stroked with `pen` (black) and
    /// filled with `fill`.
    pub fn group(&mut self, class: &str, pen: Pen, fill: &str) {
        self.filled.push(fill != "none");
        let _ = writeln!(
            self.out,
            r##"<g class="{class}" stroke="#000" stroke-width="{}" fill="{fill}">"##,
            n(pen.0)
        );
    }

    /// Opens a group of text (black, no stroke).
    pub fn text_group(&mut self, class: &str) {
        self.filled.push(false);
        let _ = writeln!(self.out, r##"<g class="{class}" fill="#000" stroke="none">"##);
    }

    pub fn end(&mut self) {
        self.filled.pop();
        self.out.push_str("</g>\n");
    }

    /// Hand-drawn strokes along `points` (closed back to the first when `closed`), each as
    /// its own path carrying `attributes`.
    fn strokes(&mut self, points: &[(f64, f64)], closed: bool, attributes: &str) -> bool {
        let Some(hand) = &mut self.hand else {
            return false;
        };
        let ends = points.len() - usize::from(!closed);
        for i in 0..ends {
            let d = hand.stroke(points[i], points[(i + 1) % points.len()]);
            let _ = writeln!(self.out, r#"<path d="{d}"{attributes}/>"#);
        }
        true
    }

    /// A hand-drawn rectangle: its fill (when `fill` is given or the group fills) under four
    /// strokes.
    fn hand_rect(&mut self, x: f64, y: f64, width: f64, height: f64, fill: Option<&str>) -> bool {
        let Some(hand) = &mut self.hand else {
            return false;
        };
        let corners = [(x, y), (x + width, y), (x + width, y + height), (x, y + height)];
        let fill_attribute = match fill {
            Some(fill) => Some(format!(r#" fill="{fill}""#)),
            None if self.filled.last() == Some(&true) => Some(String::new()),
            None => None,
        };
        if let Some(fill_attribute) = fill_attribute {
            let d = hand.outline(&corners);
            let _ = writeln!(self.out, r#"<path d="{d}" stroke="none"{fill_attribute}/>"#);
        }
        self.strokes(&corners, true, r#" fill="none""#)
    }

    pub fn line(&mut self, x1: f64, y1: f64, x2: f64, y2: f64) {
        // Unfilled: a bowed line in a filled group would fill the sliver under its bow.
        if self.strokes(&[(x1, y1), (x2, y2)], false, r#" fill="none""#) {
            return;
        }
        let _ = writeln!(
            self.out,
            r#"<line x1="{}" y1="{}" x2="{}" y2="{}"/>"#,
            n(x1),
            n(y1),
            n(x2),
            n(y2)
        );
    }

    /// A line drawn with its own pen and dash pattern (lengths in mm), inside any group.
    pub fn dashed_line(&mut self, (x1, y1): (f64, f64), (x2, y2): (f64, f64), pen: Pen, dashes: &[f64]) {
        let dashes: Vec<String> = dashes.iter().map(|&d| n(d)).collect();
        let attributes = format!(
            r##" fill="none" stroke="#000" stroke-width="{}" stroke-dasharray="{}""##,
            n(pen.0),
            dashes.join(" ")
        );
        if self.strokes(&[(x1, y1), (x2, y2)], false, &attributes) {
            return;
        }
        let _ = writeln!(
            self.out,
            r##"<line x1="{}" y1="{}" x2="{}" y2="{}" stroke="#000" stroke-width="{}" stroke-dasharray="{}"/>"##,
            n(x1),
            n(y1),
            n(x2),
            n(y2),
            n(pen.0),
            dashes.join(" ")
        );
    }

    pub fn rect(&mut self, x: f64, y: f64, width: f64, height: f64) {
        if self.hand_rect(x, y, width, height, None) {
            return;
        }
        let _ = writeln!(
            self.out,
            r#"<rect x="{}" y="{}" width="{}" height="{}"/>"#,
            n(x),
            n(y),
            n(width),
            n(height)
        );
    }

    /// Rectangles (x, y, width, height) as one path (each by hand in the hand-drawn look);
    /// none, nothing.
    pub fn rects(&mut self, rects: &[[f64; 4]]) {
        if self.hand.is_some() {
            for &[x, y, width, height] in rects {
                self.rect(x, y, width, height);
            }
            return;
        }
        if rects.is_empty() {
            return;
        }
        self.out.push_str(r#"<path d=""#);
        for (i, [x, y, w, h]) in rects.iter().enumerate() {
            let space = if i == 0 { "" } else { " " };
            let _ = write!(
                self.out,
                "{space}M{} {}h{}v{}h{}z",
                n(*x),
                n(*y),
                n(*w),
                n(*h),
                n(-w)
            );
        }
        self.out.push_str("\"/>\n");
    }

    /// A rectangle with its own fill, inside any group.
    pub fn filled_rect(&mut self, x: f64, y: f64, width: f64, height: f64, fill: &str) {
        if self.hand_rect(x, y, width, height, Some(fill)) {
            return;
        }
        let _ = writeln!(
            self.out,
            r#"<rect x="{}" y="{}" width="{}" height="{}" fill="{fill}"/>"#,
            n(x),
            n(y),
            n(width),
            n(height)
        );
    }

    pub fn circle(&mut self, cx: f64, cy: f64, r: f64) {
        if let Some(hand) = &mut self.hand {
            let d = hand.circle(cx, cy, r);
            let _ = writeln!(self.out, r#"<path d="{d}"/>"#);
            return;
        }
        let _ = writeln!(
            self.out,
            r#"<circle cx="{}" cy="{}" r="{}"/>"#,
            n(cx),
            n(cy),
            n(r)
        );
    }

    /// An open (`closed = false`) or closed outline through `points`.
    pub fn path(&mut self, points: &[(f64, f64)], closed: bool) {
        if let Some(hand) = &mut self.hand {
            let d = hand.polyline(points, closed);
            let _ = writeln!(self.out, r#"<path d="{d}"/>"#);
            return;
        }
        let mut d = String::with_capacity(points.len() * 16);
        for (i, &(x, y)) in points.iter().enumerate() {
            let _ = write!(d, "{}{} {}", if i == 0 { "M" } else { " L" }, n(x), n(y));
        }
        if closed {
            d.push_str(" Z");
        }
        let _ = writeln!(self.out, r#"<path d="{d}"/>"#);
    }

    pub fn text(&mut self, at: Text, text: &str) {
        let anchor = match at.align {
            Align::Start => "start",
            Align::Middle => "middle",
            Align::End => "end",
        };
        let (x, y) = (n(at.x), n(at.y));
        let size = if self.hand.is_some() {
            at.size * look::HAND_TEXT_SCALE
        } else {
            at.size
        };
        let _ = write!(
            self.out,
            r#"<text x="{x}" y="{y}" font-size="{}" text-anchor="{anchor}""#,
            n(size)
        );
        if at.vertical {
            let _ = write!(self.out, r#" transform="rotate(-90 {x} {y})""#);
        }
        if at.halo {
            let _ = write!(
                self.out,
                r##" stroke="#fff" stroke-width="{}" stroke-linejoin="round" paint-order="stroke""##,
                n(size * 0.25)
            );
        }
        let _ = writeln!(self.out, ">{}</text>", escape(text));
    }
}
