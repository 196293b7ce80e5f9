//! `asm-lsp`: the asmrep language server. A thin layer over `asmrep`'s analysis: one pure
//! function per LSP feature ([`features`]), and the byte-offset ↔ LSP-position conversion in
//! one place ([`position`]).

mod analysis;
pub mod config;
pub mod documents;
pub mod features;
pub mod position;
pub mod server;

use tower_lsp_server::{ClientSocket, LspService};

/// The service, for stdio (`main.rs`) and for in-process tests.
pub fn service() -> (LspService<server::Backend>, ClientSocket) {
    LspService::build(server::Backend::new)
        .custom_method("asmrep/preview", server::Backend::preview)
        .finish()
}
