//! Dimension chains as architects draw them: a thin dimension line, thin extension lines that
//! stop short of the feature, 45° ticks, the value above the line (outside it when the span is
//! too short for its text).

use super::svg::{text_width, Align, Svg, Text, MEDIUM, THIN};

/// Text size of dimension values, mm.
pub(super) const DIM_TEXT: f64 = 3.0;
/// Gap between a feature and its extension line, and how far the extension line runs past the
/// dimension line, mm.
const GAP: f64 = 1.0;
const OVERSHOOT: f64 = 1.5;
/// Half the length of a tick along each axis, mm.
const TICK: f64 = 0.9;

/// Which way the chain runs on the paper.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Axis {
    /// Along paper x; `at` is the paper y of the dimension line.
    Horizontal,
    /// Along paper y; `at` is the paper x of the dimension line.
    Vertical,
}

/// One point of a chain: its place along the axis and where the feature it measures lies
/// across it (where the extension line starts), both paper mm.
#[derive(Debug, Clone, Copy)]
pub(super) struct Point {
    pub along: f64,
    pub feature: f64,
}

/// Whether `label` fits inside a segment `length` paper mm long.
pub(super) fn fits(label: &str, length: f64) -> bool {
    length.abs() >= text_width(label, DIM_TEXT) + 1.0
}

/// Draws the chain through `points` (sorted along the axis), segment `i` labelled `labels[i]`
/// (an empty label: none).
pub(super) fn chain(svg: &mut Svg, axis: Axis, at: f64, points: &[Point], labels: &[String]) {
    debug_assert_eq!(labels.len() + 1, points.len().max(1));
    let xy = |along: f64, across: f64| match axis {
        Axis::Horizontal => (along, across),
        Axis::Vertical => (across, along),
    };
    let (Some(first), Some(last)) = (points.first(), points.last()) else {
        return;
    };
    svg.group("dimension", THIN, "none");
    let (a, b) = (xy(first.along, at), xy(last.along, at));
    svg.line(a.0, a.1, b.0, b.1);
    for p in points {
        let side = (at - p.feature).signum();
        let (from, to) = (
            xy(p.along, p.feature + side * GAP),
            xy(p.along, at + side * OVERSHOOT),
        );
        svg.line(from.0, from.1, to.0, to.1);
    }
    svg.end();
    svg.group("dimension-ticks", MEDIUM, "none");
    for p in points {
        let (x, y) = xy(p.along, at);
        svg.line(x - TICK, y + TICK, x + TICK, y - TICK);
    }
    svg.end();
    svg.text_group("dimension-text");
    for (pair, label) in points.windows(2).zip(labels) {
        if label.is_empty() {
            continue;
        }
        let (lo, hi) = (pair[0].along, pair[1].along);
        let fits = fits(label, hi - lo);
        // Horizontal text sits above the line; vertical text, read from the right, to its left.
        let (along, align) = match (fits, axis) {
            (true, _) => ((lo + hi) / 2.0, Align::Middle),
            (false, Axis::Horizontal) => (hi + 2.0, Align::Start),
            (false, Axis::Vertical) => (lo - 2.0, Align::Start),
        };
        let (x, y) = xy(along, at - 0.8);
        let text = Text::at(x, y, DIM_TEXT, align).halo();
        svg.text(
            if axis == Axis::Vertical {
                text.vertical()
            } else {
                text
            },
            label,
        );
    }
    svg.end();
}
