//! The geometric input: the ElemRep, read from IFC (STEP Part 21) or from its own JSON form.

pub mod rep;

pub use rep::{ElemFile, ElemRep, ElemWarning, Opening, Reference, Wall};
