//! End-to-end tests of `asmc check`, `asmc fmt`, `asmc schema`, `asmc explain` and `asmc grammar`:
//! output shapes and exit codes (0 clean, 1 errors in the input, 2 usage or I/O).

use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn asmc(args: &[&str], stdin: Option<&str>) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_asmc"))
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut input = child.stdin.take().unwrap();
    input.write_all(stdin.unwrap_or("").as_bytes()).unwrap();
    drop(input);
    child.wait_with_output().unwrap()
}

fn code(output: &Output) -> i32 {
    output.status.code().unwrap()
}

fn stdout(output: &Output) -> String {
    String::from_utf8(output.stdout.clone()).unwrap()
}

fn example(name: &str) -> String {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../examples")
        .join(name)
        .display()
        .to_string()
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("asmc-cli-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn check_passes_the_examples_and_emits_their_asmrep() {
    let out = asmc(
        &[
            "check",
            &example("c_running_opening_center.asm"),
            "--emit",
            "asmrep",
        ],
        None,
    );
    assert_eq!(code(&out), 0, "{}", String::from_utf8_lossy(&out.stderr));
    let rep: asmrep::AsmRep = serde_json::from_str(&stdout(&out)).unwrap();
    assert_eq!(rep.layout.edge.min_cut, 60.0);
    assert!(out.stderr.is_empty());
}

#[test]
fn check_reports_errors_as_json_and_exits_1() {
    let out = asmc(
        &["check", "--format", "json", "-"],
        Some("asmrep 1\npattern {\n    head_joint = 10\n}\n"),
    );
    assert_eq!(code(&out), 1);
    let json: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    let file = &json["files"][0];
    assert_eq!(file["file"], "<stdin>");
    let first = &file["diagnostics"][0];
    for key in [
        "code",
        "severity",
        "message",
        "line",
        "column",
        "end_line",
        "end_column",
        "labels",
        "fixes",
    ] {
        assert!(first.get(key).is_some(), "missing {key}: {first}");
    }
    let missing_unit = file["diagnostics"]
        .as_array()
        .unwrap()
        .iter()
        .find(|d| d["code"] == "E0201")
        .unwrap();
    assert_eq!(
        (missing_unit["line"].as_u64(), missing_unit["column"].as_u64()),
        (Some(3), Some(18))
    );
    assert_eq!(missing_unit["fixes"][0]["edits"][0]["text"], " mm");
}

#[test]
fn warnings_alone_exit_0_and_human_output_has_no_colour_off_a_terminal() {
    let out = asmc(&["check", "-"], Some("pattern p {\n    bond = stack\n}\n"));
    assert_eq!(code(&out), 0);
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert!(stderr.contains("W0001"), "{stderr}");
    assert!(
        !stderr.contains('\u{1b}'),
        "no ANSI escapes when not on a terminal"
    );
}

#[test]
fn a_missing_file_is_an_io_error() {
    let out = asmc(&["check", "/nonexistent/rules.asm"], None);
    assert_eq!(code(&out), 2);
    let out = asmc(&["check"], None);
    assert_eq!(code(&out), 2, "usage error");
    let dir = scratch("binary");
    let binary = dir.join("rules.asm");
    std::fs::write(&binary, b"asmrep 1\n\xff\xfe\n").unwrap();
    let out = asmc(&["check", &binary.display().to_string()], None);
    assert_eq!(code(&out), 1, "not text is an error in the input");
    assert!(String::from_utf8_lossy(&out.stderr).contains("not UTF-8"));
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn check_emit_on_a_library_is_an_error() {
    let stdlib = Path::new(env!("CARGO_MANIFEST_DIR")).join("../stdlib/bonds.asm");
    let out = asmc(
        &["check", &stdlib.display().to_string(), "--emit", "asmrep"],
        None,
    );
    assert_eq!(code(&out), 1);
}

#[test]
fn fmt_check_names_the_files_that_would_change_and_changes_nothing() {
    let dir = scratch("fmt-check");
    let messy = dir.join("messy.asm");
    let text = "asmrep 1\npattern p{\nbond=stack\n}\n";
    std::fs::write(&messy, text).unwrap();
    let out = asmc(
        &[
            "fmt",
            "--check",
            &messy.display().to_string(),
            &example("a_stack_wall_center.asm"),
        ],
        None,
    );
    assert_eq!(code(&out), 1);
    assert_eq!(stdout(&out), format!("{}\n", messy.display()));
    assert_eq!(std::fs::read_to_string(&messy).unwrap(), text);

    let out = asmc(&["fmt", &messy.display().to_string()], None);
    assert_eq!(code(&out), 0);
    assert_eq!(
        std::fs::read_to_string(&messy).unwrap(),
        "asmrep 1\n\npattern p {\n    bond = stack\n}\n"
    );
    assert_eq!(
        std::fs::read_dir(&dir).unwrap().count(),
        1,
        "no temporary file left"
    );
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn fmt_reads_stdin_and_refuses_broken_files() {
    let out = asmc(&["fmt", "-"], Some("asmrep 1\nblock{unit=NF}\n"));
    assert_eq!(code(&out), 0);
    assert_eq!(stdout(&out), "asmrep 1\n\nblock {\n    unit = NF\n}\n");
    let out = asmc(&["fmt", "-"], Some("asmrep 1\nblock {\n"));
    assert_eq!(code(&out), 1);
    assert!(stdout(&out).is_empty());
}

#[test]
fn fmt_from_json_turns_an_asmrep_back_into_rules() {
    let dir = scratch("from-json");
    let json = dir.join("rules.json");
    let out = asmc(
        &["check", &example("d_running_finish_face.asm"), "--emit", "asmrep"],
        None,
    );
    std::fs::write(&json, &out.stdout).unwrap();
    let out = asmc(&["fmt", "--from-json", &json.display().to_string()], None);
    assert_eq!(code(&out), 0, "{}", String::from_utf8_lossy(&out.stderr));
    let asm = stdout(&out);
    assert!(asm.contains("    align  = finish_face\n"), "{asm}");
    let out = asmc(&["check", "-", "--emit", "asmrep"], Some(&asm));
    assert_eq!(out.stdout, std::fs::read(&json).unwrap());

    std::fs::write(&json, "{\"format\": \"asmrep/1\"}").unwrap();
    let out = asmc(&["fmt", "--from-json", &json.display().to_string()], None);
    assert_eq!(code(&out), 1);
    std::fs::remove_dir_all(dir).unwrap();
}

#[test]
fn schema_and_explain() {
    let out = asmc(&["schema", "asmrep"], None);
    assert_eq!(code(&out), 0);
    let schema: serde_json::Value = serde_json::from_str(&stdout(&out)).unwrap();
    assert_eq!(schema["title"], "AsmRep");
    let out = asmc(&["explain", "E0201"], None);
    assert_eq!(
        stdout(&out),
        "E0201: a length without its unit\nstage: rule language — types and units (E02xx)\n"
    );
    assert_eq!(code(&asmc(&["explain", "E9999"], None)), 2);
}

#[test]
fn explain_knows_the_codes_of_every_stage() {
    for (asked, explained) in [
        (
            "W0531",
            "W0531: a lintel's bearing is cut short by the wall's end or another opening\n\
             stage: compiler (E05xx, W05xx)\n",
        ),
        (
            "e0508",
            "E0508: the unit is wider than the wall\nstage: compiler (E05xx, W05xx)\n",
        ),
        (
            "W0403",
            "W0403: a wall's body is cut in a way not read as clip planes (a solid cut out, a bounded half-space short of the wall): its box is used there\n\
             stage: IFC reading (E04xx, W04xx)\n",
        ),
        (
            "E0617",
            "E0617: the sequence lays a unit before one that carries it\nstage: verifier (E06xx)\n",
        ),
        (
            "E0702",
            "E0702: the model's answer is JSON but not an AsmRep (a field missing or of the wrong type)\n\
             stage: formalization (E07xx)\n",
        ),
    ] {
        let out = asmc(&["explain", asked], None);
        assert_eq!(code(&out), 0, "{asked}");
        assert_eq!(stdout(&out), explained);
    }
    for unknown in ["E0599", "W0700", "E05", "0512"] {
        let out = asmc(&["explain", unknown], None);
        assert_eq!(code(&out), 2, "{unknown}");
        assert!(out.stdout.is_empty());
        assert!(String::from_utf8_lossy(&out.stderr).contains(unknown));
    }

    let out = asmc(&["explain"], None);
    assert_eq!(code(&out), 0);
    let listing = stdout(&out);
    let blocks: Vec<&str> = listing.trim_end().split("\n\n").collect();
    let headings: Vec<&str> = blocks.iter().map(|b| b.lines().next().unwrap()).collect();
    assert_eq!(
        headings,
        [
            "rule language — syntax (E00xx, W00xx)",
            "rule language — names and imports (E01xx, W01xx)",
            "rule language — types and units (E02xx)",
            "rule language — rules (E03xx, W03xx)",
            "IFC reading (E04xx, W04xx)",
            "compiler (E05xx, W05xx)",
            "verifier (E06xx)",
            "formalization (E07xx)",
            "re-planning (E08xx, W08xx)",
            "IFC export (E09xx)",
            "building — the wall graph (W10xx)",
            "project file (E11xx, W11xx)",
        ]
    );
    // Each code sits under its stage's heading, as `  CODE  title`.
    for (block, asked) in blocks.iter().zip([
        "E0001", "W0101", "E0201", "W0302", "E0401", "E0514", "E0601", "E0701", "E0807", "E0903", "W1001",
        "E1104",
    ]) {
        assert!(
            block
                .lines()
                .skip(1)
                .any(|l| l.starts_with(&format!("  {asked}  "))),
            "{asked} in {block}"
        );
    }
}

#[test]
fn grammar_writes_the_file_or_prints_it_and_refuses_an_unknown_format() {
    let dir = scratch("grammar");
    let path = dir.join("asm.gbnf");
    let out = asmc(
        &["grammar", "--format", "gbnf", "-o", &path.display().to_string()],
        None,
    );
    assert_eq!(code(&out), 0, "{}", String::from_utf8_lossy(&out.stderr));
    assert!(out.stdout.is_empty());
    let written = std::fs::read_to_string(&path).unwrap();
    assert_eq!(written, asmrep::grammar::grammar().to_gbnf());
    assert!(written.contains("\nroot ::= "));
    let out = asmc(&["grammar", "--format", "lark"], None);
    assert_eq!(code(&out), 0);
    assert!(stdout(&out).contains("\nstart: "));

    let out = asmc(
        &["grammar", "--format", "nope", "-o", &path.display().to_string()],
        None,
    );
    assert_eq!(code(&out), 2);
    assert!(String::from_utf8_lossy(&out.stderr).contains("nope"));
    let unwritable = dir.join("no such folder").join("asm.gbnf");
    let out = asmc(
        &[
            "grammar",
            "--format",
            "gbnf",
            "-o",
            &unwritable.display().to_string(),
        ],
        None,
    );
    assert_eq!(code(&out), 2);
    assert!(String::from_utf8_lossy(&out.stderr).contains("cannot write"));
    assert!(!unwritable.exists());
    assert_eq!(
        std::fs::read_to_string(&path).unwrap(),
        written,
        "a refused run leaves the file"
    );
    std::fs::remove_dir_all(dir).unwrap();
}
