//! Drawings of task specs. Today: the wall elevation of the paper's Figure 3. The shop drawings
//! of rules (the paper's Figure 2) are in [`crate::draw`]; both write numbers and text alike.

pub mod elevation;

pub use elevation::elevation_svg;

/// Text made safe for SVG character data and attribute values.
pub(crate) fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
