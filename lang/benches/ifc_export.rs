//! Writing the laid units into the IFC model (`asmc export --format ifc`): the generated model
//! of 1,000 walls (`support::write_model`, each 240 mm thick, with a window), every wall laid
//! in running bond of units as wide as the wall, all 1,000 specs exported into one copy of the model, on one core. Reported
//! in MB written per second; the checks against the model ([`prepare`]) are timed apart.

#[path = "support/rules.rs"]
mod rules;
mod support;

use asmrep::asmrep::RuleSpans;
use asmrep::elem::ifc::{extract, ExtractOptions};
use asmrep::elem::step::StepFile;
use asmrep::export::ifc::{prepare, IfcOptions};
use asmrep::pipeline::Inputs;
use asmrep::spec::TaskSpec;
use asmrep::SourceFile;
use criterion::{criterion_group, criterion_main, Criterion, Throughput};

const WALLS: usize = 1000;

/// The model and one spec per wall, as `asmc compile --all` then `asmc export` would see them.
fn model_and_specs() -> (StepFile, Vec<TaskSpec>) {
    let mut bytes = Vec::new();
    support::write_model(&mut bytes, WALLS).expect("the model is written");
    let step = StepFile::parse(bytes.clone()).expect("the generated model reads");
    let walls = extract(&step, &ExtractOptions::default())
        .expect("the generated model extracts")
        .elem
        .walls;
    // The model's walls are a brick (240 mm) thick: one leaf of units that wide.
    let mut rules = rules::rules();
    rules.block.width = 240.0;
    let (spans, rules_file) = (RuleSpans::default(), SourceFile::new("rules.json", ""));
    let inputs = Inputs::new(&rules, &spans, &rules_file, "bench.ifc", &bytes);
    // A wall the bond cannot lay (a pier too narrow for it) has no spec, as in `asmc compile`.
    let specs: Vec<TaskSpec> = walls
        .iter()
        .filter_map(|elem| inputs.compile(elem).spec().map(|spec| spec.task_spec()))
        .collect();
    assert!(
        specs.len() * 10 >= WALLS * 9,
        "most walls compile: {}",
        specs.len()
    );
    (step, specs)
}

fn benches(c: &mut Criterion) {
    let (step, specs) = model_and_specs();
    let units: usize = specs.iter().map(|s| s.units.len()).sum();
    let export = prepare(&step, &specs, IfcOptions::default()).expect("the specs fit the model");
    let written = export
        .write(&mut std::io::sink())
        .expect("a sink takes everything");
    println!(
        "{} of {WALLS} walls laid, {units} units: {:.1} MB written ({} B a unit), the model {:.1} MB",
        specs.len(),
        written as f64 / 1e6,
        (written as usize - step.bytes().len()) / units,
        step.bytes().len() as f64 / 1e6
    );
    let mut group = c.benchmark_group("ifc export");
    group.sample_size(10);
    group.throughput(Throughput::Bytes(written));
    group.bench_function("1000 walls: write", |b| {
        b.iter(|| {
            export
                .write(&mut std::io::sink())
                .expect("a sink takes everything")
        })
    });
    group.bench_function("1000 walls: check and plan", |b| {
        b.iter(|| prepare(&step, &specs, IfcOptions::default()).is_ok())
    });
    group.finish();
}

criterion_group!(ifc_export_benches, benches);
criterion_main!(ifc_export_benches);
