//! SVG → PNG with resvg, for drawings sent to models that take raster images.
//!
//! Text is set in DejaVu Sans, embedded in the binary: no system font is looked up, so the same
//! SVG gives the same pixels on every machine. Every font family an SVG names, and every generic
//! one, falls back to it, but for the hand-drawn look's Comic Neue, embedded too. Pure: nothing outside the SVG text is read (`<image>` elements that
//! name files are skipped; data URLs are drawn).

use asmrep::draw::FONT_FAMILY;
use std::sync::{Arc, OnceLock};
use usvg::fontdb;

/// DejaVu Sans 2.37 (Bitstream Vera licence, see `cli/assets/fonts/DejaVuSans-LICENSE.txt`), the
/// family [`FONT_FAMILY`] that our drawings name.
static FONT: &[u8] = include_bytes!("../assets/fonts/DejaVuSans.ttf");

/// Comic Neue 2.51 Regular (SIL OFL 1.1, see `cli/assets/fonts/ComicNeue-LICENSE.txt`), the
/// family [`asmrep::draw::HAND_FONT_FAMILY`] that hand-drawn sheets name.
static HAND_FONT: &[u8] = include_bytes!("../assets/fonts/ComicNeue-Regular.otf");

/// The largest width or height, px, of a PNG we make: a bound on memory (16384² RGBA is 1 GiB).
pub const MAX_SIDE: u32 = 16_384;

/// CSS pixels per inch: usvg sizes an SVG in px at this resolution.
const CSS_DPI: f32 = 96.0;

/// How large the PNG is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum PngSize {
    /// Pixels per inch of the SVG's physical size (a drawing with `width="420mm"` at 120 dpi is
    /// 1984 px wide).
    Dpi(f32),
    /// The longer side in px; the other follows the aspect ratio.
    LongSide(u32),
}

/// Why an SVG could not be rasterised.
#[derive(Debug, Clone, PartialEq)]
pub enum RasterError {
    /// The SVG does not parse.
    Svg(String),
    /// The requested size gives a PNG with no pixels or more than [`MAX_SIDE`] on a side.
    Size { width: f64, height: f64 },
    /// The PNG encoder failed.
    Encode(String),
}

impl std::fmt::Display for RasterError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            RasterError::Svg(e) => write!(f, "not a usable SVG: {e}"),
            RasterError::Size { width, height } => write!(
                f,
                "a PNG of {width:.0} × {height:.0} px is not possible: each side must be 1 to {MAX_SIDE} px"
            ),
            RasterError::Encode(e) => write!(f, "cannot encode the PNG: {e}"),
        }
    }
}

impl std::error::Error for RasterError {}

/// Rasterises `svg` to PNG bytes on a white background (drawings are paper; a model reading a
/// transparent PNG may see black).
pub fn svg_to_png(svg: &str, size: PngSize) -> Result<Vec<u8>, RasterError> {
    let options = usvg::Options {
        font_family: FONT_FAMILY.into(),
        fontdb: fonts(),
        image_href_resolver: usvg::ImageHrefResolver {
            resolve_data: usvg::ImageHrefResolver::default_data_resolver(),
            resolve_string: Box::new(|_, _| None),
        },
        ..usvg::Options::default()
    };
    let tree = usvg::Tree::from_str(svg, &options).map_err(|e| RasterError::Svg(e.to_string()))?;
    let own = tree.size();
    let factor = match size {
        PngSize::Dpi(dpi) => dpi / CSS_DPI,
        PngSize::LongSide(px) => px as f32 / own.width().max(own.height()),
    };
    let (width, height) = ((own.width() * factor).round(), (own.height() * factor).round());
    let fits = |side: f32| side.is_finite() && (1.0..=MAX_SIDE as f32).contains(&side);
    let pixmap = if fits(width) && fits(height) {
        tiny_skia::Pixmap::new(width as u32, height as u32)
    } else {
        None
    };
    let Some(mut pixmap) = pixmap else {
        return Err(RasterError::Size {
            width: f64::from(width),
            height: f64::from(height),
        });
    };
    pixmap.fill(tiny_skia::Color::WHITE);
    let transform = tiny_skia::Transform::from_scale(width / own.width(), height / own.height());
    resvg::render(&tree, transform, &mut pixmap.as_mut());
    pixmap
        .encode_png()
        .map_err(|e| RasterError::Encode(e.to_string()))
}

/// The font database: the embedded fonts, DejaVu Sans standing in for every family but the
/// hand-drawn one. Built once.
fn fonts() -> Arc<fontdb::Database> {
    static FONTS: OnceLock<Arc<fontdb::Database>> = OnceLock::new();
    FONTS
        .get_or_init(|| {
            let mut db = fontdb::Database::new();
            db.load_font_source(fontdb::Source::Binary(Arc::new(FONT)));
            db.load_font_source(fontdb::Source::Binary(Arc::new(HAND_FONT)));
            db.set_serif_family(FONT_FAMILY);
            db.set_sans_serif_family(FONT_FAMILY);
            db.set_monospace_family(FONT_FAMILY);
            db.set_cursive_family(FONT_FAMILY);
            db.set_fantasy_family(FONT_FAMILY);
            Arc::new(db)
        })
        .clone()
}

#[cfg(test)]
mod tests {
    use super::*;
    use asmrep::draw::HAND_FONT_FAMILY;

    fn decode(png: &[u8]) -> tiny_skia::Pixmap {
        tiny_skia::Pixmap::decode_png(png).expect("a PNG")
    }

    const SQUARE: &str = r##"<svg xmlns="http://www.w3.org/2000/svg" width="100" height="50" viewBox="0 0 100 50"><rect x="10" y="10" width="20" height="20" fill="#000"/></svg>"##;

    #[test]
    fn sizes_follow_dpi_and_long_side() {
        for (size, expected) in [
            (PngSize::Dpi(192.0), (200, 100)),
            (PngSize::Dpi(48.0), (50, 25)),
            (PngSize::LongSide(300), (300, 150)),
        ] {
            let png = decode(&svg_to_png(SQUARE, size).unwrap());
            assert_eq!((png.width(), png.height()), expected, "{size:?}");
        }
    }

    #[test]
    fn the_background_is_white_and_shapes_are_drawn() {
        let png = decode(&svg_to_png(SQUARE, PngSize::Dpi(CSS_DPI)).unwrap());
        let at = |x: u32, y: u32| png.pixel(x, y).unwrap();
        assert_eq!((at(80, 40).red(), at(80, 40).alpha()), (255, 255), "white paper");
        assert_eq!(
            (at(20, 20).red(), at(20, 20).alpha()),
            (0, 255),
            "the black square"
        );
    }

    #[test]
    fn text_is_drawn_with_the_embedded_font_whatever_family_is_named() {
        for family in ["DejaVu Sans", "Arial", "serif", "monospace"] {
            let svg = format!(
                r#"<svg xmlns="http://www.w3.org/2000/svg" width="200" height="60"><text x="10" y="45" font-size="40" font-family="{family}">HEAD</text></svg>"#
            );
            let png = decode(&svg_to_png(&svg, PngSize::Dpi(CSS_DPI)).unwrap());
            let dark = png.pixels().iter().filter(|p| p.red() < 128).count();
            assert!(dark > 500, "{family}: {dark} dark pixels");
        }
    }

    #[test]
    fn the_hand_drawn_family_is_its_own_embedded_font() {
        let draw = |family: &str| {
            let svg = format!(
                r#"<svg xmlns="http://www.w3.org/2000/svg" width="200" height="60"><text x="10" y="45" font-size="40" font-family="{family}">HEAD</text></svg>"#
            );
            svg_to_png(&svg, PngSize::Dpi(CSS_DPI)).unwrap()
        };
        let hand = draw(HAND_FONT_FAMILY);
        let dark = decode(&hand).pixels().iter().filter(|p| p.red() < 128).count();
        assert!(dark > 500, "{dark} dark pixels");
        assert_ne!(hand, draw(FONT_FAMILY), "Comic Neue is not DejaVu Sans");
    }

    #[test]
    fn bad_svg_and_impossible_sizes_are_errors() {
        assert!(matches!(
            svg_to_png("<svg", PngSize::Dpi(CSS_DPI)),
            Err(RasterError::Svg(_))
        ));
        for size in [
            PngSize::Dpi(0.0),
            PngSize::Dpi(f32::NAN),
            PngSize::LongSide(MAX_SIDE + 1),
            PngSize::Dpi(-96.0),
        ] {
            let err = svg_to_png(SQUARE, size).unwrap_err();
            assert!(matches!(err, RasterError::Size { .. }), "{size:?}: {err}");
        }
    }

    #[test]
    fn files_named_by_images_are_not_read() {
        let dir = std::env::temp_dir().join(format!("asmrep-raster-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let black = dir.join("black.png");
        let mut pixmap = tiny_skia::Pixmap::new(4, 4).unwrap();
        pixmap.fill(tiny_skia::Color::BLACK);
        pixmap.save_png(&black).unwrap();
        let svg = format!(
            r#"<svg xmlns="http://www.w3.org/2000/svg" xmlns:xlink="http://www.w3.org/1999/xlink" width="40" height="40"><image x="0" y="0" width="40" height="40" xlink:href="{}"/></svg>"#,
            black.display()
        );
        let png = decode(&svg_to_png(&svg, PngSize::Dpi(CSS_DPI)).unwrap());
        std::fs::remove_dir_all(&dir).unwrap();
        assert!(
            png.pixels().iter().all(|p| p.red() == 255),
            "the file was not drawn"
        );
    }
}
