//! Drawings of task specs. Today: the wall elevation of the paper's Figure 3.

pub mod elevation;

pub use elevation::elevation_svg;
