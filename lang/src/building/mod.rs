//! The building: walls that meet. [`graph`] finds where they meet from geometry, [`plan`]
//! decides how each junction is laid and what that asks of each wall, [`assemble`] puts the
//! laid walls together (ties, what carries what across walls, one order); [`world`] holds
//! units as world boxes to compare units of different walls.

pub mod assemble;
pub mod document;
pub mod graph;
pub mod plan;
pub mod world;

pub use graph::{At, FreeEnd, Junction, JunctionKind, Meet, Side, WallGraph, DEFAULT_TOLERANCE_MM};
pub use plan::{plan, Bond, JunctionPlan, Plan, WallPlan};
