//! `asm-lsp`: the asmrep language server. A thin layer over `asmrep`'s analysis: one pure
//! function per LSP feature, and the byte-offset ↔ LSP-position conversion in one place
//! ([`position`]).

pub mod position;
