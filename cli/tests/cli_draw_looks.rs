//! `asmc draw --look`: each look rasterised at the default 120 dpi, pinned by the PNG's SHA-256
//! and a small crop (`snapshots/`), drawn twice to the same bytes, and checked for what it is
//! meant to do: a scan is turned, grainy and still dark where the wall is; a clipped sheet is
//! blank beyond its cut and untouched elsewhere; a hand-drawn frame is not ruled straight.

use sha2::{Digest, Sha256};
use std::fmt::Write as _;
use std::path::PathBuf;
use std::process::{Command, Output};
use tiny_skia::Pixmap;

/// PNG pixels per paper millimetre at 120 dpi.
const PX_PER_MM: f64 = 120.0 / 25.4;

fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("asmc-looks-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `asmc draw` of configuration (b) on the paper's model to `file` in `dir`, with `extra`.
fn draw(dir: &std::path::Path, file: &str, extra: &[&str]) -> (Output, PathBuf) {
    let examples = workspace().join("examples");
    let output = dir.join(file);
    let mut args: Vec<String> = vec![
        "draw".into(),
        examples.join("b_running_wall_center.asm").display().to_string(),
        "--ifc".into(),
        examples.join("wall_opening_column.ifc").display().to_string(),
        "-o".into(),
        output.display().to_string(),
    ];
    args.extend(extra.iter().map(|s| s.to_string()));
    let out = Command::new(env!("CARGO_BIN_EXE_asmc"))
        .args(&args)
        .output()
        .expect("asmc runs");
    (out, output)
}

/// The bytes `draw` writes, after checking that it succeeded.
fn drawn(dir: &std::path::Path, file: &str, extra: &[&str]) -> Vec<u8> {
    let (out, path) = draw(dir, file, extra);
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    std::fs::read(path).unwrap()
}

/// The PNG of `look` (none: the plain sheet) with seed 7, drawn twice to the same bytes, in a
/// scratch folder of `test`'s.
fn png_of(test: &str, look: Option<&str>) -> (Vec<u8>, Pixmap) {
    let dir = scratch(&format!("{test}-{}", look.unwrap_or("plain")));
    let mut extra = vec!["--seed", "7"];
    if let Some(look) = look {
        extra.extend(["--look", look]);
    }
    let bytes: Vec<Vec<u8>> = ["first.png", "second.png"]
        .iter()
        .map(|file| drawn(&dir, file, &extra))
        .collect();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(bytes[0] == bytes[1], "{look:?}: drawn twice, the PNGs differ");
    let pixmap = Pixmap::decode_png(&bytes[0]).expect("a PNG");
    assert_eq!((pixmap.width(), pixmap.height()), (1984, 1403));
    (bytes[0].clone(), pixmap)
}

fn grey(p: &Pixmap, x: u32, y: u32) -> u8 {
    let c = p.pixel(x, y).unwrap();
    ((u16::from(c.red()) + u16::from(c.green()) + u16::from(c.blue())) / 3) as u8
}

fn px(mm: f64) -> u32 {
    (mm * PX_PER_MM).round() as u32
}

/// The greys of the `x_mm` × `y_mm` paper box, row by row.
fn region(p: &Pixmap, x_mm: (f64, f64), y_mm: (f64, f64)) -> Vec<u8> {
    (px(y_mm.0)..px(y_mm.1))
        .flat_map(|y| (px(x_mm.0)..px(x_mm.1)).map(move |x| (x, y)))
        .map(|(x, y)| grey(p, x, y))
        .collect()
}

/// The SHA-256 of the PNG and the 48 × 24 px around detail A's width dimension (paper 228 mm,
/// 267 mm), each pixel's grey as one hex digit (grey / 16).
fn pinned(bytes: &[u8], p: &Pixmap) -> String {
    let mut out = format!("sha256 {:x}\n", Sha256::digest(bytes));
    let (x0, y0) = (px(228.0) - 24, px(267.0) - 12);
    for y in y0..y0 + 24 {
        for x in x0..x0 + 48 {
            let _ = write!(out, "{:x}", grey(p, x, y) / 16);
        }
        out.push('\n');
    }
    out
}

/// Down each column of `columns` from paper y 5 mm, the first pixel row darker than `dark`:
/// where the frame's top edge is drawn.
fn frame_top(p: &Pixmap, columns: impl Iterator<Item = u32>, dark: u8) -> Vec<u32> {
    columns
        .map(|x| {
            (px(5.0)..px(30.0))
                .find(|&y| grey(p, x, y) < dark)
                .unwrap_or_else(|| panic!("no frame in column {x}"))
        })
        .collect()
}

fn spread(values: &[u32]) -> u32 {
    values.iter().max().unwrap() - values.iter().min().unwrap()
}

#[test]
fn a_scanned_sheet_is_turned_grainy_and_still_dark_where_the_wall_is() {
    let (bytes, scan) = png_of("scanned", Some("scanned"));
    insta::assert_snapshot!("scanned", pinned(&bytes, &scan));
    // The frame's top edge, 350 mm long, turned by at least 0.3°: 1.8 mm, 8 px.
    let [left, right] = frame_top(&scan, [px(40.0), px(390.0)].into_iter(), 110)[..] else {
        unreachable!()
    };
    assert!(
        left.abs_diff(right) >= 6,
        "the frame's top edge runs level: {left}, {right}"
    );
    // The margin left of the frame: paper, but not one even white.
    let margin = region(&scan, (3.0, 15.0), (60.0, 200.0));
    let mut levels = margin.clone();
    levels.sort_unstable();
    levels.dedup();
    assert!(levels.len() >= 8, "grain: the paper has {} greys", levels.len());
    assert!(margin.iter().all(|&g| g < 255 && g > 150), "off-white paper");
    // The wall's joints still read: many dark pixels in its middle.
    let wall = region(&scan, (80.0, 280.0), (70.0, 180.0));
    let dark = wall.iter().filter(|&&g| g < 110).count();
    assert!(dark > 10_000, "the wall is drawn dark: {dark} pixels");
}

#[test]
fn a_clipped_sheet_is_blank_beyond_its_cut_and_untouched_elsewhere() {
    let (bytes, clipped) = png_of("clipped", Some("clipped"));
    insta::assert_snapshot!("clipped", pinned(&bytes, &clipped));
    let (_, plain) = png_of("clipped", None);
    // The title block's bottom row (drawing number, scales) is written on the plain sheet and
    // lost beyond the cut.
    let title_row = |p: &Pixmap| region(p, (300.0, 405.0), (276.0, 286.0));
    assert!(title_row(&plain).iter().any(|&g| g < 100));
    assert!(
        title_row(&clipped).iter().all(|&g| g == 255),
        "blank beyond the cut"
    );
    // The elevation (above the bottom band) and the notes are as on the plain sheet, but for
    // the rounding of antialiased edges: the clipped content is drawn on a layer of its own.
    for (x, y) in [((0.0, 420.0), (0.0, 200.0)), ((20.0, 140.0), (227.0, 287.0))] {
        let (cut, whole) = (region(&clipped, x, y), region(&plain, x, y));
        let changed = cut
            .iter()
            .zip(&whole)
            .filter(|(a, b)| a.abs_diff(**b) > 2)
            .count();
        assert!(changed <= 20, "{x:?} × {y:?} mm: {changed} pixels changed");
    }
}

#[test]
fn a_hand_drawn_frame_is_not_ruled_straight() {
    let (bytes, hand) = png_of("hand", Some("hand"));
    insta::assert_snapshot!("hand", pinned(&bytes, &hand));
    let (_, plain) = png_of("hand", None);
    let columns = || (px(30.0)..px(400.0)).step_by(20);
    assert!(
        spread(&frame_top(&plain, columns(), 128)) <= 1,
        "the plain frame is straight"
    );
    let wobble = spread(&frame_top(&hand, columns(), 128));
    assert!(
        wobble >= 2,
        "the hand-drawn frame's top edge spreads over {wobble} px"
    );
}

#[test]
fn looks_combine() {
    let (bytes, all) = png_of("combined", Some("scanned,hand,clipped"));
    insta::assert_snapshot!("scanned_hand_clipped", pinned(&bytes, &all));
}

#[test]
fn a_seed_gives_the_same_sheet_another_seed_another_and_bad_names_are_usage_errors() {
    let dir = scratch("seeds");
    let svg = |file: &str, seed: &str| drawn(&dir, file, &["--look", "hand,clipped", "--seed", seed]);
    let first = svg("a.svg", "12");
    assert!(first == svg("b.svg", "12"), "the same seed, the same bytes");
    assert!(first != svg("c.svg", "13"), "another seed, other bytes");
    let (out, path) = draw(&dir, "bad.svg", &["--look", "scanned,blurry"]);
    assert_eq!(out.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains("blurry") && stderr.contains("scanned") && stderr.contains("clipped"),
        "{stderr}"
    );
    assert!(!path.exists());
    std::fs::remove_dir_all(&dir).unwrap();
}
