//! What a model reads at a glance: on every benchmark sheet (`examples/eval`), rasterised at the
//! resolution the benchmark sends, each anchor mark and each dimension figure is measured in
//! pixels: the figures of the dimension chains and the levels beside the gauge rod. Each element is rasterised alone, over the paper around it, so that what is measured
//! is its own ink.

use crate::eval::read_sheet;
use crate::raster::{svg_to_png, PngSize};
use std::path::{Path, PathBuf};

/// The resolution the benchmark and `asmc draw` use by default.
const DPI: f32 = 120.0;
/// The least height of a dimension figure's ink (its digits' height), px.
const FIGURE_MIN_PX: u32 = 10;
/// The least extent of an anchor mark's ink on the elevation (its larger side, and its smaller),
/// px; and in the enlarged detail of the layout line's foot.
const MARK_MIN_PX: (u32, u32) = (20, 10);
const DETAIL_MARK_MIN_PX: (u32, u32) = (50, 25);
/// The paper around an element that is rasterised with it, mm.
const AROUND: f64 = 40.0;

/// An element of the sheet: the group that opens it (pen, fill) and its own line.
struct Element {
    group: String,
    line: String,
}

/// The elements inside every group of `class` (each group opens on a line of its own and closes
/// with `</g>`, as the drawing's writer puts them).
fn elements(svg: &str, class: &str) -> Vec<Element> {
    let opening = format!(r#"<g class="{class}""#);
    let mut found = Vec::new();
    let mut group: Option<&str> = None;
    for line in svg.lines() {
        match group {
            None if line.starts_with(&opening) => group = Some(line),
            Some(_) if line == "</g>" => group = None,
            Some(open) => found.push(Element {
                group: open.to_string(),
                line: line.to_string(),
            }),
            None => {}
        }
    }
    found
}

/// The value of `name="…"` in an element's line.
fn attribute(line: &str, name: &str) -> Option<f64> {
    let start = line.find(&format!(" {name}=\""))? + name.len() + 3;
    line[start..].split('"').next()?.parse().ok()
}

/// Where an element lies on the paper, mm: a text's anchor, a circle's centre, a path's start.
fn place(line: &str) -> (f64, f64) {
    if let (Some(x), Some(y)) = (attribute(line, "x"), attribute(line, "y")) {
        return (x, y);
    }
    if let (Some(x), Some(y)) = (attribute(line, "cx"), attribute(line, "cy")) {
        return (x, y);
    }
    let d = line.split(" d=\"M").nth(1).expect("a text, a circle or a path");
    let mut numbers = d.split([' ', 'L', '"']).filter_map(|n| n.parse::<f64>().ok());
    (numbers.next().unwrap(), numbers.next().unwrap())
}

/// The font families the sheet names (a hand-drawn sheet's first).
fn font_family(sheet: &str) -> &str {
    let start = sheet.find(r#"font-family=""#).expect("the sheet names its font") + 13;
    sheet[start..].split('"').next().unwrap()
}

/// The width and height, px, of the ink of `elements` rasterised alone, each in its group, in
/// the sheet's font, over the paper `AROUND` mm round `at`.
fn ink(elements: &[&Element], font: &str, at: (f64, f64)) -> (u32, u32) {
    let (x, y) = (at.0 - AROUND, at.1 - AROUND);
    let side = 2.0 * AROUND;
    let mut svg = format!(
        r#"<svg xmlns="http://www.w3.org/2000/svg" width="{side}mm" height="{side}mm" viewBox="{x} {y} {side} {side}" font-family="{font}">"#
    );
    for e in elements {
        svg.push_str(&e.group);
        svg.push_str(&e.line);
        svg.push_str("</g>");
    }
    svg.push_str("</svg>");
    let png = svg_to_png(&svg, PngSize::Dpi(DPI)).expect("the element rasterises");
    let pixmap = tiny_skia::Pixmap::decode_png(&png).expect("a PNG");
    let (mut x0, mut y0, mut x1, mut y1) = (u32::MAX, u32::MAX, 0, 0);
    for (i, p) in pixmap.pixels().iter().enumerate() {
        if p.red() < 128 {
            let (px, py) = (i as u32 % pixmap.width(), i as u32 / pixmap.width());
            (x0, y0, x1, y1) = (x0.min(px), y0.min(py), x1.max(px), y1.max(py));
        }
    }
    assert!(x0 <= x1, "no ink: {}", elements[0].line);
    (x1 - x0 + 1, y1 - y0 + 1)
}

fn cases() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../examples/eval");
    let mut cases: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.join("case.json").is_file())
        .collect();
    cases.sort();
    assert!(cases.len() >= 4, "the benchmark's cases are found");
    cases
}

fn check_marks(svg: &str, class: &str, least: (u32, u32), case: &Path) {
    let marks = elements(svg, class);
    assert!(!marks.is_empty(), "{}: no {class}", case.display());
    let at = place(&marks[0].line);
    let (w, h) = ink(&marks.iter().collect::<Vec<_>>(), font_family(svg), at);
    let (large, small) = (w.max(h), w.min(h));
    assert!(
        large >= least.0 && small >= least.1,
        "{}: the {class} is {w} × {h} px at {DPI} dpi, less than {} × {} px",
        case.display(),
        least.0,
        least.1
    );
}

#[test]
fn every_anchor_mark_and_dimension_figure_is_large_enough_to_read_at_the_default_resolution() {
    for case in cases() {
        let svg = read_sheet(&case)
            .unwrap_or_else(|_| panic!("{} draws", case.display()))
            .svg;
        check_marks(&svg, "anchor-mark", MARK_MIN_PX, &case);
        check_marks(&svg, "foot-anchor-mark", DETAIL_MARK_MIN_PX, &case);
        let mut figures = elements(&svg, "dimension-text");
        figures.extend(elements(&svg, "gauge-rod-levels"));
        assert!(
            figures.len() > 10,
            "{}: the dimension figures are found",
            case.display()
        );
        for figure in &figures {
            let (w, h) = ink(&[figure], font_family(&svg), place(&figure.line));
            // A vertical figure reads bottom to top: its height on the paper is its width.
            let height = if figure.line.contains("rotate(-90") { w } else { h };
            assert!(
                height >= FIGURE_MIN_PX,
                "{}: a figure {height} px high, under {FIGURE_MIN_PX} px: {}",
                case.display(),
                figure.line
            );
        }
    }
}

#[test]
fn a_mark_too_small_is_measured_as_such() {
    // The measure itself: a 1 mm circle is 5 px at 120 dpi, a 3 mm figure's digits 10 px.
    let group = r##"<g class="m" stroke="#000" stroke-width="0.35" fill="#fff">"##.to_string();
    let circle = Element {
        group: group.clone(),
        line: r#"<circle cx="50" cy="50" r="0.5"/>"#.into(),
    };
    let font = asmrep::draw::FONT_FAMILY;
    let (w, h) = ink(&[&circle], font, (50.0, 50.0));
    assert!((5..=7).contains(&w) && (5..=7).contains(&h), "{w} × {h}");
    let text = Element {
        group: r##"<g class="t" fill="#000" stroke="none">"##.into(),
        line: r#"<text x="50" y="50" font-size="3" text-anchor="middle">1490</text>"#.into(),
    };
    let (w, h) = ink(&[&text], font, (50.0, 50.0));
    assert!((10..=11).contains(&h) && w > 3 * h, "{w} × {h}");
}
