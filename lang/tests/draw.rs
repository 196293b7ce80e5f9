//! Golden-file tests of the shop drawings: one folder per case under `tests/draw/`, whose
//! `case.json` names the rules (`.asm`, or AsmRep JSON) and the geometry (`ifc` or `elem`), both
//! workspace-relative, and the drawing's options: `difficulty`, and `hide` / `show` lists of
//! notes applied after it, as `asmc draw` applies them; `look` (a list of `scanned`, `hand`,
//! `clipped`) and its `seed` (default 0). `"lintels_by_hand": true` lays a lintel
//! over each opening into the compiled wall, as the compiler will, so that lintels can be drawn
//! before it lays them.
//!
//! Each case snapshots the SVG (`drawing.snap`; past the snapshot limit, its summary and SHA-256),
//! draws it twice to the same bytes, checks that
//! every fact stated in words is on the sheet and every fact left to the picture is not written
//! anywhere in it (`asmc draw`'s own tests rasterise sheets to PNG).

mod support;

use asmrep::asmrep::{Align, AsmRep, Bond};
use asmrep::compile::{Unit, UnitKind, WallLayout};
use asmrep::draw::{self, Degradation, Difficulty, DrawOptions, Look, Note};
use asmrep::{elem, SourceFile};
use std::path::{Path, PathBuf};
use support::summary::FULL_SNAPSHOT_MAX;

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
    let mut layout = compiled.layout.expect("a layout");
    if case.get("lintels_by_hand").and_then(|v| v.as_bool()) == Some(true) {
        lay_lintels_by_hand(&mut layout, &rules);
    }

    let difficulty: Difficulty = case["difficulty"].as_str().unwrap().parse().unwrap();
    let mut options = DrawOptions::new(difficulty);
    for note in notes_of(&case, "hide") {
        options.notes = options.notes.without(note);
    }
    for note in notes_of(&case, "show") {
        options.notes = options.notes.with(note);
    }
    let looks: Vec<Degradation> = case
        .get("look")
        .and_then(|v| v.as_array())
        .map(|a| a.iter().map(|n| n.as_str().unwrap().parse().unwrap()).collect())
        .unwrap_or_default();
    let seed = case.get("seed").and_then(|v| v.as_u64()).unwrap_or(0);
    options.look = Look::new(looks, seed);
    let svg = draw::drawing_svg(&rules, wall, &layout, &options);
    assert_eq!(
        draw::drawing_svg(&rules, wall, &layout, &options),
        svg,
        "drawing twice differs"
    );
    check_facts(&svg, &rules, wall, options.notes);
    insta::with_settings!({snapshot_path => dir, prepend_module_to_snapshot => false, omit_expression => true}, {
        insta::assert_snapshot!("drawing", snapshot_of(&svg));
    });
}

/// The SVG itself, or past [`FULL_SNAPSHOT_MAX`] (a hand-drawn sheet: every line a curve) its
/// size, its elements counted, the lines the look adds, and its SHA-256.
fn snapshot_of(svg: &str) -> String {
    if svg.len() <= FULL_SNAPSHOT_MAX {
        return svg.to_string();
    }
    let mut out = format!("{} bytes\n", svg.len());
    for tag in ["g", "path", "line", "rect", "circle", "polygon", "text"] {
        out.push_str(&format!(
            "<{tag}>: {}\n",
            svg.matches(&format!("<{tag} ")).count()
        ));
    }
    let look_lines = svg.lines().filter(|l| {
        l.starts_with("<svg")
            || l.starts_with("<defs>")
            || l.starts_with("<g filter")
            || l.starts_with(r#"<g class="scan-"#)
            || l.starts_with(r#"<g class="cut""#)
            || l.starts_with(r#"<rect class="scan-"#)
    });
    for line in look_lines {
        out.push_str(line);
        out.push('\n');
    }
    out + &support::summary::digests(&[("drawing.svg", svg.as_bytes())])
}

/// Over each opening below the top, in the course whose bottom is its head: a lintel spanning
/// it plus the bearing each side, the course's units it displaces removed or cut back a head
/// joint clear of it. The drawing reads neither supports nor the sequence: both are dropped.
fn lay_lintels_by_hand(layout: &mut WallLayout, rules: &AsmRep) {
    let (bearing, joint) = (rules.lintel.bearing, rules.pattern.head_joint);
    let tolerance = rules.layout.gauge.tolerance;
    let mut lintels: Vec<(usize, [f64; 2], u32)> = Vec::new();
    for (i, o) in layout.openings.iter().enumerate() {
        let course = layout
            .courses
            .iter()
            .position(|c| (c.z_min - o.z_max).abs() <= tolerance);
        if let Some(c) = course {
            lintels.push((c, [o.x_min - bearing, o.x_max + bearing], i as u32));
        }
    }
    let old = std::mem::take(&mut layout.units);
    for (c, course) in layout.courses.iter_mut().enumerate() {
        let first = layout.units.len() as u32;
        let mut laid: Vec<Unit> = Vec::new();
        for u in &old[course.units.start as usize..course.units.end as usize] {
            // What is left of the unit beside each lintel of the course, a head joint clear.
            let mut pieces = vec![u.x];
            for (_, x, _) in lintels.iter().filter(|l| l.0 == c) {
                pieces = pieces
                    .into_iter()
                    .flat_map(|p| {
                        if p[1] <= x[0] || p[0] >= x[1] {
                            return vec![p];
                        }
                        [[p[0], x[0] - joint], [x[1] + joint, p[1]]]
                            .into_iter()
                            .filter(|q| q[1] > q[0])
                            .collect()
                    })
                    .collect();
            }
            for p in pieces {
                let kind = if p == u.x { u.kind } else { UnitKind::Cut };
                laid.push(Unit {
                    x: p,
                    kind,
                    ..u.clone()
                });
            }
        }
        for (_, x, opening) in lintels.iter().filter(|l| l.0 == c) {
            let template = laid.first().cloned().expect("the course has units");
            layout.lintel_openings.push(*opening);
            let at = layout.lintel_openings.len() as u32;
            laid.push(Unit {
                kind: UnitKind::Lintel,
                x: *x,
                y: [0.0, layout.thickness],
                openings: at - 1..at,
                ..template
            });
        }
        laid.sort_by(|a, b| a.x[0].total_cmp(&b.x[0]));
        for (i, mut u) in laid.into_iter().enumerate() {
            u.index = i as u32;
            u.supports = 0..0;
            layout.units.push(u);
        }
        course.units = first..layout.units.len() as u32;
    }
    layout.supports.clear();
    layout.sequence.clear();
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
            other => other.words(),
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

/// Words that would give a hidden fact away, whatever its value (a unit's size: see
/// [`writes_a_size`]).
fn telltales(note: Note) -> &'static [&'static str] {
    match note {
        Note::Unit => &[],
        Note::Bond => &["running", "stack", "bond"],
        Note::Offset => &["offset"],
        Note::Joints => &["head joints", "bed joints"],
        Note::Layout => &["layout line:", "centre of", "finish face", "set out"],
        Note::Anchor => &["anchor:", "unit centre", "unit edge", "joint centre"],
        Note::Edge => &["min. cut", "tolerance", "remainders"],
    }
}

/// Whether a text of the sheet is a size, `a × b × c` (the gauge rod's `10 × 82.9` is a count of
/// courses).
fn writes_a_size(written: &str) -> bool {
    written.lines().any(|t| t.matches(" × ").count() >= 2)
}

/// What the sheet writes: its text elements' contents, one a line (the markup has words of its
/// own, like a gradient stop's `offset`).
fn written(svg: &str) -> String {
    svg.split("<text ")
        .skip(1)
        .filter_map(|t| Some(t.split_once('>')?.1.split_once("</text>")?.0))
        .collect::<Vec<_>>()
        .join("\n")
}

fn check_facts(svg: &str, rules: &AsmRep, wall: &asmrep::ElemRep, stated: draw::Notes) {
    let text = written(svg).to_lowercase();
    for note in Note::ALL {
        if stated.contains(note) {
            for words in stated_words(note, rules) {
                assert!(
                    text.contains(&words.to_lowercase()),
                    "{note:?} is stated: {words:?} missing"
                );
            }
        } else {
            assert!(
                note != Note::Unit || !writes_a_size(&text),
                "the unit is hidden, yet a size is written"
            );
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
    assert!(svg.contains(">gauge rod</text>") && svg.contains(r#"class="gauge-rod-levels""#));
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
