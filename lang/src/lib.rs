//! asmrep: the `.asm` rule language, the IFC reader and the IR compiler.
//!
//! The modules follow the data: text → [`syntax`] → [`check`] → [`asmrep`] (the lowered rules)
//! and IFC → [`elem`] (the ElemRep); both → `compile` → `spec` (the task spec). Everything
//! here is pure and deterministic; only `bin/asmc` touches files and the terminal.

pub mod asmrep;
pub mod check;
pub mod codes;
pub mod compile;
pub mod diagnostic;
pub mod draw;
pub mod elem;
pub mod export;
pub mod formalize;
pub mod grammar;
pub mod output;
pub mod render;
pub mod report;
pub mod source;
pub mod spec;
pub mod stdlib;
pub mod syntax;
pub mod verify;

pub use asmrep::AsmRep;
pub use diagnostic::{Diagnostic, Edit, Fix, Label, Severity, Span};
pub use elem::ElemRep;
pub use source::{LineIndex, SourceFile};
