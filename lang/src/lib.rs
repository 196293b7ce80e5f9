//! asmrep: the `.asm` rule language, the IFC reader and the IR compiler.
//!
//! The modules follow the data: text → [`syntax`] → [`check`] → [`asmrep`] (the lowered rules)
//! and IFC → [`elem`] (the ElemRep); both → `compile` → `spec` (the task spec), run in that order
//! by [`pipeline`], the one entry of every front end. [`verify`] re-checks a spec; [`render`],
//! [`draw`] and [`export`] turn it into pictures and other formats. [`project`] reads the
//! project file `asmrep.toml`: which rules apply to which walls of a building.
//!
//! Everything here is pure and deterministic: inputs arrive as text or bytes, imports through
//! the [`check::FileSystem`] a caller provides, and outputs leave as strings or through a
//! `Write`. Files, the terminal, threads and the network belong to the crates around it: `asmc`
//! (the CLI), `asmrep-formalize` (the model client) and `asm-lsp` (the language server).

pub mod asmrep;
pub mod building;
pub mod check;
pub mod codes;
pub mod compile;
pub mod diagnostic;
pub mod draw;
pub mod elem;
pub mod export;
pub mod format_length;
pub mod grammar;
pub mod pipeline;
pub mod project;
pub mod render;
pub mod replan;
pub mod report;
pub mod source;
pub mod spec;
pub mod stdlib;
pub mod syntax;
pub mod verify;

pub use asmrep::AsmRep;
pub use codes::Code;
pub use diagnostic::{Diagnostic, Edit, Fix, Label, Severity, Span};
pub use elem::ElemRep;
pub use source::{LineIndex, SourceFile};
