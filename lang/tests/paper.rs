//! The paper's observations (§4.2.2, Figure 3) asserted on its four configurations, compiled
//! against the one ElemRep of its model (the golden cases `tests/compile/paper_*`).

use asmrep::asmrep::{AsmRep, RuleSpans};
use asmrep::compile::grid::GaugeRules;
use asmrep::compile::{compile, input, CourseKind, UnitKind, WallLayout};
use asmrep::{ElemRep, SourceFile};
use std::path::PathBuf;

const CASES: [&str; 4] = [
    "paper_a_stack_wall_center",
    "paper_b_running_wall_center",
    "paper_c_running_opening_center",
    "paper_d_running_finish_face",
];

fn case_dir(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../tests/compile")
        .join(name)
}

fn inputs(name: &str) -> (AsmRep, ElemRep) {
    let dir = case_dir(name);
    let text = std::fs::read_to_string(dir.join("rules.json")).unwrap();
    let (rules, _) = input::rules_from_json(&SourceFile::new("rules.json", text)).unwrap();
    let model = std::fs::read_to_string(dir.join("elem.json")).unwrap();
    (rules, asmrep::elem::from_json(&model).unwrap().walls.remove(0))
}

fn lay(rules: &AsmRep, elem: &ElemRep) -> WallLayout {
    let compiled = compile(rules, &RuleSpans::default(), elem);
    assert!(!compiled.has_errors(), "{:?}", compiled.diagnostics);
    compiled.layout.unwrap()
}

fn layout(name: &str) -> WallLayout {
    let (rules, elem) = inputs(name);
    lay(&rules, &elem)
}

/// The x-extents of a course's units, in µm.
fn course(layout: &WallLayout, c: usize) -> Vec<(i64, i64)> {
    let r = &layout.courses[c].units;
    layout.units[r.start as usize..r.end as usize]
        .iter()
        .map(|u| ((u.x[0] * 1000.0).round() as i64, (u.x[1] * 1000.0).round() as i64))
        .collect()
}

/// The gauge rod's tolerance in case `name`'s rules: an opening edge that close to a course
/// line cuts nothing.
fn tolerance(name: &str) -> f64 {
    GaugeRules::new(&inputs(name).0).tolerance
}

/// Courses that no opening cuts.
/// The courses neither an opening nor a lintel interrupts.
fn uncut_courses(layout: &WallLayout, tolerance: f64) -> Vec<usize> {
    let lintel_in = |c: usize| {
        layout.units.iter().any(|u| {
            u.kind == UnitKind::Lintel
                && u.z[0] <= layout.courses[c].z_min + 1e-6
                && u.z[1] >= layout.courses[c].z_max - 1e-6
        })
    };
    (0..layout.courses.len())
        .filter(|&c| {
            let band = &layout.courses[c];
            !lintel_in(c)
                && !layout
                    .openings
                    .iter()
                    .any(|o| o.meets_band(band.z_min, band.z_max, tolerance))
        })
        .collect()
}

fn cut_lengths(layout: &WallLayout) -> Vec<i64> {
    let mut cuts: Vec<i64> = layout
        .units
        .iter()
        .filter(|u| u.kind == UnitKind::Cut)
        .map(|u| ((u.x[1] - u.x[0]) * 1000.0).round() as i64)
        .collect();
    cuts.sort_unstable();
    cuts
}

/// The laying order as x-extents, so that layouts with different ids compare.
fn order(layout: &WallLayout) -> Vec<(u32, i64, i64)> {
    layout
        .sequence
        .iter()
        .map(|&i| {
            let u = &layout.units[i as usize];
            (
                u.course,
                (u.x[0] * 1000.0).round() as i64,
                (u.x[1] * 1000.0).round() as i64,
            )
        })
        .collect()
}

#[test]
fn the_four_configurations_share_one_identical_elemrep() {
    let first = std::fs::read(case_dir(CASES[0]).join("elem.json")).unwrap();
    for name in &CASES[1..] {
        assert_eq!(
            std::fs::read(case_dir(name).join("elem.json")).unwrap(),
            first,
            "{name}"
        );
    }
}

#[test]
fn stack_bond_keeps_the_same_phase_in_every_course() {
    let a = layout(CASES[0]);
    let uncut = uncut_courses(&a, tolerance(CASES[0]));
    assert!(uncut.len() > 10);
    for &c in &uncut {
        assert_eq!(course(&a, c), course(&a, 0), "course {c}");
    }
    // Courses cut by the opening keep the phase too: every unit boundary away from the jambs
    // is one of course 0's.
    let edges: Vec<i64> = course(&a, 0).iter().flat_map(|&(x0, x1)| [x0, x1]).collect();
    let jambs: Vec<i64> = a
        .openings
        .iter()
        .flat_map(|o| [(o.x_min * 1000.0) as i64, (o.x_max * 1000.0) as i64])
        .collect();
    for c in 0..a.courses.len() {
        for (x0, x1) in course(&a, c) {
            for x in [x0, x1] {
                assert!(edges.contains(&x) || jambs.contains(&x), "course {c} edge {x}");
            }
        }
    }
}

#[test]
fn running_bond_alternates_by_half_a_unit() {
    let b = layout(CASES[1]);
    let uncut = uncut_courses(&b, tolerance(CASES[1]));
    for &c in &uncut {
        let same_parity = if c % 2 == 0 { 0 } else { 1 };
        assert_eq!(course(&b, c), course(&b, same_parity), "course {c}");
    }
    assert_ne!(course(&b, 0), course(&b, 1));
    // Whole units of consecutive courses are offset by half a module (125 mm) modulo a module.
    let phase = |c: usize| {
        let units = course(&b, c);
        let middle = units[units.len() / 2];
        middle.0.rem_euclid(250_000)
    };
    assert_eq!((phase(1) - phase(0)).rem_euclid(250_000), 125_000);
}

#[test]
fn bond_type_changes_the_decomposition_between_a_and_b() {
    let (a, b) = (layout(CASES[0]), layout(CASES[1]));
    assert_ne!(cut_lengths(&a), cut_lengths(&b));
    assert_ne!(a.units.len(), b.units.len());
    // Stack bond meets the jambs in the same phase in every course: one pattern of cuts.
    // Running bond alternates: two patterns. Neither leaves a void beside the jambs.
    let tol = tolerance(CASES[0]);
    assert_eq!(tol, tolerance(CASES[1]));
    // The courses beside the window (the lintel's course is the same in both bonds).
    let cut_courses = |l: &WallLayout| -> Vec<usize> {
        (0..l.courses.len())
            .filter(|&c| {
                let band = &l.courses[c];
                l.openings
                    .iter()
                    .any(|o| o.meets_band(band.z_min, band.z_max, tol))
            })
            .collect()
    };
    let patterns = |l: &WallLayout| {
        let mut p: Vec<Vec<(i64, i64)>> = cut_courses(l).into_iter().map(|c| course(l, c)).collect();
        p.sort();
        p.dedup();
        p.len()
    };
    assert_eq!(patterns(&a), 1);
    assert_eq!(patterns(&b), 2);
    assert!(a.gaps.is_empty());
    assert!(b.gaps.is_empty());
}

#[test]
fn layout_line_changes_cut_sizes_and_sequence_between_b_c_and_d() {
    let layouts: Vec<WallLayout> = CASES[1..].iter().map(|n| layout(n)).collect();
    for i in 0..3 {
        for j in i + 1..3 {
            assert_ne!(
                cut_lengths(&layouts[i]),
                cut_lengths(&layouts[j]),
                "{} vs {}",
                CASES[i + 1],
                CASES[j + 1]
            );
            assert_ne!(
                order(&layouts[i]),
                order(&layouts[j]),
                "{} vs {}",
                CASES[i + 1],
                CASES[j + 1]
            );
        }
    }
}

#[test]
fn opening_center_layout_is_symmetric_about_the_openings_centre_line() {
    let c = layout(CASES[2]);
    let line = c.layout_line_x;
    assert_eq!(line, 2100.0, "the window spans 1500 .. 2700");
    let mirror = |(x0, x1): (i64, i64)| {
        let l = (line * 1000.0) as i64;
        (2 * l - x1, 2 * l - x0)
    };
    // Within 1500 mm of the line, away from the wall ends' treatment, every unit has its mirror
    // image in the same course: jamb cuts included.
    let reach = 1_500_000;
    for k in 0..c.courses.len() {
        let units = course(&c, k);
        let near: Vec<(i64, i64)> = units
            .iter()
            .copied()
            .filter(|&(x0, x1)| x0 >= (line * 1000.0) as i64 - reach && x1 <= (line * 1000.0) as i64 + reach)
            .collect();
        assert!(!near.is_empty());
        for u in near {
            assert!(
                units.contains(&mirror(u)),
                "course {k}: {u:?} has no mirror image {:?}",
                mirror(u)
            );
        }
    }
}

#[test]
fn finish_face_layout_starts_flush_with_a_whole_unit_at_the_face_in_every_course_without_offset() {
    let (mut rules, elem) = inputs(CASES[3]);
    let face = elem.reference.as_ref().unwrap().face_x;
    for shift in [rules.layout.shift, 0.0] {
        rules.layout.shift = shift;
        let d = lay(&rules, &elem);
        assert_eq!(
            d.layout_line_x,
            face - shift,
            "the shift moves the line into the wall"
        );
        for k in (0..d.courses.len()).filter(|k| k % 2 == 0) {
            let r = &d.courses[k].units;
            let last = &d.units[r.end as usize - 1];
            // A levelling course's units are cut to height, at full length.
            let kind = match d.courses[k].kind {
                CourseKind::Regular => UnitKind::Whole,
                CourseKind::Levelling => UnitKind::Cut,
            };
            assert_eq!(last.kind, kind, "course {k}");
            assert!((last.x[1] - last.x[0] - d.unit_length).abs() < 1e-6, "course {k}");
            assert!(
                (last.x[1] - (face - shift)).abs() < 1e-6,
                "course {k} ends at {}",
                last.x[1]
            );
        }
    }
}

#[test]
fn units_near_the_layout_line_come_first_in_each_course() {
    for name in CASES {
        let l = layout(name);
        let mut previous: Option<(u32, f64)> = None;
        for &i in &l.sequence {
            let u = &l.units[i as usize];
            let distance = ((u.x[0] + u.x[1]) / 2.0 - l.layout_line_x).abs();
            if let Some((course, last)) = previous {
                assert!(u.course >= course, "{name}: courses bottom to top");
                if u.course == course {
                    assert!(
                        distance + 1e-6 >= last,
                        "{name}: course {course} goes back towards the line"
                    );
                }
            }
            previous = Some((u.course, distance));
        }
    }
}
