//! Every input the fuzz target `lsp` failed on, kept as data in `tests/fuzz/lsp/` (one file
//! per input) and replayed as a whole session of the server (`invariants/`): the test fails if
//! the session panics anywhere (the server catches a feature's panic and answers an internal
//! error, so a panic hook counts them) or does not end.

mod invariants;

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};

static PANICS: AtomicUsize = AtomicUsize::new(0);

fn inputs() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/fuzz/lsp");
    let mut files: Vec<PathBuf> = match std::fs::read_dir(&dir) {
        Ok(entries) => entries.map(|e| e.unwrap().path()).collect(),
        Err(_) => Vec::new(),
    };
    files.retain(|p| p.is_file());
    files.sort();
    files
}

#[test]
fn lsp() {
    let report = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        PANICS.fetch_add(1, Ordering::SeqCst);
        report(info);
    }));
    for path in inputs() {
        let before = PANICS.load(Ordering::SeqCst);
        invariants::session(&std::fs::read(&path).unwrap());
        assert_eq!(
            PANICS.load(Ordering::SeqCst),
            before,
            "{}: the session panicked",
            path.display()
        );
    }
}
