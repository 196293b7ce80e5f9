//! A real third-party client: headless Neovim (Debian's 0.7) runs `nvim/lsp_check.lua`
//! against the `asm-lsp` binary on a rule file with a misspelt bond, and must get the
//! diagnostic at the misspelling, a hover and the bond values as completions.
//!
//! Without `nvim` on the PATH the test says so loudly and passes, unless
//! `ASMREP_REQUIRE_NVIM=1` (set by `.ci/run`, which installs Neovim) makes that a failure.

use serde_json::Value;
use std::path::Path;
use std::process::Command;

#[test]
fn neovim_gets_diagnostic_hover_and_completion() {
    if Command::new("nvim").arg("--version").output().is_err() {
        assert!(
            std::env::var_os("ASMREP_REQUIRE_NVIM").is_none(),
            "nvim is not installed, and ASMREP_REQUIRE_NVIM asks for this test to run"
        );
        eprintln!("\n\n*** SKIPPED neovim_gets_diagnostic_hover_and_completion: `nvim` is not installed (apt-get install -y neovim) ***\n\n");
        return;
    }
    let here = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/nvim");
    let dir = std::env::temp_dir().join(format!("asm-lsp-nvim-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("mistake.asm");
    std::fs::copy(here.join("mistake.asm"), &file).unwrap();
    let out = dir.join("out.json");
    let status = Command::new("nvim")
        .args(["--headless", "--clean", "-c"])
        .arg(format!("luafile {}", here.join("lsp_check.lua").display()))
        .arg(&file)
        .current_dir(&dir)
        .env("LSP_CMD", env!("CARGO_BIN_EXE_asm-lsp"))
        .env("OUT_JSON", &out)
        .env("HOVER_AT", "12,6")
        .env("COMPLETE_AT", "10,17")
        .env("XDG_CACHE_HOME", dir.join(".cache"))
        .env("XDG_STATE_HOME", dir.join(".state"))
        .output()
        .expect("nvim runs");
    assert!(
        status.status.success(),
        "nvim failed: {}",
        String::from_utf8_lossy(&status.stderr)
    );
    let result: Value =
        serde_json::from_str(&std::fs::read_to_string(&out).expect("nvim wrote its result")).unwrap();

    assert_eq!(result["published"], true, "{result:#}");
    let diagnostics = result["diagnostics"].as_array().unwrap();
    assert_eq!(diagnostics.len(), 1, "{result:#}");
    let d = &diagnostics[0];
    // `    bond       = runing`: line 11 of the file, the word at characters 17..23.
    assert_eq!(
        (d["lnum"].as_u64(), d["col"].as_u64(), d["end_col"].as_u64()),
        (Some(10), Some(17), Some(23)),
        "{d:#}"
    );
    assert_eq!(d["code"], "E0103");
    assert_eq!(d["severity"], 1, "an error");
    assert!(
        d["message"].as_str().unwrap().contains("`runing` is not"),
        "{d:#}"
    );

    let hover = result["hover"]["contents"]["value"].as_str().expect("a hover");
    assert!(hover.starts_with("**head_joint** (j_h)"), "{hover}");
    assert!(hover.contains("default: 10 mm"), "{hover}");

    let labels: Vec<&str> = result["completion"]
        .as_array()
        .unwrap()
        .iter()
        .filter_map(Value::as_str)
        .collect();
    assert_eq!(
        labels,
        [
            "stack",
            "running",
            "header",
            "english",
            "english_cross",
            "dutch",
            "flemish",
            "custom"
        ]
    );
    let _ = std::fs::remove_dir_all(dir);
}
