//! `asm-lsp`: the asmrep language server over stdio.

use tower_lsp_server::Server;

#[tokio::main(flavor = "current_thread")]
async fn main() {
    let (service, socket) = asm_lsp::service();
    Server::new(tokio::io::stdin(), tokio::io::stdout(), socket)
        .serve(service)
        .await;
}
