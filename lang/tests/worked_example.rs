//! The design's worked example (design.md, "The IR compiler"), which is normative: one wall of
//! L = 1000 mm (or 1040), NF units (l_u = 240, j_h = 10), s_min = 60, ε_adj = 5, J_range 8..14.

use asmrep::asmrep::{Align, Anchor, AsmRep, Mode, RuleSpans};
use asmrep::compile::{compile, UnitKind, WallLayout};
use asmrep::elem::{ElemRep, Reference, Wall};

fn rules(align: Align, anchor: Anchor, mode: Mode, shift: f64) -> AsmRep {
    let mut rules: AsmRep = serde_json::from_str(
        r#"{"format": "asmrep/1", "length_unit": "mm",
            "block": {"format": "NF", "length": 240, "width": 115, "height": 71, "material": null},
            "pattern": {"bond": "running", "offset": 0.5, "head_joint": 10, "bed_joint": 12, "overlap": 40},
            "layout": {"align": "wall_center", "opening": null, "anchor": "unit_center", "mode": "grid",
                       "shift": 0, "edge": {"min_cut": 60, "joint_range": {"min": 8, "max": 14}, "absorb": 5, "narrow_pier": "fill"},
                       "gauge": {"bed_joint_range": {"min": 10, "max": 16}, "levelling": "base",
                                 "levelling_min": 23.666666666666668, "tolerance": 3, "top": "closed"}},
            "lintel": {"courses": 1, "bearing": 100, "material": null}}"#,
    )
    .unwrap();
    rules.layout.align = align;
    rules.layout.anchor = anchor;
    rules.layout.mode = mode;
    rules.layout.shift = shift;
    rules
}

/// A wall of two courses, with a column face at x = 0.
fn wall(length: f64) -> ElemRep {
    ElemRep {
        wall: Wall {
            id: "W".into(),
            name: None,
            ifc_class: "IfcWall".into(),
            storey: None,
            origin: [0.0; 3],
            x_axis: [1.0, 0.0, 0.0],
            y_axis: [0.0, 1.0, 0.0],
            z_axis: [0.0, 0.0, 1.0],
            length,
            height: 154.0,
            thickness: 115.0,
        },
        openings: vec![],
        reference: Some(Reference {
            id: "C".into(),
            ifc_class: "IfcColumn".into(),
            centroid: [-150.0, 57.5, 77.0],
            axis: [0.0, 0.0, 1.0],
            offset: 0.0,
            face_x: 0.0,
        }),
        clips: Vec::new(),
    }
}

fn layout(rules: &AsmRep, length: f64) -> WallLayout {
    let compiled = compile(rules, &RuleSpans::default(), &wall(length));
    assert!(!compiled.has_errors(), "{:?}", compiled.diagnostics);
    compiled.layout.unwrap()
}

/// The units of `course` as [start, end] in mm, rounded to µm.
fn course(layout: &WallLayout, course: usize) -> Vec<[f64; 2]> {
    let range = &layout.courses[course].units;
    layout.units[range.start as usize..range.end as usize]
        .iter()
        .map(|u| u.x.map(|v| (v * 1000.0).round() / 1000.0))
        .collect()
}

fn joints(units: &[[f64; 2]]) -> Vec<f64> {
    units.windows(2).map(|w| w[1][0] - w[0][1]).collect()
}

#[test]
fn wall_center_unit_center_course_0_centres_a_unit_on_500_and_cuts_120_at_both_ends() {
    let layout = layout(
        &rules(Align::WallCenter, Anchor::UnitCenter, Mode::Grid, 0.0),
        1000.0,
    );
    assert_eq!(layout.layout_line_x, 500.0);
    assert_eq!(
        course(&layout, 0),
        vec![
            [0.0, 120.0],
            [130.0, 370.0],
            [380.0, 620.0],
            [630.0, 870.0],
            [880.0, 1000.0]
        ]
    );
    let kinds: Vec<UnitKind> = layout.units[0..5].iter().map(|u| u.kind).collect();
    use UnitKind::{Cut, Whole};
    assert_eq!(kinds, vec![Cut, Whole, Whole, Whole, Cut]);
}

#[test]
fn wall_center_unit_center_course_1_is_shifted_125_and_absorbs_5_mm_at_each_end() {
    let layout = layout(
        &rules(Align::WallCenter, Anchor::UnitCenter, Mode::Grid, 0.0),
        1000.0,
    );
    let units = course(&layout, 1);
    // Nominally [5, 245], [255, 495], [505, 745], [755, 995]: ρ = 5 at each end. The design's
    // "two joints nearest each end, 2.5 mm each" would widen the shared middle joint to 15 mm,
    // outside J_range 8..14; the compiler spreads the 10 mm over the three joints instead.
    assert_eq!(
        (units[0][0], units[3][1]),
        (0.0, 1000.0),
        "flush with both wall ends"
    );
    assert_eq!(units.len(), 4);
    for joint in joints(&units) {
        assert!((joint - 40.0 / 3.0).abs() < 0.001 && joint <= 14.0, "{units:?}");
    }
    let range = &layout.courses[1].units;
    assert!(layout.units[range.start as usize..range.end as usize]
        .iter()
        .all(|u| u.kind == UnitKind::Whole));
}

#[test]
fn wall_center_joint_center_course_0_puts_a_joint_centre_on_500() {
    let layout = layout(
        &rules(Align::WallCenter, Anchor::JointCenter, Mode::Grid, 0.0),
        1000.0,
    );
    let units = course(&layout, 0);
    assert_eq!((units[0][0], units[3][1]), (0.0, 1000.0));
    // [255, 495] [505, 745] around the line; the 5 mm at each end absorbed as above.
    let middle = units.iter().position(|u| u[0] > 500.0).unwrap();
    let joint_centre = (units[middle - 1][1] + units[middle][0]) / 2.0;
    assert_eq!(joint_centre, 500.0);
}

#[test]
fn finish_face_unit_edge_shift_10_starts_at_10_and_fills_1000_exactly() {
    let layout = layout(
        &rules(Align::FinishFace, Anchor::UnitEdge, Mode::Linear, 10.0),
        1000.0,
    );
    assert_eq!(layout.layout_line_x, 10.0);
    assert_eq!(
        course(&layout, 0),
        vec![[10.0, 250.0], [260.0, 500.0], [510.0, 750.0], [760.0, 1000.0]]
    );
    let gap = layout.gaps.iter().find(|g| g.course == 0).unwrap();
    assert_eq!(
        (gap.x_min, gap.x_max),
        (0.0, 10.0),
        "the shift stays empty, declared"
    );
}

#[test]
fn finish_face_on_1040_redivides_the_last_unit_and_the_40_mm_so_that_course_1_keeps_its_pattern() {
    let layout = layout(
        &rules(Align::FinishFace, Anchor::UnitEdge, Mode::Linear, 10.0),
        1040.0,
    );
    // The design re-divides the last unit and the 40 mm into two of 135 (a joint at 900). The
    // end is planned with course 1 above, whose pattern has a joint at 880, 20 mm from 900: so
    // course 0 ends in a 155 and a half bat of 115 instead (a joint at 920, 40 mm clear), and
    // course 1 keeps its pattern up to the end.
    assert_eq!(
        course(&layout, 0),
        vec![
            [10.0, 250.0],
            [260.0, 500.0],
            [510.0, 750.0],
            [760.0, 915.0],
            [925.0, 1040.0]
        ]
    );
    assert_eq!(
        course(&layout, 1),
        vec![
            [10.0, 125.0],
            [135.0, 375.0],
            [385.0, 625.0],
            [635.0, 875.0],
            [885.0, 1040.0]
        ]
    );
}
