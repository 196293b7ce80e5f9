//! `asmc build` end to end (read, graph, compile, write) on generated buildings, as a user
//! runs it: the release binary on a project file. Prints for each model its walls, units,
//! seconds, units per second and the peak memory (the child's maximum resident set) per unit,
//! on all cores and on one, with the output on the project's disk and in memory (tmpfs, where
//! the machine has `/dev/shm`). Run with `cargo bench -p asmc --bench build`; the README's
//! Performance section records what it measured.
//!
//! * `rooms_1000_walls_10_storeys`: 250 rooms of four 115 mm walls, 25 a storey, bonded at
//!   every corner (`write_rooms`).
//! * `walls_20000`: the reader's benchmark model, 20,000 240 mm walls standing alone, with a
//!   window and a column each (`write_model`, 62.6 MB), laid by the compile benchmark's NF rules
//!   as that benchmark lays them: what depends on the model's size.

#[path = "support/rooms.rs"]
mod rooms;
#[path = "../../lang/benches/support/mod.rs"]
mod support;

use std::path::{Path, PathBuf};
use std::time::Instant;

const HALF_BRICK: &str = "asmrep 1\nblock {\n    size = 240 mm x 115 mm x 71 mm\n}\npattern {\n    bond = running\n    offset = 1/2\n    head_joint = 10 mm\n    bed_joint = 12 mm\n}\nlayout {\n    align = wall_center\n    anchor = unit_center\n}\n";

/// Writes a generated model; returns its number of walls.
type WriteModel = fn(&mut std::fs::File) -> std::io::Result<usize>;

/// Runs `command` to its end: its exit status and its own peak resident set, bytes. Its own,
/// not `RUSAGE_CHILDREN`'s maximum over every child: a child forked while this process held a
/// parsed `building.json` counts those pages too until it execs.
// wait4 reaps the child: std's wait() would find it gone.
#[allow(clippy::zombie_processes)]
fn run_measured(command: &mut std::process::Command) -> (std::process::ExitStatus, u64) {
    use std::os::unix::process::ExitStatusExt;
    let child = command.spawn().expect("asmc runs");
    let mut status = 0;
    // SAFETY: wait4 writes the status and the usage into what it is given; the child is ours
    // and not waited for elsewhere.
    let usage = unsafe {
        let mut usage: libc::rusage = std::mem::zeroed();
        let pid = libc::wait4(child.id() as libc::pid_t, &mut status, 0, &mut usage);
        assert_eq!(pid, child.id() as libc::pid_t, "wait4 failed");
        usage
    };
    (
        std::process::ExitStatus::from_raw(status),
        usage.ru_maxrss as u64 * 1024,
    )
}

fn run(dir: &Path, out: &Path, threads: Option<&str>) -> (f64, u64, u64) {
    let _ = std::fs::remove_dir_all(out);
    let log = dir.join("build.log");
    let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_asmc"));
    command
        .arg("build")
        .arg(dir.join("asmrep.toml"))
        .arg("--out-dir")
        .arg(out)
        .stdout(std::process::Stdio::null())
        .stderr(std::fs::File::create(&log).unwrap());
    if let Some(n) = threads {
        command.env("RAYON_NUM_THREADS", n);
    }
    let started = Instant::now();
    let (status, peak) = run_measured(&mut command);
    let seconds = started.elapsed().as_secs_f64();
    assert!(
        status.success(),
        "{}",
        std::fs::read_to_string(&log).unwrap_or_default()
    );
    // The totals' line alone: the document of 20,000 walls is large.
    let text = std::fs::read_to_string(out.join("building.json")).unwrap();
    let totals = text
        .lines()
        .find_map(|l| l.trim_start().strip_prefix("\"totals\":"))
        .expect("building.json has its totals");
    let totals: serde_json::Value = serde_json::from_str(totals.trim_end_matches(',')).unwrap();
    (seconds, totals["units"].as_u64().unwrap(), peak)
}

/// Where the specs go: the disk the project is on (the build flushes them to it before it
/// writes `building.json`), and, where the machine has one, a directory in memory (tmpfs),
/// which shows what the build does apart from the disk's speed.
fn outputs(dir: &Path) -> Vec<(&'static str, PathBuf)> {
    let mut outputs = vec![("to disk", dir.join("out"))];
    let shm = Path::new("/dev/shm");
    if shm.is_dir() {
        let name = format!("asmrep-bench-build-{}", std::process::id());
        outputs.push(("in memory", shm.join(name)));
    }
    outputs
}

fn bench(name: &str, dir: &Path, walls: usize) {
    for (place, out) in outputs(dir) {
        // Each figure is the best of three runs: the machine is shared.
        for (label, threads) in [("all cores", None), ("one core", Some("1"))] {
            let mut best: Option<(f64, u64)> = None;
            let mut peak = 0;
            for _ in 0..3 {
                let (seconds, units, rss) = run(dir, &out, threads);
                peak = peak.max(rss);
                best = Some(match best {
                    Some((s, _)) if s <= seconds => (s, units),
                    _ => (seconds, units),
                });
            }
            let (seconds, units) = best.unwrap();
            println!(
                "{name} ({label}, {place}): {walls} walls, {units} units in {seconds:.2} s: {:.2} M units/s; peak resident set {:.0} MB, {:.0} B a unit",
                units as f64 / seconds / 1e6,
                peak as f64 / 1e6,
                peak as f64 / units as f64
            );
        }
        if place == "in memory" {
            let _ = std::fs::remove_dir_all(&out);
        }
    }
}

fn main() {
    // `cargo bench` passes `--bench`; a filter argument picks a model.
    let filter = std::env::args().skip(1).find(|a| !a.starts_with('-'));
    let root = Path::new(env!("CARGO_TARGET_TMPDIR")).join("bench-build");
    let models: [(&str, &str, &str, WriteModel); 2] = [
        ("rooms_1000_walls_10_storeys", "115 mm", HALF_BRICK, |f| {
            rooms::write_rooms(f, 10, 25)
        }),
        ("walls_20000", "240 mm", HALF_BRICK, |f| {
            support::write_model(f, 20_000)
        }),
    ];
    for (name, thickness, rules, write) in models {
        if filter.as_deref().is_some_and(|f| !name.contains(f)) {
            continue;
        }
        let dir = root.join(name);
        std::fs::create_dir_all(&dir).unwrap();
        let walls = write(&mut std::fs::File::create(dir.join("model.ifc")).unwrap()).unwrap();
        std::fs::write(dir.join("rules.asm"), rules).unwrap();
        std::fs::write(
            dir.join("asmrep.toml"),
            format!("model = \"model.ifc\"\n\n[[walls]]\nmatch = {{ thickness = \"{thickness}\" }}\nrules = \"rules.asm\"\n"),
        )
        .unwrap();
        bench(name, &dir, walls);
    }
}
