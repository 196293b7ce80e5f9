//! Drawings of task specs: the wall elevation of the paper's Figure 3, and a building's storey
//! plan. The shop drawings of rules (the paper's Figure 2) are in [`crate::draw`]; all write
//! numbers and text alike.

pub mod elevation;
pub mod plan;

pub use elevation::elevation_svg;
pub use plan::storey_plan_svg;

/// Text made safe for SVG character data and attribute values.
pub(crate) fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}
