//! Every input a fuzz target of the core failed on, kept as data in `tests/fuzz/<target>/`
//! (one file per input) and replayed through the target's own invariants (`invariants/`), each
//! with a deadline: the test fails if the bug comes back. The `lsp` target's inputs are
//! replayed by `lsp/tests/fuzz_regressions.rs`.

mod invariants;

use std::path::{Path, PathBuf};
use std::time::Duration;

const DEADLINE: Duration = Duration::from_secs(20);

/// The inputs of `target`, sorted; none while the target has found nothing.
fn inputs(target: &str) -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/fuzz")
        .join(target);
    let mut files: Vec<PathBuf> = match std::fs::read_dir(&dir) {
        Ok(entries) => entries.map(|e| e.unwrap().path()).collect(),
        Err(_) => Vec::new(),
    };
    files.retain(|p| p.is_file());
    files.sort();
    files
}

fn replay(target: &str, run: fn(&[u8])) {
    for path in inputs(target) {
        let bytes = std::fs::read(&path).unwrap();
        let (done, wait) = std::sync::mpsc::channel();
        let worker = std::thread::spawn(move || {
            run(&bytes);
            let _ = done.send(());
        });
        if wait.recv_timeout(DEADLINE).is_err() && !worker.is_finished() {
            panic!("{}: no answer within {DEADLINE:?}", path.display());
        }
        if worker.join().is_err() {
            panic!("{}: an invariant of `{target}` failed", path.display());
        }
    }
}

#[test]
fn asm() {
    replay("asm", invariants::asm_bytes);
}

#[test]
fn ifc() {
    replay("ifc", invariants::ifc);
}

#[test]
fn json_verify() {
    replay("json_verify", invariants::json_verify);
}
