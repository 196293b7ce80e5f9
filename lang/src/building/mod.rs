//! The building: walls that meet. Today only [`graph`], the wall graph found from geometry;
//! bonded corners and laying several walls together are to be built on it.

pub mod graph;

pub use graph::{At, FreeEnd, Junction, JunctionKind, Meet, Side, WallGraph, DEFAULT_TOLERANCE_MM};
