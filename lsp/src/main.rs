//! `asm-lsp`: the asmrep language server over stdio.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;

// tower-lsp-server turns every answer into a `serde_json::Value` before writing it: a 2,000-symbol
// outline is some 70,000 small allocations, which glibc's allocator made 2.5 times slower.
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

#[tokio::main(flavor = "current_thread")]
async fn main() {
    let shut_down = Arc::new(AtomicBool::new(false));
    let (service, socket) = asm_lsp::service_with(Arc::clone(&shut_down));
    asm_lsp::transport::serve(tokio::io::stdin(), tokio::io::stdout(), service, socket).await;
    // `exit` (or the client going away) without `shutdown` first is an abnormal end. The
    // process ends here: the runtime would wait for its thread blocked reading stdin, which
    // nothing can cancel, until the client closes it.
    std::process::exit(if shut_down.load(Ordering::SeqCst) { 0 } else { 1 })
}
