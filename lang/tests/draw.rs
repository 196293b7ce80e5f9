//! Golden-file tests of the shop drawings: one folder per case under `tests/draw/`, whose
//! `case.json` names the rules (`.asm`, or AsmRep JSON) and the geometry (`ifc` or `elem`), both
//! workspace-relative, and the drawing's options: `difficulty`, and `hide` / `show` lists of
//! notes applied after it, as `asmc draw` applies them.
//!
//! Each case snapshots the SVG (`drawing.snap`), draws it twice to the same bytes, checks that
//! every fact stated in words is on the sheet and every fact left to the picture is not written
//! anywhere in it (`asmc draw`'s own tests rasterise sheets to PNG).

mod support;

use asmrep::asmrep::{Align, AsmRep, Bond};
use asmrep::draw::{self, Difficulty, DrawOptions, Note};
use asmrep::{elem, SourceFile};
use std::path::{Path, PathBuf};

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .canonicalize()
        .unwrap()
}

fn read_rules(path: &Path) -> (AsmRep, asmrep::asmrep::RuleSpans) {
    if path.extension().is_some_and(|e| e == "json") {
        let file = SourceFile::new(path.display().to_string(), std::fs::read_to_string(path).unwrap());
        return asmrep::compile::input::rules_from_json(&file).expect("valid AsmRep JSON");
    }
    let (_, analysis) = support::analyze_file(path);
    assert!(!analysis.has_errors(), "{:?}", analysis.diagnostics);
    (analysis.asmrep.expect("rules"), analysis.spans)
}

fn notes_of(case: &serde_json::Value, key: &str) -> Vec<Note> {
    case.get(key)
        .and_then(|v| v.as_array())
        .map(|a| a.iter().map(|n| n.as_str().unwrap().parse().unwrap()).collect())
        .unwrap_or_default()
}

fn run_case(dir: &Path) {
    let case: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(dir.join("case.json")).unwrap()).unwrap();
    let root = workspace();
    let (rules, spans) = read_rules(&root.join(case["rules"].as_str().unwrap()));
    let geometry = case.get("ifc").or_else(|| case.get("elem")).expect("ifc or elem");
    let loaded = support::load_model(
        &root.join(geometry.as_str().unwrap()),
        &elem::ExtractOptions::default(),
    );
    let wall = &loaded.elem.walls[0];
    let compiled = asmrep::compile::compile(&rules, &spans, wall);
    assert!(!compiled.has_errors(), "{:?}", compiled.diagnostics);
    let layout = compiled.layout.expect("a layout");

    let difficulty: Difficulty = case["difficulty"].as_str().unwrap().parse().unwrap();
    let mut options = DrawOptions::new(difficulty);
    for note in notes_of(&case, "hide") {
        options.notes = options.notes.without(note);
    }
    for note in notes_of(&case, "show") {
        options.notes = options.notes.with(note);
    }
    let svg = draw::drawing_svg(&rules, wall, &layout, &options);
    assert_eq!(
        draw::drawing_svg(&rules, wall, &layout, &options),
        svg,
        "drawing twice differs"
    );
    check_facts(&svg, &rules, wall, options.notes);
    insta::with_settings!({snapshot_path => dir, prepend_module_to_snapshot => false, omit_expression => true}, {
        insta::assert_snapshot!("drawing", svg);
    });
}

fn mm(v: f64) -> String {
    format!("{v} mm")
}

/// For each note: words that the sheet has exactly when the note is stated.
fn stated_words(note: Note, rules: &AsmRep) -> Vec<String> {
    let b = &rules.block;
    let l = &rules.layout;
    match note {
        Note::Unit => vec![format!("{} × {} × {} mm", b.length, b.width, b.height)],
        Note::Bond => vec![match rules.pattern.bond {
            Bond::Stack => "stack",
            Bond::Running => "running",
        }
        .into()],
        Note::Offset => vec!["offset".into()],
        Note::Joints => vec![
            format!("head joints {}", mm(rules.pattern.head_joint)),
            format!("bed joints {}", mm(rules.pattern.bed_joint)),
        ],
        Note::Layout => vec![
            "layout line:".into(),
            match l.align {
                Align::WallCenter => "centre of the wall",
                Align::OpeningCenter => "centre of opening",
                Align::FinishFace => "finish face",
            }
            .into(),
        ],
        Note::Anchor => vec!["anchor:".into(), "on LL".into()],
        Note::Edge => vec![
            format!("min. cut {}", mm(l.edge.min_cut)),
            format!(
                "joint tolerance {}–{}",
                l.edge.joint_range.min,
                mm(l.edge.joint_range.max)
            ),
        ],
    }
}

/// Words that would give a hidden fact away, whatever its value.
fn telltales(note: Note) -> &'static [&'static str] {
    match note {
        Note::Unit => &[" × "],
        Note::Bond => &["running", "stack", "bond"],
        Note::Offset => &["offset"],
        Note::Joints => &["head joints", "bed joints"],
        Note::Layout => &["layout line:", "centre of", "finish face", "set out"],
        Note::Anchor => &["anchor:", "unit centre", "unit edge", "joint centre"],
        Note::Edge => &["min. cut", "tolerance", "remainders"],
    }
}

fn check_facts(svg: &str, rules: &AsmRep, wall: &asmrep::ElemRep, stated: draw::Notes) {
    let text = svg.to_lowercase();
    for note in Note::ALL {
        if stated.contains(note) {
            for words in stated_words(note, rules) {
                assert!(
                    text.contains(&words.to_lowercase()),
                    "{note:?} is stated: {words:?} missing"
                );
            }
        } else {
            for words in telltales(note) {
                assert!(
                    !text.contains(words),
                    "{note:?} is hidden, yet {words:?} is written"
                );
            }
        }
    }
    // What the picture always carries.
    let p = &rules.pattern;
    for words in [
        format!("head joint {}", mm(p.head_joint)),
        format!("bed joint {}", mm(p.bed_joint)),
        ">LL</text>".into(),
        format!(">{}</text>", rules.block.width),
        format!(">{}</text>", wall.wall.length),
    ] {
        assert!(svg.contains(&words), "the picture lacks {words:?}");
    }
    assert!(svg.contains(r#"class="anchor-mark""#));
    for o in &wall.openings {
        assert!(
            svg.contains(o.name.as_deref().unwrap_or(&o.id)),
            "opening {} is labelled",
            o.id
        );
    }
    assert_eq!(
        svg.contains(r#"class="reference-structure""#),
        wall.reference.is_some()
    );
    assert_eq!(svg.contains(r#"class="openings""#), !wall.openings.is_empty());
}

include!(concat!(env!("OUT_DIR"), "/cases_draw.rs"));
