//! One pure function per LSP feature, each over an analysed [`crate::documents::Document`].

pub mod code_action;
pub mod diagnostics;
pub mod formatting;
