//! `asm-lsp`: the asmrep language server. A thin layer over `asmrep`'s analysis: one pure
//! function per LSP feature ([`features`]), and the byte-offset ↔ LSP-position conversion in
//! one place ([`position`]).

mod analysis;
pub mod config;
pub mod documents;
pub mod features;
pub mod position;
pub mod prepared;
pub mod server;
pub mod transport;

use std::sync::atomic::AtomicBool;
use std::sync::Arc;
use tower_lsp_server::{ClientSocket, LspService};

/// The service, for in-process tests.
pub fn service() -> (LspService<server::Backend>, ClientSocket) {
    service_with(Arc::default())
}

/// The service; `shut_down` becomes true when the client sends `shutdown`, which decides the
/// exit code once the client has sent `exit` (0 after `shutdown`, else 1, as the protocol says).
pub fn service_with(shut_down: Arc<AtomicBool>) -> (LspService<server::Backend>, ClientSocket) {
    LspService::build(move |client| server::Backend::new(client, Arc::clone(&shut_down)))
        .custom_method("asmrep/preview", server::Backend::preview)
        .finish()
}
