//! Parse + check throughput on generated rule files of 2,000 and 10,000 lines (target: at least
//! 20 MB/s, so that the language server can re-check on every keystroke), and the formatter.
//!
//! Measured twice: in wall time (criterion's default), and in the CPU time of the benchmark's
//! thread (`parse_check_cpu`), which a busy machine — other builds on the same cores — does not
//! inflate.

use asmrep::check::{analyze, StdlibOnly};
use asmrep::SourceFile;
use criterion::measurement::{Measurement, ValueFormatter, WallTime};
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};
use std::hint::black_box;
use std::time::Duration;

/// The CPU time the calling thread has used.
fn thread_cpu_time() -> Duration {
    let mut now = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `clock_gettime` only writes the timespec it is given.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut now) };
    Duration::new(now.tv_sec as u64, now.tv_nsec as u32)
}

struct ThreadCpuTime;

impl Measurement for ThreadCpuTime {
    type Intermediate = Duration;
    type Value = Duration;

    fn start(&self) -> Duration {
        thread_cpu_time()
    }

    fn end(&self, start: Duration) -> Duration {
        thread_cpu_time().saturating_sub(start)
    }

    fn add(&self, a: &Duration, b: &Duration) -> Duration {
        *a + *b
    }

    fn zero(&self) -> Duration {
        Duration::ZERO
    }

    fn to_f64(&self, value: &Duration) -> f64 {
        value.as_nanos() as f64
    }

    fn formatter(&self) -> &dyn ValueFormatter {
        // Both are durations in nanoseconds: the wall-time formatter fits.
        static WALL: WallTime = WallTime;
        WALL.formatter()
    }
}

/// A rule file of about `lines` lines: named definitions of every kind (with comments, as a
/// person or a model writes them), then rules that use some of them.
fn generate(lines: usize) -> String {
    let mut text = String::from("asmrep 1\n\nuse std::formats::NF\nuse std::bonds\n\n");
    let mut i = 0;
    let mut written = text.matches('\n').count();
    while written + 30 < lines {
        let definitions = format!(
            "# Bond {i}, as drawn on sheet {i}.\npattern bond_{i} {{\n    bond       = running\n    offset     = 1/3\n    head_joint = 10 mm\n    bed_joint  = 12 mm\n}}\n\n\
             block unit_{i} {{\n    size     = 240 mm x 115 mm x 71 mm     # actual size\n    material = \"clay brick\"\n}}\n\n\
             layout layout_{i} {{\n    align  = wall_center\n    anchor = unit_center\n    shift  = 5 mm\n    edge {{\n        min_cut     = 60 mm\n        joint_range = 8 mm .. 14 mm\n        absorb      = 5 mm\n    }}\n}}\n\n\
             pattern variant_{i} = bonds::third_running with {{ head_joint = 3/8 in }}\n\n"
        );
        written += definitions.matches('\n').count();
        text.push_str(&definitions);
        i += 1;
    }
    text.push_str("block nf_unit = NF\n\nblock = unit_0 with { material = \"clinker\" }\n\npattern = bond_0\n\nlayout = layout_0\n");
    text
}

fn text_10k() -> String {
    generate(10_000)
}

fn parse_check(c: &mut Criterion) {
    let mut group = c.benchmark_group("parse_check");
    for lines in [2_000, 10_000] {
        let file = SourceFile::new("generated.asm", generate(lines));
        let analysis = analyze(&file, &StdlibOnly);
        assert!(
            analysis.diagnostics.is_empty(),
            "{:?}",
            &analysis.diagnostics[..1]
        );
        assert!(analysis.asmrep.is_some());
        group.throughput(Throughput::Bytes(file.text.len() as u64));
        group.bench_with_input(BenchmarkId::new("lines", lines), &file, |b, file| {
            b.iter(|| analyze(black_box(file), &StdlibOnly))
        });
    }
    group.finish();

    let mut group = c.benchmark_group("parse");
    group.throughput(Throughput::Bytes(text_10k().len() as u64));
    let text = text_10k();
    group.bench_function("lines/10000", |b| {
        b.iter(|| asmrep::syntax::parse(black_box(&text)))
    });
    group.bench_function("lex/lines/10000", |b| {
        b.iter(|| asmrep::syntax::lexer::lex(black_box(&text)).tokens.len())
    });
    group.finish();

    let mut group = c.benchmark_group("format");
    let text = generate(10_000);
    group.throughput(Throughput::Bytes(text.len() as u64));
    group.bench_function("lines/10000", |b| {
        b.iter(|| asmrep::syntax::format(black_box(&text)))
    });
    group.finish();

    // Brace floods (issue 17: target under a second each for check with its report, and for
    // format): what `asmc check` and `asmc fmt` do with them.
    let mut group = c.benchmark_group("flood");
    group.sample_size(10);
    let comment = format!("# {}\n", "x".repeat(50_000));
    let floods = [
        ("close_lines", format!("asmrep 1\n{}", "}\n".repeat(5_000))),
        (
            "close_one_line",
            format!("asmrep 1\n{}{comment}", "}".repeat(5_000)),
        ),
        (
            "open_lines",
            format!("asmrep 1\n{}{comment}", "{\n".repeat(5_000)),
        ),
        (
            "open_one_line",
            format!("asmrep 1\n{}{comment}", "{".repeat(5_000)),
        ),
    ];
    for (name, text) in &floods {
        let file = SourceFile::new("flood.asm", text.clone());
        group.bench_function(format!("check_and_report/{name}"), |b| {
            b.iter(|| {
                let analysis = analyze(black_box(&file), &StdlibOnly);
                asmrep::report::render_human(&file, &analysis.diagnostics, false).len()
            })
        });
        group.bench_function(format!("format/{name}"), |b| {
            b.iter(|| asmrep::syntax::format(black_box(text)).is_ok())
        });
    }
    group.finish();
}

fn parse_check_cpu(c: &mut Criterion<ThreadCpuTime>) {
    let mut group = c.benchmark_group("parse_check_cpu");
    for lines in [2_000, 10_000] {
        let file = SourceFile::new("generated.asm", generate(lines));
        group.throughput(Throughput::Bytes(file.text.len() as u64));
        group.bench_with_input(BenchmarkId::new("lines", lines), &file, |b, file| {
            b.iter(|| analyze(black_box(file), &StdlibOnly))
        });
    }
    group.finish();
}

criterion_group!(benches, parse_check);
criterion_group! {
    name = cpu;
    config = Criterion::default().with_measurement(ThreadCpuTime);
    targets = parse_check_cpu
}
criterion_main!(benches, cpu);
