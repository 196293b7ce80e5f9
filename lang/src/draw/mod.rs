//! Shop drawings of rules (the paper's Figure 2). Today: [`svg_to_png`], which rasterises any
//! SVG with an embedded font.

mod raster;

pub use raster::{svg_to_png, PngSize, RasterError, FONT_FAMILY, MAX_SIDE};
