//! Re-planning from the measured wall (`asmrep::replan`).
//!
//! Golden cases are folders under `tests/replan/`: `rules.asm` or `rules.json`, `elem.json` and
//! `asbuilt.json`; the spec is compiled, re-planned, and `report.snap` pins the diagnostics and
//! what moved (each changed unit record and course band, not the whole spec). A case that
//! re-plans must verify, and `elevation.snap` pins its drawing, built units hatched. Beside
//! them: with nothing measured, every compile golden and every shipped example gives its spec
//! back byte for byte; the issue's acceptance cases.

mod support;

use asmrep::replan::{asbuilt, replan, Replanned};
use asmrep::spec::{TaskSpec, UnitStatus};
use asmrep::{Code, SourceFile};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use support::asbuilt::as_built;
use support::spec_bytes;

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("..")
}

/// The spec of the case in `dir` (`rules.asm` or `rules.json`, `elem.json`).
fn compiled(dir: &Path) -> Vec<u8> {
    let (rules, model) = support::case_inputs(dir);
    spec_bytes(&rules, &model).unwrap_or_else(|d| panic!("{}: {d}", dir.display()))
}

fn replanned(spec: &[u8], as_built: &str) -> (TaskSpec, Replanned) {
    let text = std::str::from_utf8(spec).unwrap();
    let parsed: TaskSpec = serde_json::from_str(text).unwrap();
    let as_built = asbuilt::parse(as_built).unwrap();
    let out = replan(text, &parsed, &as_built);
    (parsed, out)
}

const NOTHING: &str = r#"{"format": "asmrep.asbuilt/1", "units": []}"#;

#[test]
fn nothing_measured_gives_every_compile_golden_back_byte_for_byte() {
    let mut cases = 0;
    for entry in std::fs::read_dir(workspace().join("tests/compile")).unwrap() {
        let dir = entry.unwrap().path();
        if dir.join("diagnostics.snap").exists() {
            continue;
        }
        let spec = compiled(&dir);
        let (_, out) = replanned(&spec, NOTHING);
        assert_eq!(out.diagnostics, [], "{}", dir.display());
        assert!(
            out.spec.as_ref() == Some(&spec),
            "{}: not the same bytes",
            dir.display()
        );
        cases += 1;
    }
    assert!(cases > 30, "{cases}");
}

#[test]
fn nothing_measured_gives_every_shipped_example_back_byte_for_byte() {
    let model_path = workspace().join("examples/wall_opening_column.ifc");
    let model = std::fs::read(&model_path).unwrap();
    let loaded = support::load_model(&model_path, &Default::default());
    for name in [
        "a_stack_wall_center",
        "b_running_wall_center",
        "c_running_opening_center",
        "d_running_finish_face",
    ] {
        let (file, analysis) = support::analyze_file(&workspace().join(format!("examples/{name}.asm")));
        let rules = analysis.asmrep.unwrap();
        let inputs = asmrep::pipeline::Inputs::new(&rules, &analysis.spans, &file, "model.ifc", &model);
        let spec = inputs.compile(&loaded.elem.walls[0]).spec().unwrap().to_vec();
        let (_, out) = replanned(&spec, NOTHING);
        assert!(out.spec.as_ref() == Some(&spec), "{name}: not the same bytes");
    }
}

/// The 999 mm wall of running bond NF (joints 8 .. 14 mm, bed joints 10 .. 16 mm): 4 units a
/// course, 7 courses.
fn small_wall() -> Vec<u8> {
    compiled(&workspace().join("tests/compile/mason_wall_999_mm"))
}

fn unit<'s>(spec: &'s TaskSpec, id: &str) -> &'s asmrep::spec::SpecUnit {
    spec.units.iter().find(|u| u.id == id).unwrap()
}

/// The paper's wall (c), its lower 30 courses laid as planned: more units than the writer puts
/// in one piece of records (256), so the built units are found in each piece that holds them.
#[test]
fn every_unit_laid_is_marked_built_in_whichever_piece_of_the_spec_holds_it() {
    let spec = compiled(&workspace().join("tests/compile/paper_c_running_opening_center"));
    let plan: TaskSpec = serde_json::from_slice(&spec).unwrap();
    let laid: Vec<&str> = plan
        .units
        .iter()
        .filter(|u| u.course < 30)
        .map(|u| u.id.as_str())
        .collect();
    assert!(laid.len() > 600, "{} units", laid.len());
    let listed: Vec<(&str, Option<(f64, f64)>)> = laid.iter().map(|&id| (id, None)).collect();
    let (_, out) = replanned(&spec, &as_built(&plan, &listed, &[]));
    let new: TaskSpec = serde_json::from_slice(&out.spec.expect("re-planned")).unwrap();
    let built: Vec<&str> = new
        .units
        .iter()
        .filter(|u| u.status == Some(UnitStatus::Built))
        .map(|u| u.id.as_str())
        .collect();
    assert_eq!(built, laid);
}

/// The head joints of course `c`, mm, by x.
fn joints(spec: &TaskSpec, c: u32) -> Vec<f64> {
    let units: Vec<_> = spec.units.iter().filter(|u| u.course == c).collect();
    units
        .windows(2)
        .map(|p| ((p[1].local.x_min - p[0].local.x_max) * 1e6).round() / 1e3)
        .collect()
}

#[test]
fn a_brick_3_mm_off_along_the_wall_is_absorbed_in_the_neighbouring_joints() {
    let spec = small_wall();
    let plan: TaskSpec = serde_json::from_slice(&spec).unwrap();
    let (_, out) = replanned(&spec, &as_built(&plan, &[("c0u1", Some((3.0, 0.0)))], &[]));
    let new: TaskSpec = serde_json::from_slice(&out.spec.expect("re-planned")).unwrap();
    assert_eq!(joints(&plan, 0), [10.0, 10.0, 10.0, 10.0]);
    // c0u1 is 3 mm right: the joint before it takes 3 mm more, the one after it 2 mm less (to the
    // range's 8 mm), the next one the last 1 mm.
    assert_eq!(joints(&new, 0), [13.0, 8.0, 9.0, 10.0]);
    assert_eq!(unit(&new, "c0u1").status, Some(UnitStatus::Built));
    assert_eq!(unit(&new, "c0u0").local, unit(&plan, "c0u0").local);
    assert_eq!(new.sequence[0], "c0u1");
    assert_eq!(
        out.diagnostics.iter().map(|d| d.code).collect::<Vec<_>>(),
        [Code::W0821]
    );
    let report = asmrep::verify::verify_built(&new, asmrep::verify::DEFAULT_BUILT_TOLERANCE_MM);
    assert!(report.failures.is_empty(), "{:#?}", report.failures);
}

#[test]
fn a_course_measured_3_mm_high_is_brought_back_to_gauge_within_the_next_courses() {
    let spec = small_wall();
    let plan: TaskSpec = serde_json::from_slice(&spec).unwrap();
    let course0: Vec<(&str, Option<(f64, f64)>)> = plan
        .units
        .iter()
        .filter(|u| u.course == 0)
        .map(|u| (u.id.as_str(), None))
        .collect();
    let (_, out) = replanned(&spec, &as_built(&plan, &course0, &[(0, 3.0)]));
    let new: TaskSpec = serde_json::from_slice(&out.spec.expect("re-planned")).unwrap();
    let band = |s: &TaskSpec, c: usize| {
        let k = &s.courses[c];
        [(k.z_min * 1e6).round() / 1e3, (k.z_max * 1e6).round() / 1e3]
    };
    let bed = |s: &TaskSpec, c: usize| ((s.courses[c].z_min - s.courses[c - 1].z_max) * 1e6).round() / 1e3;
    assert_eq!(band(&new, 0)[1], band(&plan, 0)[1] + 3.0);
    // The gauge rod spread the planned bed joints to 14 mm (to meet the top); the range goes
    // down to 10 mm, so the next bed joint takes the 3 mm back.
    assert_eq!((bed(&plan, 1), bed(&plan, 2)), (14.0, 14.0));
    assert_eq!((bed(&new, 1), bed(&new, 2)), (11.0, 14.0));
    for c in 1..plan.courses.len() {
        assert_eq!(
            band(&new, c),
            band(&plan, c),
            "course {c} is back on its course line"
        );
    }
    assert_eq!(unit(&new, "c1u0"), unit(&plan, "c1u0"));
    assert!(unit(&new, "c0u0").status.is_some());
}

#[test]
fn a_25_mm_deviation_the_joints_cannot_take_is_an_error_naming_the_units_and_the_amount() {
    let spec = small_wall();
    let plan: TaskSpec = serde_json::from_slice(&spec).unwrap();
    let (_, out) = replanned(
        &spec,
        &as_built(&plan, &[("c0u1", None), ("c0u3", Some((25.0, 0.0)))], &[]),
    );
    assert!(out.spec.is_none());
    let errors: Vec<_> = out.diagnostics.iter().filter(|d| d.is_error()).collect();
    assert_eq!(errors.len(), 1, "{errors:#?}");
    assert_eq!(errors[0].code, Code::E0807);
    for part in ["c0u1", "c0u3", "c0u2", "25 mm more", "take 8 mm"] {
        assert!(errors[0].message.contains(part), "{}", errors[0].message);
    }
}

/// The changed unit records and course bands, in mm.
fn moved(plan: &TaskSpec, new: &TaskSpec) -> String {
    let mm = |m: f64| asmrep::format_length::in_message(m * 1000.0);
    let mut out = String::new();
    for (a, b) in plan.courses.iter().zip(&new.courses) {
        if a != b {
            let _ = writeln!(
                out,
                "course {}: z {} .. {} → {} .. {}",
                a.index,
                mm(a.z_min),
                mm(a.z_max),
                mm(b.z_min),
                mm(b.z_max)
            );
        }
    }
    for (a, b) in plan.units.iter().zip(&new.units) {
        if a == b {
            continue;
        }
        let (l, m) = (&a.local, &b.local);
        let _ = write!(out, "{}:", a.id);
        if b.status.is_some() {
            out.push_str(" built");
        }
        for (name, p, q) in [
            ("x_min", l.x_min, m.x_min),
            ("x_max", l.x_max, m.x_max),
            ("z_min", l.z_min, m.z_min),
        ] {
            if (p - q).abs() > 5e-7 {
                let _ = write!(out, " {name} {} → {}", mm(p), mm(q));
            }
        }
        if a.kind != b.kind || a.cut != b.cut {
            let _ = write!(out, " {:?} {:?} → {:?} {:?}", a.kind, a.cut, b.kind, b.cut);
        }
        if a.supports != b.supports {
            let _ = write!(out, " supports {:?} → {:?}", a.supports, b.supports);
        }
        out.push('\n');
    }
    let _ = writeln!(
        out,
        "sequence: {}",
        new.sequence
            .iter()
            .take(12)
            .cloned()
            .collect::<Vec<_>>()
            .join(" ")
    );
    out
}

fn run_case(dir: &Path) {
    let spec = compiled(dir);
    let as_built_text = std::fs::read_to_string(dir.join("asbuilt.json")).unwrap();
    let (plan, out) = replanned(&spec, &as_built_text);
    let mut report = asmrep::report::render_human(
        &SourceFile::new("asbuilt.json", as_built_text.clone()),
        &out.diagnostics,
        false,
    );
    match &out.spec {
        Some(bytes) => {
            let new: TaskSpec = serde_json::from_slice(bytes).unwrap();
            let verified = asmrep::verify::verify(&new);
            assert!(
                verified.failures.is_empty(),
                "{}: {:#?}",
                dir.display(),
                verified.failures
            );
            report.push_str("\nre-planned; what moved:\n");
            report.push_str(&moved(&plan, &new));
            // The elevation shows the built units apart (hatched, and in the legend).
            let elevation = asmrep::render::elevation_svg(&new);
            assert!(elevation.contains("built (measured)</text>"), "{}", dir.display());
            if elevation.len() <= support::summary::FULL_SNAPSHOT_MAX {
                insta::with_settings!({snapshot_path => dir, prepend_module_to_snapshot => false, omit_expression => true}, {
                    insta::assert_snapshot!("elevation", elevation);
                });
            }
        }
        None => report.push_str("\nnot re-planned\n"),
    }
    insta::with_settings!({snapshot_path => dir, prepend_module_to_snapshot => false, omit_expression => true}, {
        insta::assert_snapshot!("report", report);
    });
}

include!(concat!(env!("OUT_DIR"), "/cases_replan.rs"));

/// What is built is built: a straight joint between built units is not one; beside a planned
/// unit it is. (The corruption makes the joint by stretching a unit past its length and leaves
/// the supports and laying report stale: only the straight joints are looked at.)
#[test]
fn a_straight_joint_between_built_units_verifies_and_beside_a_planned_one_fails() {
    let plan: TaskSpec = serde_json::from_slice(&small_wall()).unwrap();
    let mut spec = plan.clone();
    assert!(asmrep::verify::corrupt::straight_joint(&mut spec, 0));
    let straight = |s: &TaskSpec| {
        let report = asmrep::verify::verify(s);
        report.failures.iter().filter(|f| f.code == Code::E0619).count()
    };
    // Courses 0 and 1, and 1 and 2.
    assert_eq!(straight(&spec), 2);
    let moved: Vec<usize> = (0..spec.units.len())
        .filter(|&i| spec.units[i] != plan.units[i])
        .collect();
    assert_eq!(moved.len(), 2, "the two units beside the joint");
    for u in &mut spec.units {
        u.status = Some(UnitStatus::Built);
    }
    assert_eq!(straight(&spec), 0);
    spec.units[moved[0]].status = None;
    assert_eq!(straight(&spec), 2);
    // Only the course above planned: its joints stand over the built straight joint.
    for u in &mut spec.units {
        u.status = (u.course < 2).then_some(UnitStatus::Built);
    }
    assert_eq!(straight(&spec), 1);
}
