//! `asm-lsp`: the asmrep language server over stdio.

use std::process::ExitCode;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use tower_lsp_server::Server;

#[tokio::main(flavor = "current_thread")]
async fn main() -> ExitCode {
    let shut_down = Arc::new(AtomicBool::new(false));
    let (service, socket) = asm_lsp::service_with(Arc::clone(&shut_down));
    Server::new(tokio::io::stdin(), tokio::io::stdout(), socket)
        .serve(service)
        .await;
    // `exit` (or the client going away) without `shutdown` first is an abnormal end.
    if shut_down.load(Ordering::SeqCst) {
        ExitCode::SUCCESS
    } else {
        ExitCode::FAILURE
    }
}
