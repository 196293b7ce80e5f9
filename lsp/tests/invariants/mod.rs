//! What must hold for any bytes a client sends: the fuzz target `lsp`
//! (`fuzz/fuzz_targets/lsp.rs`) includes this file and `tests/fuzz_regressions.rs` replays
//! its crashes through it.
#![allow(dead_code)] // each includer uses a different part

use std::time::Duration;

/// Messages in a fuzz input are separated by NUL, which JSON text cannot hold unescaped.
pub const SEPARATOR: u8 = 0;

/// A session's bound: the fuzzer's own timeout is the real one, this keeps a replay from
/// hanging the test run.
const DEADLINE: Duration = Duration::from_secs(20);

/// The client's bytes for `input`: each NUL-separated part framed with its own correct
/// `Content-Length`, so that mutations reach the server's handling instead of stopping at
/// the framing; a part that starts with `Content-Length` is sent as it is, so that broken
/// framing is fuzzed too.
pub fn frame(input: &[u8]) -> Vec<u8> {
    let mut out = Vec::with_capacity(input.len() + 64);
    for part in input.split(|&b| b == SEPARATOR) {
        if !part.starts_with(b"Content-Length") {
            out.extend_from_slice(format!("Content-Length: {}\r\n\r\n", part.len()).as_bytes());
        }
        out.extend_from_slice(part);
    }
    out
}

/// Runs one whole session of the real server (the stdio loop of `asm-lsp`: its guarded
/// transport before tower-lsp-server's `Server`, on a runtime of its own, reading `input`
/// framed by [`frame`] to its end): it must end, within the deadline.
/// A panic, even one the server catches and answers as an internal error, is a failure:
/// libFuzzer aborts on any panic, and the replay test counts them with a panic hook.
pub fn session(input: &[u8]) {
    let bytes = frame(input);
    let runtime = tokio::runtime::Builder::new_current_thread()
        .enable_all()
        .build()
        .expect("a runtime starts");
    runtime.block_on(async {
        let (service, socket) = asm_lsp::service();
        let serve = asm_lsp::transport::serve(&bytes[..], tokio::io::sink(), service, socket);
        assert!(
            tokio::time::timeout(DEADLINE, serve).await.is_ok(),
            "the session did not end within {DEADLINE:?}"
        );
    });
}
