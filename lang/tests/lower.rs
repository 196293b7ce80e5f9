//! The meaning of rule files: defaults, exact units, presets and overrides, imports, the
//! rule spans and the resolved names the language server will use.

use asmrep::asmrep::RulePath;
use asmrep::check::{analyze, Analysis, MemoryLoader, StdlibOnly};
use asmrep::{Code, SourceFile};

fn check(text: &str) -> Analysis {
    analyze(&SourceFile::new("rules.asm", text), &StdlibOnly)
}

fn codes(analysis: &Analysis) -> Vec<Code> {
    analysis.diagnostics.iter().map(|d| d.code).collect()
}

const LAYOUT: &str = "layout {\n    align  = wall_center\n    anchor = unit_center\n}\n";

#[test]
fn inches_are_converted_exactly() {
    let text = format!("asmrep 1\nuse std::formats::US_modular\nblock {{\n    unit = US_modular\n}}\npattern {{\n    bond = running\n    head_joint = 3/8 in\n}}\n{LAYOUT}");
    let rep = check(&text).asmrep.unwrap();
    assert_eq!(
        (rep.block.length, rep.block.width, rep.block.height),
        (193.675, 92.075, 57.15)
    );
    assert_eq!(rep.pattern.head_joint, 9.525);
    assert_eq!(rep.block.format.as_deref(), Some("US_modular"));
    // Defaults follow the written head joint: 9.525 - 2 .. 9.525 + 4, a quarter unit cut.
    assert_eq!(
        (rep.layout.edge.joint_range.min, rep.layout.edge.joint_range.max),
        (7.525, 13.525)
    );
    assert_eq!(rep.layout.edge.min_cut, 48.41875);
}

#[test]
fn presets_with_overrides() {
    let text = format!("asmrep 1\nblock = std::formats::DF with {{ material = \"clinker\" }}\npattern = std::bonds::third_running with {{ head_joint = 12 mm }}\n{LAYOUT}");
    let rep = check(&text).asmrep.unwrap();
    assert_eq!(rep.block.format.as_deref(), Some("DF"));
    assert_eq!(rep.block.material.as_deref(), Some("clinker"));
    assert_eq!(rep.block.height, 52.0);
    assert_eq!(rep.pattern.offset, 1.0 / 3.0);
    assert_eq!(rep.pattern.head_joint, 12.0);
    assert_eq!(
        (rep.layout.edge.joint_range.min, rep.layout.edge.joint_range.max),
        (10.0, 16.0)
    );
}

#[test]
fn a_named_block_with_its_own_size_is_its_own_format() {
    let text = format!(
        "asmrep 1\nuse std::formats::NF\nblock custom = NF with {{ size = 250 mm x 120 mm x 65 mm }}\npattern half {{\n    bond = running\n}}\nblock = custom\npattern = half\n{LAYOUT}"
    );
    let analysis = check(&text);
    assert_eq!(codes(&analysis), Vec::<Code>::new());
    let rep = analysis.asmrep.unwrap();
    assert_eq!(rep.block.format.as_deref(), Some("custom"));
    assert_eq!(rep.block.length, 250.0);
    assert_eq!(rep.pattern.offset, 0.5);
    let names: Vec<&str> = analysis
        .symbols
        .definitions
        .iter()
        .map(|d| d.name.as_str())
        .collect();
    assert_eq!(names, ["custom", "half"]);
    let nf = analysis
        .symbols
        .references
        .iter()
        .find(|r| r.name == "NF")
        .unwrap();
    assert_eq!(nf.file, "std::formats");
}

#[test]
fn defaults_are_explicit_and_absorb_is_capped_by_the_joint_range() {
    let text = "asmrep 1\nblock {\n    size = 240 mm x 115 mm x 71 mm\n}\npattern {\n    bond = running\n}\nlayout {\n    align = finish_face\n    anchor = unit_edge\n    edge {\n        joint_range = 9 mm .. 11 mm\n    }\n}\n";
    let rep = check(text).asmrep.unwrap();
    assert_eq!(rep.layout.mode, asmrep::asmrep::Mode::Linear);
    assert_eq!(rep.layout.shift, 0.0);
    assert_eq!(rep.pattern.bed_joint, 12.0);
    // Two joints may each widen by 1 mm: 2 mm, not the usual 5 mm.
    assert_eq!(rep.layout.edge.absorb, 2.0);
}

#[test]
fn rule_spans_point_at_the_rule_or_its_section() {
    let text = include_str!("../../examples/design_sketch.asm");
    let analysis = check(text);
    let at = |path: RulePath| {
        let span = analysis.spans.get(path).unwrap();
        &text[span.start..span.end]
    };
    assert_eq!(at(RulePath::LayoutAlign), "align  = opening_center");
    assert_eq!(at(RulePath::PatternHeadJoint), "head_joint = 10 mm");
    assert_eq!(at(RulePath::LayoutEdgeJointRange), "joint_range = 8 mm .. 14 mm");
    assert_eq!(at(RulePath::BlockLength), "unit     = NF");
    // Implied by a default: the enclosing section.
    assert!(at(RulePath::LayoutMode).starts_with("layout {"));
}

#[test]
fn imports_are_relative_and_shared_files_load_once() {
    let mut loader = MemoryLoader::default();
    loader.files.insert(
        "site/common/bonds.asm".into(),
        "asmrep 1\nuse \"joints.asm\"\npattern site_bond = wide with { offset = 1/4 }\n".into(),
    );
    loader.files.insert(
        "site/common/joints.asm".into(),
        "asmrep 1\npattern wide {\n    bond = running\n    head_joint = 12 mm\n}\n".into(),
    );
    loader.files.insert(
        "site/common/blocks.asm".into(),
        "asmrep 1\nuse \"joints.asm\"\nblock site_unit = std::formats::NF\n".into(),
    );
    let text = format!("asmrep 1\nuse \"common/bonds.asm\"\nuse \"common/blocks.asm\"\nblock = site_unit\npattern = site_bond\n{LAYOUT}");
    let analysis = analyze(&SourceFile::new("site/wall.asm", text), &loader);
    // `blocks.asm` imports `joints.asm` without using it: that is its own warning, not ours.
    assert_eq!(codes(&analysis), Vec::<Code>::new());
    let rep = analysis.asmrep.unwrap();
    assert_eq!((rep.pattern.offset, rep.pattern.head_joint), (0.25, 12.0));
}

#[test]
fn import_cycles_are_reported_not_followed() {
    let mut loader = MemoryLoader::default();
    loader.files.insert(
        "a.asm".into(),
        "asmrep 1\nuse \"b.asm\"\npattern a_bond {\n    bond = stack\n}\n".into(),
    );
    loader.files.insert(
        "b.asm".into(),
        "asmrep 1\nuse \"a.asm\"\npattern b_bond {\n    bond = stack\n}\n".into(),
    );
    let text = loader.files["a.asm"].clone();
    let analysis = analyze(&SourceFile::new("a.asm", text), &loader);
    assert_eq!(codes(&analysis), [Code::E0107]);
    assert!(
        analysis.diagnostics[0].message.contains("a.asm → b.asm → a.asm"),
        "{}",
        analysis.diagnostics[0].message
    );
}

#[test]
fn every_problem_is_reported_in_one_run() {
    let text = "asmrep 1\nblock {\n    size = 240 x 115 mm x 71 mm\n    colour = \"red\"\n}\npattern {\n    bond = stack\n    offset = 1/2\n    head_joint = 16 mm\n}\nlayout {\n    align = wall_centre\n    anchor = unit_center\n    edge {\n        min_cut = 300 mm\n    }\n}\n";
    let analysis = check(text);
    assert_eq!(
        codes(&analysis),
        [Code::E0201, Code::E0102, Code::E0305, Code::E0103]
    );
    assert!(analysis.asmrep.is_none());
}

#[test]
fn a_library_checks_clean_without_rules() {
    let analysis = check("asmrep 1\npattern mine {\n    bond = running\n}\n");
    assert_eq!(codes(&analysis), Vec::<Code>::new());
    assert!(analysis.asmrep.is_none());
}

#[test]
fn files_on_stdin_cannot_import_files() {
    let analysis = check(&format!(
        "asmrep 1\nuse \"other.asm\"\nblock = std::formats::NF\npattern = std::bonds::stack\n{LAYOUT}"
    ));
    assert_eq!(codes(&analysis), [Code::E0106]);
}

#[test]
fn no_fix_edits_the_name_a_contradiction_came_through() {
    // The offset 1/2 comes from the stdlib preset: the error points at the preset's name, and
    // offers no edit there (replacing `std::bonds::running` with `0` would be nonsense).
    let analysis = check(&format!(
        "asmrep 1\nblock = std::formats::NF\npattern = std::bonds::running with {{ bond = stack }}\n{LAYOUT}"
    ));
    assert_eq!(codes(&analysis), [Code::E0305]);
    assert!(analysis.diagnostics[0].fixes.is_empty());
}

#[test]
fn every_rule_written_out_lowers_as_written() {
    let text = include_str!("../../tests/grammar/valid/every_rule.asm");
    let analysis = check(text);
    assert_eq!(codes(&analysis), Vec::<Code>::new());
    let rep = analysis.asmrep.unwrap();
    assert_eq!(rep.pattern.overlap, 45.0);
    assert_eq!(rep.layout.edge.narrow_pier, asmrep::asmrep::NarrowPier::Leave);
    let gauge = &rep.layout.gauge;
    assert_eq!(
        (gauge.bed_joint_range.min, gauge.bed_joint_range.max),
        (10.0, 15.0)
    );
    assert_eq!(gauge.levelling, asmrep::asmrep::Levelling::Top);
    assert_eq!((gauge.levelling_min, gauge.tolerance), (30.0, 2.0));
    assert_eq!(gauge.top, asmrep::asmrep::Top::Open);
    assert_eq!(gauge.rake, asmrep::asmrep::Rake::Leave);
    assert_eq!(rep.layout.junction, asmrep::asmrep::JunctionRule::Butt);
    assert_eq!(
        (
            rep.lintel.courses,
            rep.lintel.bearing,
            rep.lintel.material.as_deref()
        ),
        (2, 125.0, Some("precast concrete"))
    );
    assert_eq!(
        rep.sequence,
        asmrep::asmrep::Sequence {
            strategy: asmrep::asmrep::Strategy::ReachWindows,
            reach: 1500.0,
            lead: 4
        }
    );
    let at = |path: RulePath| {
        let span = analysis.spans.get(path).unwrap();
        &text[span.start..span.end]
    };
    assert_eq!(at(RulePath::LayoutGaugeTop), "top             = open");
    assert_eq!(at(RulePath::LintelCourses), "courses  = 2");
    assert_eq!(at(RulePath::SequenceReach), "reach    = 1.5 m");
    assert_eq!(at(RulePath::PatternOverlap), "overlap    = 45 mm");
}

#[test]
fn the_new_rules_default_from_the_unit_and_the_joints() {
    // NF (71 mm high), bed joint 12 mm, no gauge and no lintel written.
    let text = format!("asmrep 1\nblock = std::formats::NF\npattern {{\n    bond = running\n}}\n{LAYOUT}");
    let rep = check(&text).asmrep.unwrap();
    // EN 1996-1-1: max(0.4 · 71 mm, 40 mm).
    assert_eq!(rep.pattern.overlap, 40.0);
    let gauge = &rep.layout.gauge;
    assert_eq!(
        (gauge.bed_joint_range.min, gauge.bed_joint_range.max),
        (10.0, 16.0)
    );
    assert_eq!(gauge.levelling_min, 71.0 / 3.0);
    assert_eq!(gauge.tolerance, 3.0);
    assert_eq!(rep.layout.edge.narrow_pier, asmrep::asmrep::NarrowPier::Fill);
    assert_eq!(
        (rep.lintel.courses, rep.lintel.bearing, rep.lintel.material),
        (1, 100.0, None)
    );
    assert_eq!(rep.sequence, asmrep::asmrep::Sequence::default());
    // A tall block: 0.4 · 249 mm is more than 40 mm; a bed joint of 1 mm keeps its range at 0.
    let text = format!("asmrep 1\nblock {{\n    size = 248 mm x 300 mm x 249 mm\n}}\npattern {{\n    bond = running\n    bed_joint = 1 mm\n}}\n{LAYOUT}");
    let rep = check(&text).asmrep.unwrap();
    assert_eq!(rep.pattern.overlap, 99.6);
    let range = rep.layout.gauge.bed_joint_range;
    assert_eq!((range.min, range.max), (0.0, 5.0));
    assert_eq!(rep.layout.gauge.levelling_min, 83.0);
}

fn rules_with_pattern(pattern: &str) -> Analysis {
    check(&format!(
        "asmrep 1\nuse std::formats::NF\nblock {{\n    unit = NF\n}}\n{pattern}\n{LAYOUT}"
    ))
}

/// A bond with headers named in `bond` has the courses of its stdlib definition: the courses
/// are data in `stdlib/bonds.asm`, not in the checker.
#[test]
fn a_named_bond_with_headers_lowers_to_the_courses_of_its_stdlib_definition() {
    use asmrep::asmrep::Bond;
    let coursed = asmrep::check::schema::BOND.values.iter().filter(|v| {
        serde_json::from_value::<Bond>(v.name.into())
            .is_ok_and(|b| !b.is_stretcher_only() && b != Bond::Custom)
    });
    let mut names = Vec::new();
    for bond in coursed {
        let by_value = rules_with_pattern(&format!("pattern {{\n    bond = {}\n}}", bond.name));
        let by_definition = rules_with_pattern(&format!("pattern = std::bonds::{}", bond.name));
        assert_eq!(codes(&by_value), [], "{}", bond.name);
        let (by_value, by_definition) = (by_value.asmrep.unwrap(), by_definition.asmrep.unwrap());
        assert!(!by_value.pattern.courses.is_empty(), "{}", bond.name);
        assert_eq!(by_value.pattern, by_definition.pattern, "{}", bond.name);
        assert_eq!(by_value.pattern.collar_joint, Some(by_value.pattern.head_joint));
        assert_eq!(by_value.pattern.offset, 0.0);
        names.push(bond.name);
    }
    assert_eq!(names, ["header", "english", "english_cross", "dutch", "flemish"]);
}

#[test]
fn an_offset_does_not_apply_to_a_bond_with_courses() {
    let analysis = rules_with_pattern("pattern {\n    bond   = english\n    offset = 1/2\n}");
    assert_eq!(codes(&analysis), [Code::W0303]);
    assert_eq!(analysis.asmrep.unwrap().pattern.offset, 0.0);
    let running = rules_with_pattern("pattern {\n    bond = running\n}")
        .asmrep
        .unwrap();
    assert_eq!(
        (running.pattern.courses.len(), running.pattern.collar_joint),
        (0, None)
    );
}
