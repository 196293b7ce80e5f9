//! The crates by job stay by job: the core links no CLI, network, rasteriser, async runtime or
//! libc, and the language server links the core and no model client or rasteriser. Read from
//! `cargo tree` (what is linked: normal and build dependencies, on this host).

use std::collections::BTreeSet;
use std::process::Command;

/// The crate names in `package`'s dependency tree.
fn tree(package: &str) -> BTreeSet<String> {
    let out = Command::new(env!("CARGO"))
        .args([
            "tree",
            "--offline",
            "--locked",
            "-e",
            "normal,build",
            "--prefix",
            "none",
            "-p",
            package,
        ])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("cargo runs");
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    String::from_utf8(out.stdout)
        .unwrap()
        .lines()
        .filter_map(|line| line.split_whitespace().next())
        .map(String::from)
        .collect()
}

fn assert_none_of(package: &str, names: &[&str]) -> BTreeSet<String> {
    let crates = tree(package);
    assert!(crates.contains(package), "{package}: {crates:?}");
    let found: Vec<&&str> = names.iter().filter(|n| crates.contains(**n)).collect();
    assert!(found.is_empty(), "{package} links {found:?}");
    crates
}

#[test]
fn the_core_reads_writes_and_spawns_nothing_of_its_own() {
    let core = assert_none_of(
        "asmrep",
        &[
            "clap",
            "rayon",
            "ureq",
            "rustls",
            "resvg",
            "usvg",
            "tiny-skia",
            "tokio",
            "libc",
            "memmap2",
        ],
    );
    assert!(core.contains("chumsky"), "the parser is the core's");
}

#[test]
fn the_language_server_links_the_core_and_no_model_client_or_rasteriser() {
    let server = assert_none_of(
        "asm-lsp",
        &["ureq", "rustls", "resvg", "usvg", "tiny-skia", "clap", "rayon"],
    );
    let workspace: Vec<&String> = server
        .iter()
        .filter(|c| ["asmrep", "asmrep-formalize", "asmc"].contains(&c.as_str()))
        .collect();
    assert_eq!(
        workspace,
        ["asmrep"],
        "of the workspace, asm-lsp depends on the core only"
    );
}
