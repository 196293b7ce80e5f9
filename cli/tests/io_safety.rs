//! Inputs and outputs that must not break `asmc` or destroy anything (issue 17): byte-order
//! marks, endless and special files, a full standard output, outputs over devices, links and
//! the command's own inputs, and temporaries after a signal.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

fn asmc() -> Command {
    Command::new(env!("CARGO_BIN_EXE_asmc"))
}

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .canonicalize()
        .unwrap()
}

fn example(name: &str) -> PathBuf {
    workspace().join("examples").join(name)
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("asmc-io-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn run(args: &[&str], dir: &Path) -> Output {
    asmc().args(args).current_dir(dir).output().unwrap()
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// Exit 1 or 2 with a message, never a panic (101).
fn assert_refused(out: &Output, code: i32, says: &str) {
    assert_eq!(out.status.code(), Some(code), "{}", stderr(out));
    assert!(
        stderr(out).contains(says),
        "expected `{says}` in: {}",
        stderr(out)
    );
    assert!(!stderr(out).contains("panicked"), "{}", stderr(out));
}

const BOM: &[u8] = b"\xef\xbb\xbf";

#[test]
fn a_byte_order_mark_is_skipped_in_ifc_rules_and_json() {
    let dir = scratch("bom");
    // The issue's reproduction: a BOM and a cut-off header is a located error, not a panic.
    std::fs::write(dir.join("b.ifc"), [BOM, b"ISO-10303-21;\n"].concat()).unwrap();
    assert_refused(&run(&["elem", "b.ifc"], &dir), 1, "E0402");

    let model = std::fs::read(example("wall_opening_column.ifc")).unwrap();
    std::fs::write(dir.join("m.ifc"), [BOM, &model].concat()).unwrap();
    let plain = run(
        &["elem", &example("wall_opening_column.ifc").display().to_string()],
        &dir,
    );
    let with_bom = run(&["elem", "m.ifc", "-o", "elem.json"], &dir);
    assert_eq!(with_bom.status.code(), Some(0), "{}", stderr(&with_bom));
    assert_eq!(std::fs::read(dir.join("elem.json")).unwrap(), plain.stdout);

    let elem = std::fs::read(dir.join("elem.json")).unwrap();
    std::fs::write(dir.join("bom-elem.json"), [BOM, &elem].concat()).unwrap();
    let rules = std::fs::read(example("c_running_opening_center.asm")).unwrap();
    std::fs::write(dir.join("c.asm"), [BOM, &rules].concat()).unwrap();
    let checked = run(&["check", "--emit", "asmrep", "c.asm"], &dir);
    assert_eq!(checked.status.code(), Some(0), "{}", stderr(&checked));
    std::fs::write(dir.join("c.json"), [BOM, &checked.stdout].concat()).unwrap();
    let compiled = run(
        &["compile", "c.json", "--elem", "bom-elem.json", "-o", "spec.json"],
        &dir,
    );
    assert_eq!(compiled.status.code(), Some(0), "{}", stderr(&compiled));
    let spec = std::fs::read(dir.join("spec.json")).unwrap();
    std::fs::write(dir.join("bom-spec.json"), [BOM, &spec].concat()).unwrap();
    let verified = run(&["verify", "bom-spec.json"], &dir);
    assert!(
        !stderr(&verified).contains("not a task spec"),
        "{}",
        stderr(&verified)
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn endless_and_special_files_are_refused_at_once() {
    let dir = scratch("endless");
    for args in [
        &["elem", "/dev/zero"][..],
        &["verify", "/dev/zero"],
        &["check", "/dev/zero"],
    ] {
        assert_refused(&run(args, &dir), 2, "not a regular file");
    }
    assert_refused(&run(&["elem", "."], &dir), 2, "directory");
    // An import of an endless file is a located error in the rules.
    std::fs::write(dir.join("z.asm"), "asmrep 1\nuse \"/dev/zero\"\n").unwrap();
    assert_refused(&run(&["check", "z.asm"], &dir), 1, "not a regular file");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_input_over_its_kinds_limit_is_refused_with_the_setting_that_raises_it() {
    let dir = scratch("limit");
    std::fs::write(dir.join("big.asm"), vec![b'#'; (1 << 20) + 1]).unwrap();
    let out = asmc()
        .args(["check", "big.asm"])
        .env("ASMREP_MAX_INPUT_MB", "1")
        .current_dir(&dir)
        .output()
        .unwrap();
    assert_refused(&out, 2, "ASMREP_MAX_INPUT_MB");
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Every command that prints reports a full standard output (exit 2) instead of panicking or
/// losing it silently.
#[test]
fn a_full_standard_output_is_an_error() {
    let dir = scratch("full");
    let rules = example("c_running_opening_center.asm").display().to_string();
    let model = example("wall_opening_column.ifc").display().to_string();
    let compiled = run(&["compile", &rules, "--ifc", &model, "-o", "c.json"], &dir);
    assert_eq!(compiled.status.code(), Some(0), "{}", stderr(&compiled));
    let commands: &[&[&str]] = &[
        &["check", "--format", "json", &rules],
        &["check", "--emit", "asmrep", &rules],
        &["schema", "asmrep"],
        &["schema", "ros"],
        &["explain"],
        &["explain", "E0201"],
        &["formalize", "--print-prompt"],
        &["elem", &model],
        &["export", "c.json", "--format", "csv"],
        &["grammar", "--format", "lark"],
        &["render", &rules, "--ifc", &model, "-o", "-"],
        &["verify", "c.json"],
        &["compile", &rules, "--ifc", &model],
    ];
    for args in commands {
        let out = asmc()
            .args(*args)
            .current_dir(&dir)
            .stdout(std::fs::OpenOptions::new().write(true).open("/dev/full").unwrap())
            .output()
            .unwrap();
        assert_eq!(out.status.code(), Some(2), "{args:?}: {}", stderr(&out));
        assert!(!stderr(&out).contains("panicked"), "{args:?}: {}", stderr(&out));
    }
    let fmt = asmc()
        .args(["fmt", "-"])
        .stdin(std::fs::File::open(&rules).unwrap())
        .stdout(std::fs::OpenOptions::new().write(true).open("/dev/full").unwrap())
        .output()
        .unwrap();
    assert_refused(&fmt, 2, "standard output");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn render_to_dash_writes_standard_output() {
    let dir = scratch("dash");
    let rules = example("c_running_opening_center.asm").display().to_string();
    let model = example("wall_opening_column.ifc").display().to_string();
    let out = run(&["render", &rules, "--ifc", &model, "-o", "-"], &dir);
    assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
    assert!(out.stdout.starts_with(b"<svg") || out.stdout.starts_with(b"<?xml"));
    assert!(!dir.join("-").exists(), "no file named `-`");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[cfg(unix)]
#[test]
fn outputs_never_replace_devices_fifos_links_or_the_inputs() {
    let dir = scratch("targets");
    std::fs::copy(example("wall_opening_column.ifc"), dir.join("m.ifc")).unwrap();
    let model = std::fs::read(dir.join("m.ifc")).unwrap();
    assert_refused(&run(&["elem", "m.ifc", "-o", "m.ifc"], &dir), 2, "inputs");
    std::fs::hard_link(dir.join("m.ifc"), dir.join("same.ifc")).unwrap();
    assert_refused(&run(&["elem", "m.ifc", "-o", "same.ifc"], &dir), 2, "inputs");
    assert_eq!(
        std::fs::read(dir.join("m.ifc")).unwrap(),
        model,
        "the model is untouched"
    );

    std::os::unix::fs::symlink("m.ifc", dir.join("link.json")).unwrap();
    assert_refused(
        &run(&["elem", "m.ifc", "-o", "link.json"], &dir),
        2,
        "symbolic link",
    );
    assert!(std::fs::symlink_metadata(dir.join("link.json"))
        .unwrap()
        .file_type()
        .is_symlink());

    let fifo = dir.join("fifo");
    assert!(Command::new("mkfifo").arg(&fifo).status().unwrap().success());
    assert_refused(&run(&["elem", "m.ifc", "-o", "fifo"], &dir), 2, "FIFO");
    assert_refused(&run(&["elem", "m.ifc", "-o", "/dev/null"], &dir), 2, "device");

    let rules = example("c_running_opening_center.asm").display().to_string();
    std::fs::copy(&rules, dir.join("c.asm")).unwrap();
    assert_refused(
        &run(&["compile", "c.asm", "--ifc", "m.ifc", "-o", "c.asm"], &dir),
        2,
        "inputs",
    );
    assert_eq!(
        std::fs::read_to_string(dir.join("c.asm")).unwrap(),
        std::fs::read_to_string(&rules).unwrap()
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

/// `asmc compile` of a model whose spec takes a while to write (one 2 km wall) to `spec.json`.
fn compile_long_wall(dir: &Path) -> Command {
    let elem = r#"{"wall":{"id":"W-long","name":null,"ifc_class":"IfcWall","origin":[0.0,0.0,0.0],"x_axis":[1.0,0.0,0.0],"y_axis":[0.0,1.0,0.0],"z_axis":[0.0,0.0,1.0],"length":2000000.0,"height":3000.0,"thickness":115.0},"openings":[],"reference":null}"#;
    std::fs::write(dir.join("long.json"), elem).unwrap();
    let mut command = asmc();
    command
        .arg("compile")
        .arg(example("b_running_wall_center.asm"))
        .args(["--elem", "long.json", "-o", "spec.json"])
        .current_dir(dir);
    command
}

/// Starts `compile` of the long wall to `spec.json` and waits until its temporary exists.
#[cfg(unix)]
fn start_writing(dir: &Path) -> std::process::Child {
    let mut child = compile_long_wall(dir).stderr(Stdio::null()).spawn().unwrap();
    let tmp = dir.join(".spec.json.asmc-tmp");
    let started = std::time::Instant::now();
    while !tmp.exists() {
        assert!(
            child.try_wait().unwrap().is_none(),
            "compile ended before writing"
        );
        assert!(started.elapsed().as_secs() < 60, "no temporary appeared");
        std::thread::sleep(std::time::Duration::from_millis(1));
    }
    child
}

#[cfg(unix)]
#[test]
fn a_signal_removes_the_temporary_and_a_killed_runs_temporary_is_taken_over() {
    use std::os::unix::process::ExitStatusExt;
    let dir = scratch("signal");
    let tmp = dir.join(".spec.json.asmc-tmp");

    let child = start_writing(&dir);
    assert!(Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap()
        .success());
    let status = child.wait_with_output().unwrap().status;
    assert_eq!(status.signal(), Some(15), "{status:?}");
    assert!(!tmp.exists(), "SIGTERM removed the temporary");
    assert!(!dir.join("spec.json").exists(), "nothing half-written");

    let child = start_writing(&dir);
    assert!(Command::new("kill")
        .args(["-KILL", &child.id().to_string()])
        .status()
        .unwrap()
        .success());
    child.wait_with_output().unwrap();
    assert!(tmp.exists(), "SIGKILL cannot be handled: the temporary stays");
    let again = compile_long_wall(&dir).output().unwrap();
    assert_eq!(again.status.code(), Some(0), "{}", stderr(&again));
    assert!(!tmp.exists(), "the next run took the stale temporary over");
    assert!(dir.join("spec.json").exists());
    std::fs::remove_dir_all(&dir).unwrap();
}
