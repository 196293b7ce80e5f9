//! The repository's snapshots stay small enough for a person to review: none over
//! [`FULL_SNAPSHOT_MAX`] unless a `README.md` beside it names it and says why, and all of them
//! together under [`ALL_SNAPSHOTS_MAX`]. Large outputs are pinned by a summary and their SHA-256
//! instead (see `support/summary.rs`).

mod support;

use std::path::{Path, PathBuf};
use support::summary::FULL_SNAPSHOT_MAX;

const ALL_SNAPSHOTS_MAX: u64 = 4 * 1024 * 1024;

/// Every `*.snap` under `dir`, leaving out build output, dependencies and hidden folders.
fn snapshots(dir: &Path, found: &mut Vec<(PathBuf, u64)>) {
    for entry in std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display())) {
        let entry = entry.unwrap();
        let path = entry.path();
        let name = entry.file_name().to_string_lossy().into_owned();
        if entry.file_type().unwrap().is_dir() {
            if !(name.starts_with('.') || name == "target" || name == "node_modules") {
                snapshots(&path, found);
            }
        } else if name.ends_with(".snap") {
            found.push((path, entry.metadata().unwrap().len()));
        }
    }
}

/// Whether the README beside `snap` names it (its reason for being large).
fn explained(snap: &Path) -> bool {
    let readme = snap.with_file_name("README.md");
    let name = snap.file_name().unwrap().to_string_lossy();
    std::fs::read_to_string(readme).is_ok_and(|text| text.contains(name.as_ref()))
}

#[test]
fn snapshots_are_small_enough_to_review() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let mut found = Vec::new();
    snapshots(&root, &mut found);
    assert!(
        found.len() > 100,
        "the walk finds the golden tests' snapshots: {}",
        found.len()
    );
    let unexplained: Vec<String> = found
        .iter()
        .filter(|(path, size)| *size > FULL_SNAPSHOT_MAX as u64 && !explained(path))
        .map(|(path, size)| format!("{} ({size} bytes)", path.strip_prefix(&root).unwrap().display()))
        .collect();
    assert!(
        unexplained.is_empty(),
        "snapshots over {FULL_SNAPSHOT_MAX} bytes without a README.md beside them that names them \
         and says why; summarise the output instead (support/summary.rs):\n{}",
        unexplained.join("\n")
    );
    let total: u64 = found.iter().map(|(_, size)| size).sum();
    assert!(
        total <= ALL_SNAPSHOTS_MAX,
        "the snapshots add up to {total} bytes, over {ALL_SNAPSHOTS_MAX}"
    );
}
