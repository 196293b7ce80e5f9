//! Compile + serialise throughput and memory: one 100 m × 3 m wall with openings, a model of
//! 1,000 walls, and the 100 m wall one brick thick in Flemish bond (stretchers in two leaves and
//! headers through the wall in every course). Each on one core (`Spec::write`), and as `asmc`
//! compiles them: walls on every core, and each spec's pieces (a large wall's unit records)
//! written on every core. Targets: ≥ 5 million units/s, ≤ 300 bytes of heap per unit.
//!
//! Peak heap is measured with a counting allocator around one untimed run of each workload and
//! printed before criterion's timings (`peak heap … bytes/unit`).

#[path = "support/rules.rs"]
mod rules;
/// How `asmc` writes a spec (a large wall's pieces on every core), measured as it is. (Its
/// tests are built with the benchmark, as benchmarks are built as tests, and not run.)
#[allow(dead_code)]
#[path = "../../cli/src/spec_writer.rs"]
mod spec_writer;

use asmrep::asmrep::{AsmRep, RuleSpans};
use asmrep::elem::{ElemRep, Opening, Wall};
use asmrep::pipeline::Inputs;
use asmrep::SourceFile;
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use rayon::prelude::*;
use rules::rules;
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static CURRENT: AtomicUsize = AtomicUsize::new(0);
static PEAK: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        let now = CURRENT.fetch_add(layout.size(), Ordering::Relaxed) + layout.size();
        PEAK.fetch_max(now, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }

    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        CURRENT.fetch_sub(layout.size(), Ordering::Relaxed);
        unsafe { System.dealloc(ptr, layout) }
    }

    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if new_size > layout.size() {
            let now =
                CURRENT.fetch_add(new_size - layout.size(), Ordering::Relaxed) + new_size - layout.size();
            PEAK.fetch_max(now, Ordering::Relaxed);
        } else {
            CURRENT.fetch_sub(layout.size() - new_size, Ordering::Relaxed);
        }
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// The rules in Flemish bond, as `std::bonds::flemish` writes them.
fn flemish_rules() -> AsmRep {
    let mut rules = rules();
    rules.pattern.bond = asmrep::asmrep::Bond::Flemish;
    rules.pattern.offset = 0.0;
    rules.pattern.collar_joint = Some(10.0);
    rules.pattern.courses = serde_json::from_str(
        r#"[{"lay": "flemish", "shift": 0, "closer": "queen_closer"},
            {"lay": "flemish", "shift": 0.75, "closer": "queen_closer"}]"#,
    )
    .unwrap();
    rules
}

fn wall(id: usize, length: f64, openings: usize) -> ElemRep {
    let angle = (id as f64 * 0.37).rem_euclid(std::f64::consts::TAU);
    let (s, c) = angle.sin_cos();
    let spacing = length / (openings as f64 + 1.0);
    ElemRep {
        wall: Wall {
            id: format!("W{id}"),
            name: None,
            ifc_class: "IfcWall".into(),
            storey: None,
            origin: [id as f64 * 7000.0, 1000.0, 0.0],
            x_axis: [c, s, 0.0],
            y_axis: [-s, c, 0.0],
            z_axis: [0.0, 0.0, 1.0],
            length,
            height: 3000.0,
            thickness: 115.0,
        },
        openings: (0..openings)
            .map(|k| {
                let centre = spacing * (k as f64 + 1.0);
                // Every fourth opening a door to the floor.
                let z_min = if k % 4 == 3 { 0.0 } else { 900.0 };
                Opening {
                    id: format!("W{id}-O{k}"),
                    name: None,
                    filling: None,
                    x_min: centre - 600.0,
                    x_max: centre + 600.0,
                    z_min,
                    z_max: 2400.0,
                }
            })
            .collect(),
        reference: None,
        clips: Vec::new(),
    }
}

/// The 100 m wall one brick thick in brick dimensions, as a bond with headers needs: 99,990 mm
/// long (800 × 125 mm less a joint), 24 windows 1,260 mm wide (10 × 125 mm and a joint) every
/// 4,000 mm, so that every pier is a whole number of half bricks less a joint.
fn one_brick_wall() -> ElemRep {
    let mut elem = wall(0, 99_990.0, 24);
    elem.wall.thickness = 240.0;
    for (k, o) in elem.openings.iter_mut().enumerate() {
        o.x_min = 1490.0 + 4000.0 * k as f64;
        o.x_max = o.x_min + 1260.0;
    }
    elem
}

/// Compiles and serialises `walls` into a discarding writer through the pipeline of `asmc
/// compile` (empty files: hashing them is not the compiler's cost), one after another on this
/// thread; returns the units laid.
fn compile_all(rules: &AsmRep, walls: &[ElemRep]) -> usize {
    let (spans, rules_file) = (RuleSpans::default(), SourceFile::new("rules.json", ""));
    let inputs = Inputs::new(rules, &spans, &rules_file, "model.json", b"");
    let mut units = 0;
    for elem in walls {
        let wall = inputs.compile(elem);
        let spec = wall.spec().expect("the benchmark walls compile");
        spec.write(&mut std::io::sink()).unwrap();
        units += spec.layout.units.len();
    }
    units
}

/// [`compile_all`] as `asmc compile` runs it: several walls (`--all`) on rayon's threads, one
/// wall's spec in pieces on every core.
fn compile_all_on_every_core(rules: &AsmRep, walls: &[ElemRep]) -> usize {
    let (spans, rules_file) = (RuleSpans::default(), SourceFile::new("rules.json", ""));
    let inputs = Inputs::new(rules, &spans, &rules_file, "model.json", b"");
    let one = |elem: &ElemRep| {
        let wall = inputs.compile(elem);
        let spec = wall.spec().expect("the benchmark walls compile");
        spec_writer::write_spec(&spec, &mut std::io::sink()).unwrap();
        spec.layout.units.len()
    };
    if walls.len() > 1 {
        walls.par_iter().map(one).sum()
    } else {
        walls.iter().map(one).sum()
    }
}

/// Bytes the spec takes per unit, to relate throughput to output size.
fn bytes_per_unit(rules: &AsmRep, elem: &ElemRep) -> f64 {
    let (spans, rules_file) = (RuleSpans::default(), SourceFile::new("rules.json", ""));
    let inputs = Inputs::new(rules, &spans, &rules_file, "model.json", b"");
    let wall = inputs.compile(elem);
    let spec = wall.spec().unwrap();
    spec.to_vec().len() as f64 / spec.layout.units.len() as f64
}

/// Runs `walls` once under the counting allocator, by `compile`; prints the peak heap per unit
/// of the largest wall (walls compiled one after another peak at one wall's; on every core, at
/// a few walls').
fn peak_heap(
    label: &str,
    rules: &AsmRep,
    walls: &[ElemRep],
    compile: fn(&AsmRep, &[ElemRep]) -> usize,
) -> usize {
    let base = CURRENT.load(Ordering::Relaxed);
    PEAK.store(base, Ordering::Relaxed);
    let units = compile(rules, walls);
    let peak = PEAK.load(Ordering::Relaxed) - base;
    let largest = walls
        .iter()
        .map(|w| compile_all(rules, std::slice::from_ref(w)))
        .max()
        .unwrap_or(1);
    println!(
        "{label}: {units} units, peak heap {peak} bytes, largest wall {largest} units: {:.1} bytes/unit (inputs excluded); spec {:.1} bytes/unit",
        peak as f64 / largest as f64,
        bytes_per_unit(rules, &walls[0])
    );
    units
}

/// This thread's CPU time in ns (Linux `/proc/thread-self/schedstat`), so that throughput can
/// be stated per core-second even on a loaded machine; `None` elsewhere.
fn cpu_ns() -> Option<u64> {
    let text = std::fs::read_to_string("/proc/thread-self/schedstat").ok()?;
    text.split_whitespace().next()?.parse().ok()
}

/// Units per second of CPU time over a few untimed repetitions.
fn cpu_throughput(label: &str, rules: &AsmRep, walls: &[ElemRep], repetitions: usize) {
    let (Some(start), wall_clock) = (cpu_ns(), std::time::Instant::now()) else {
        return;
    };
    let units: usize = (0..repetitions).map(|_| compile_all(rules, walls)).sum();
    let (Some(end), elapsed) = (cpu_ns(), wall_clock.elapsed()) else {
        return;
    };
    let ns = (end - start) as f64;
    println!(
        "{label}: {:.1} ns of CPU per unit = {:.2} M units per CPU-second ({:.2} M units/s wall clock)",
        ns / units as f64,
        units as f64 / ns * 1e3,
        units as f64 / elapsed.as_secs_f64() / 1e6
    );
}

fn benches(c: &mut Criterion) {
    let rules = rules();
    let long = vec![wall(0, 100_000.0, 24)];
    let model: Vec<ElemRep> = (0..1000)
        .map(|i| wall(i, 2000.0 + (i % 11) as f64 * 1000.0, i % 3))
        .collect();

    let flemish = flemish_rules();
    let one_brick = vec![one_brick_wall()];

    let workloads = [
        ("100 m x 3 m wall, 24 openings", &rules, &long, 200),
        ("1000 walls", &rules, &model, 3),
        (
            "100 m x 3 m one-brick wall, Flemish bond",
            &flemish,
            &one_brick,
            100,
        ),
    ];
    let mut units = Vec::new();
    for (label, rules, walls, repetitions) in workloads {
        units.push(peak_heap(label, rules, walls, compile_all));
        peak_heap(
            &format!("{label}, on every core"),
            rules,
            walls,
            compile_all_on_every_core,
        );
        cpu_throughput(label, rules, walls, repetitions);
    }

    let mut group = c.benchmark_group("compile+serialise");
    group.sample_size(20);
    for ((label, rules, walls, _), units) in workloads.into_iter().zip(units) {
        group.throughput(Throughput::Elements(units as u64));
        group.bench_function(label, |b| b.iter(|| compile_all(rules, walls)));
        group.bench_function(format!("{label}, on every core"), |b| {
            b.iter(|| compile_all_on_every_core(rules, walls))
        });
    }
    group.finish();
}

criterion_group!(compile_benches, benches);
criterion_main!(compile_benches);
