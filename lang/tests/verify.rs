//! Golden-file tests of the verifier: one folder per case under `tests/verify/`, holding a task
//! spec (`spec.json`, small and hand-made: a few courses, a few units) and the snapshot of what
//! `verify` reports on it (`report.snap`): each failure with its code, then the summary.

use asmrep::spec::TaskSpec;
use std::fmt::Write as _;
use std::path::Path;

fn report_text(spec: &TaskSpec) -> String {
    let report = asmrep::verify::verify(spec);
    let mut text = String::new();
    for f in &report.failures {
        writeln!(text, "error[{}]: {}", f.code, f.message).unwrap();
    }
    let s = &report.summary;
    writeln!(
        text,
        "{}: {} units ({} whole, {} cut, {} lintels) in {} courses; face {:.6} m² = units {:.6} + joints {:.6} + openings {:.6} + gaps {:.6} + bed joints and top {:.6}",
        if report.failures.is_empty() { "ok" } else { "failed" },
        s.units, s.whole, s.cut, s.lintels, s.courses, s.wall_area, s.unit_area, s.joint_area, s.opening_area, s.gap_area, s.bed_area
    )
    .unwrap();
    text
}

fn run_case(dir: &Path) {
    let text = std::fs::read_to_string(dir.join("spec.json")).expect("a case has spec.json");
    let spec: TaskSpec = serde_json::from_str(&text).expect("the case's spec.json is a task spec");
    insta::with_settings!({snapshot_path => dir, prepend_module_to_snapshot => false, omit_expression => true}, {
        insta::assert_snapshot!("report", report_text(&spec));
    });
}

include!(concat!(env!("OUT_DIR"), "/cases_verify.rs"));
