//! Text → tree: the lexer, the chumsky parser with per-line recovery, the syntax tree with
//! spans, and the formatter (the canonical layout, comments kept).

pub mod format;
pub mod lexer;
pub mod number;
pub mod parser;
pub mod tree;

pub use format::{format, format_asmrep, format_file};
pub use parser::parse;
