//! Golden-file tests of the compiler: one folder per case under `tests/compile/`, holding the
//! rules (`rules.asm`, or `rules.json` in the AsmRep JSON form) and `elem.json` (ElemRep or
//! ElemFile JSON; its first wall is compiled).
//!
//! A case that compiles must pass the independent verifier (for now its bookkeeping checks
//! only: the compiler does not lay masonry yet), draw each unit once with its kind
//! in its elevation, and give the same bytes when compiled again. Its task spec (`spec.snap`)
//! and elevation drawing (`elevation.snap`, SVG) are snapshotted in full when both are small;
//! a larger wall (the paper's) is pinned by its summary and the SHA-256 of both outputs
//! (`summary.snap`), which a person can review. A case whose inputs have errors snapshots its
//! diagnostics (`diagnostics.snap`) instead.

mod support;

use asmrep::spec::TaskSpec;
use asmrep::SourceFile;
use std::path::Path;
use support::summary::{self, FULL_SNAPSHOT_MAX};
use support::{case_inputs, spec_bytes, spec_written};

/// Every unit is drawn once, titled with its id and kind (`<title>c0u1 cut 145 mm</title>`).
fn check_elevation(svg: &str, spec: &TaskSpec) {
    // The units' group; other titled marks (levelling courses) come after it.
    let units_group = svg
        .split(r#"<g id="units""#)
        .nth(1)
        .and_then(|rest| rest.split("</g>").next())
        .expect("the elevation has a units group");
    let mut drawn: Vec<String> = units_group
        .split("<title>")
        .skip(1) // the group's opening tag, then one per unit
        .map(|title| title.split(' ').take(2).collect::<Vec<_>>().join(" "))
        .collect();
    let mut units: Vec<String> = spec
        .units
        .iter()
        .map(|u| {
            format!(
                "{} {}",
                u.id,
                serde_json::to_value(u.kind).unwrap().as_str().unwrap()
            )
        })
        .collect();
    drawn.sort_unstable();
    units.sort_unstable();
    assert_eq!(drawn, units, "the elevation draws each unit once, with its kind");
}

fn run_case(dir: &Path) {
    let (rules_file, model) = case_inputs(dir);
    let name = rules_file.name.clone();
    let result = spec_bytes(&rules_file, &model);
    insta::with_settings!({snapshot_path => dir, prepend_module_to_snapshot => false, omit_expression => true}, {
        match &result {
            Ok(bytes) => {
                let text = String::from_utf8(bytes.clone()).expect("the spec is UTF-8");
                let parsed: TaskSpec = serde_json::from_str(&text).expect("the spec parses as a TaskSpec");
                assert_eq!(parsed.source.rules, name, "the spec names the rules file it came from");
                let report = asmrep::verify::verify(&parsed);
                assert!(report.failures.is_empty(), "verify fails: {:#?}", report.failures);
                assert_eq!(spec_bytes(&rules_file, &model).as_ref(), Ok(bytes), "compiling twice differs");
                let elevation = asmrep::render::elevation_svg(&parsed);
                check_elevation(&elevation, &parsed);
                if text.len().max(elevation.len()) <= FULL_SNAPSHOT_MAX {
                    insta::assert_snapshot!("spec", text);
                    insta::assert_snapshot!("elevation", elevation);
                } else {
                    let digests = summary::digests(&[("spec.json", bytes), ("elevation.svg", elevation.as_bytes())]);
                    insta::assert_snapshot!("summary", format!("{}{digests}", summary::summary(&parsed)));
                }
            }
            Err(diagnostics) => insta::assert_snapshot!("diagnostics", diagnostics),
        }
    });
}

include!(concat!(env!("OUT_DIR"), "/cases_compile.rs"));

/// The 100 m wall with 24 openings in the three orders (the `sequence_*_100_m_wall_with_openings`
/// cases): the robot's sweep travels less than twice the wall's length a course, and both the
/// mason's and the robot's orders travel a small part of what the paper's centre-out does.
#[test]
fn a_sweep_of_the_100_m_wall_travels_less_than_twice_its_length_a_course() {
    let laid = |strategy: &str| -> TaskSpec {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join(format!(
            "../tests/compile/sequence_{strategy}_100_m_wall_with_openings"
        ));
        let rules = SourceFile::new(
            "rules.asm",
            std::fs::read_to_string(dir.join("rules.asm")).unwrap(),
        );
        let bytes = spec_bytes(&rules, &std::fs::read(dir.join("elem.json")).unwrap()).unwrap();
        serde_json::from_slice(&bytes).unwrap()
    };
    let travel = |spec: &TaskSpec| {
        spec.laying
            .as_ref()
            .expect("a compiled spec reports its laying")
            .travel
    };
    let (centre_out, leads, sweep) = (laid("centre_out"), laid("leads_first"), laid("reach_windows"));
    let courses = sweep.courses.len() as f64;
    assert!(
        travel(&sweep) < 2.0 * sweep.wall.length * courses,
        "{} m over {courses} courses of a {} m wall",
        travel(&sweep),
        sweep.wall.length
    );
    for spec in [&leads, &sweep] {
        assert_eq!(spec.units, centre_out.units, "a strategy changes only the order");
        assert!(
            travel(spec) * 50.0 < travel(&centre_out),
            "{} m against {} m",
            travel(spec),
            travel(&centre_out)
        );
    }
}

/// A spec's pieces share nothing: written in reverse order, or each on a thread of its own, and
/// put together in order, they are the bytes `write` writes. On every compile golden, and on
/// two 100 m walls cut into many pieces of every part (unit records, sequence, precedence):
/// the shipped wall's, and a one-brick wall in Flemish bond of 24,000 units.
#[test]
fn a_spec_written_in_pieces_in_any_order_or_on_threads_is_the_same_bytes() {
    let cases = Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/compile");
    let read = |case: &str| case_inputs(&cases.join(case));
    let mut walls: Vec<(String, SourceFile, Vec<u8>)> = std::fs::read_dir(&cases)
        .unwrap()
        .map(|entry| entry.unwrap().file_name().into_string().unwrap())
        .filter(|case| !cases.join(case).join("diagnostics.snap").exists())
        .map(|case| {
            let (rules, model) = read(&case);
            (case, rules, model)
        })
        .collect();
    let (rules, model) = read("bond_flemish_one_brick_window_column");
    let mut elem: serde_json::Value = serde_json::from_slice(&model).unwrap();
    // The column's face stays at the wall's end.
    elem["wall"]["length"] = 99_990.0.into();
    elem["reference"]["face_x"] = 99_990.0.into();
    walls.push(("flemish_100_m".into(), rules, serde_json::to_vec(&elem).unwrap()));
    let mut most_pieces = 0;
    for (case, rules, model) in &walls {
        let Ok(whole) = spec_bytes(rules, model) else {
            continue;
        };
        let reversed = spec_written(rules, model, |spec| {
            let pieces = spec.pieces();
            most_pieces = most_pieces.max(pieces.count());
            let mut written: Vec<Vec<u8>> = vec![Vec::new(); pieces.count()];
            for (k, bytes) in written.iter_mut().enumerate().rev() {
                pieces.write(k, bytes).unwrap();
            }
            written.concat()
        });
        let threaded = spec_written(rules, model, |spec| {
            let pieces = spec.pieces();
            let mut written: Vec<Vec<u8>> = vec![Vec::new(); pieces.count()];
            std::thread::scope(|s| {
                for (k, bytes) in written.iter_mut().enumerate() {
                    let pieces = &pieces;
                    s.spawn(move || pieces.write(k, bytes).unwrap());
                }
            });
            written.concat()
        });
        for (how, bytes) in [("reversed", reversed), ("on threads", threaded)] {
            assert!(
                bytes == Ok(whole.clone()),
                "{case}: written {how}, not the same bytes"
            );
        }
    }
    // Unit records in pieces of up to 256 units (or a course), the sequence's of 6,553 ids, the
    // precedence graph's of 2,048 units: the Flemish wall has some 60 pieces.
    assert!(most_pieces > 40, "{most_pieces} pieces at most");
}
