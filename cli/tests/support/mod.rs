//! Helpers shared by the integration tests.
#![allow(dead_code)] // each test file uses a different part

/// The scripted model endpoint lives with the model client's own tests.
#[path = "../../../formalize/tests/support/mock_model.rs"]
pub mod mock_model;

/// The reviewable summary of a large task spec, shared with the core's golden tests.
#[path = "../../../lang/tests/support/summary.rs"]
pub mod summary;

/// Runs `asmc` with `args`.
pub fn asmc(args: &[&str]) -> std::process::Output {
    std::process::Command::new(env!("CARGO_BIN_EXE_asmc"))
        .args(args)
        .output()
        .expect("asmc runs")
}

/// The workspace's root.
pub fn workspace() -> std::path::PathBuf {
    std::path::PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// A fresh directory for one test, named `prefix-<pid>-name`.
pub fn scratch(prefix: &str, name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("{prefix}-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}
