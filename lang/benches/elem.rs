//! Reading a large IFC model: index the STEP text and extract every wall (frame, openings,
//! reference), one core. Target (issue 3): at least 200 MB/s, peak memory under twice the
//! file size.
//!
//! The model (≥ 50 MB, 20 000 walls with openings) is generated deterministically into
//! `$TMPDIR/asmrep-bench-elem.ifc` and left there, so that the IfcOpenShell comparison
//! (`lang/benches/ifcopenshell_compare.py`) can run on the very same file. Before the timed
//! runs, one run measures the peak resident memory it adds (Linux: VmHWM after resetting it).

mod support;

use asmrep::elem::ifc::{extract, ExtractOptions};
use asmrep::elem::step::StepFile;
use criterion::{criterion_group, Criterion, Throughput};
use std::path::{Path, PathBuf};

const WALLS: usize = 20_000;

fn model() -> PathBuf {
    let path = std::env::temp_dir().join("asmrep-bench-elem.ifc");
    let mut out = std::io::BufWriter::new(std::fs::File::create(&path).expect("the temp dir is writable"));
    support::write_model(&mut out, WALLS).expect("the model is written");
    drop(out);
    path
}

fn read_and_extract(path: &Path) -> usize {
    let file = std::fs::File::open(path).expect("the generated model opens");
    // Mapped and populated, as `asmc` reads a model this large.
    // SAFETY: read-only, private to this process; nothing truncates the file meanwhile.
    let map = unsafe { memmap2::MmapOptions::new().populate().map(&file) }.expect("the model maps");
    let step = StepFile::parse(map).expect("the generated model reads");
    let extraction = extract(&step, &ExtractOptions::default()).expect("the generated model extracts");
    assert!(!extraction.has_errors(), "{:?}", extraction.diagnostics.first());
    assert_eq!(extraction.elem.walls.len(), WALLS);
    extraction.elem.walls.len()
}

/// `VmHWM` or `VmRSS` of this process in bytes (Linux only).
fn status_bytes(field: &str) -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with(field))?;
    let kb: u64 = line.split_whitespace().nth(1)?.parse().ok()?;
    Some(kb * 1024)
}

/// CPU time (user + system) of this process in seconds, from /proc/self/stat (Linux), so
/// that throughput can be stated per core even on a machine busy with other work.
fn cpu_seconds() -> Option<f64> {
    let stat = std::fs::read_to_string("/proc/self/stat").ok()?;
    // Fields after the command name, which is in parentheses and may contain spaces.
    let rest = &stat[stat.rfind(')')? + 2..];
    let fields: Vec<&str> = rest.split_whitespace().collect();
    let ticks: f64 = fields.get(11)?.parse::<f64>().ok()? + fields.get(12)?.parse::<f64>().ok()?;
    // USER_HZ is 100 on every Linux this runs on (sysconf would need libc).
    Some(ticks / 100.0)
}

fn report_peak_memory(path: &Path) {
    let size = std::fs::metadata(path).map_or(0, |m| m.len());
    // Writing 5 to clear_refs resets VmHWM to the current RSS (Linux ≥ 4.0).
    let reset = std::fs::write("/proc/self/clear_refs", "5").is_ok();
    let (Some(before), true) = (status_bytes("VmRSS:"), reset) else {
        eprintln!("elem: peak memory not measured (needs Linux /proc)");
        return;
    };
    let (start, cpu_start) = (std::time::Instant::now(), cpu_seconds());
    read_and_extract(path);
    let elapsed = start.elapsed().as_secs_f64();
    let cpu = cpu_seconds()
        .zip(cpu_start)
        .map_or(f64::NAN, |(end, start)| end - start);
    let peak = status_bytes("VmHWM:").unwrap_or(before);
    let added = peak.saturating_sub(before);
    eprintln!(
        "elem: {:.1} MB, {WALLS} walls; one run {:.3} s wall clock ({:.0} MB/s), {:.2} s CPU ({:.0} MB/s per core); \
         peak memory added {:.1} MB = {:.2} x the file size",
        size as f64 / 1e6,
        elapsed,
        size as f64 / 1e6 / elapsed,
        cpu,
        size as f64 / 1e6 / cpu,
        added as f64 / 1e6,
        added as f64 / size as f64
    );
}

fn bench_elem(c: &mut Criterion) {
    let path = model();
    report_peak_memory(&path);
    let size = std::fs::metadata(&path).expect("the model exists").len();
    let mut group = c.benchmark_group("elem");
    group.sample_size(10);
    group.throughput(Throughput::Bytes(size));
    group.bench_function("read_and_extract_all_walls", |b| {
        b.iter(|| read_and_extract(&path))
    });
    group.finish();
}

criterion_group!(benches, bench_elem);

fn main() {
    benches();
    Criterion::default().configure_from_args().final_summary();
}
