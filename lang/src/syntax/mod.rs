//! Text → tree: the lexer, the chumsky parser with per-line recovery, the syntax tree with
//! spans, and the formatter (the canonical layout, comments kept).
//!
//! The grammar (the design's sketch is the baseline; one fact per line):
//!
//! ```text
//! file    = NL* header? (item | NL)*
//! header  = "asmrep" NUMBER                       -- the language version, `1`
//! item    = "use" (path | STRING) END             -- stdlib path or relative file
//!         | NAME NAME? ("=" value | body | value) END
//!                                                 -- a fact, a section, a named definition;
//!                                                 -- a value without `=` is parsed and reported
//! body    = "{" (item | NL)* "}"                  -- a missing `}` is reported, not fatal
//! value   = term ("x" term)+                      -- a size, `x` or `×`
//!         | term ".." term                        -- a range
//!         | term
//! term    = NUMBER NAME?                          -- a quantity and its unit
//!         | STRING
//!         | path ("with" body)?                   -- a name, or a preset with overrides
//! path    = NAME ("::" NAME)*
//! END     = NL | before "}" | end of file
//! ```
//!
//! Comments run from `#` to the line end. Numbers are decimals (`12.5`), fractions (`1/2`) or
//! mixed numbers (`7-5/8`), optionally negative; `10mm` is a number and a unit. Which names
//! are sections, fields and values is not the grammar's business but the checker's, so that a
//! misspelt keyword gets "did you mean" instead of a syntax error.

pub mod format;
pub mod lexer;
pub mod number;
pub mod parser;
pub mod tree;

pub use format::{format, format_asmrep, format_file};
pub use parser::parse;
