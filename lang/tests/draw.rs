//! Golden-file tests of the shop drawings: one folder per case under `tests/draw/`, whose
//! `case.json` names the rules (`.asm`, or AsmRep JSON) and the geometry (`ifc` or `elem`), both
//! workspace-relative, and the drawing's options: `difficulty`, and `hide` / `show` lists of
//! notes applied after it, as `asmc draw` applies them; `units` (`auto`, the rule file's own,
//! `metric`, `imperial`), `language` (`en`, `de`, `nl`), `look` (a list of `scanned`, `hand`,
//! `clipped`) and its `seed` (default 0). `"lintels_by_hand": true` lays a lintel
//! over each opening into the compiled wall, as the compiler will, so that lintels can be drawn
//! before it lays them.
//!
//! Each case snapshots the SVG (`drawing.snap`; past the snapshot limit, its summary and SHA-256),
//! draws it twice to the same bytes, checks that
//! every fact stated in words is on the sheet and every fact left to the picture is not written
//! anywhere in it, in the sheet's language and units (`asmc draw`'s own tests rasterise sheets
//! to PNG).

mod support;

use asmrep::asmrep::{Align, AsmRep, Bond};
use asmrep::compile::{Unit, UnitKind, WallLayout};
use asmrep::draw::{self, Degradation, Difficulty, DrawOptions, Language, Locale, Look, Note, UnitSystem};
use asmrep::{elem, SourceFile};
use std::path::{Path, PathBuf};
use support::summary::FULL_SNAPSHOT_MAX;

fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .canonicalize()
        .unwrap()
}

/// The rules, where they were set, and the units they are written in.
fn read_rules(path: &Path) -> (AsmRep, asmrep::asmrep::RuleSpans, UnitSystem) {
    if path.extension().is_some_and(|e| e == "json") {
        let file = SourceFile::new(path.display().to_string(), std::fs::read_to_string(path).unwrap());
        let (rules, spans) = asmrep::compile::input::rules_from_json(&file).expect("valid AsmRep JSON");
        return (rules, spans, UnitSystem::Metric);
    }
    let (_, analysis) = support::analyze_file(path);
    assert!(!analysis.has_errors(), "{:?}", analysis.diagnostics);
    let units = analysis.tree.unit_system();
    (analysis.asmrep.expect("rules"), analysis.spans, units)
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
    let (rules, spans, own_units) = read_rules(&root.join(case["rules"].as_str().unwrap()));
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
    let text = |key: &str, default: &'static str| case.get(key).map_or(default, |v| v.as_str().unwrap());
    options.units = UnitSystem::choose(text("units", "auto"), own_units).unwrap();
    options.language = text("language", "en").parse().unwrap();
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
    check_facts(&svg, &rules, wall, options.notes, options.locale());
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

/// The words a reader looks for on a sheet in one language, written here apart from the
/// drawing's own, so that a word the drawing drops or mistranslates is caught.
struct Vocabulary {
    /// For each note: the words that introduce its values (`head joints` before `10 mm`), and
    /// the words that would give the note away when it is hidden.
    head_joints: &'static str,
    bed_joints: &'static str,
    min_cut: &'static str,
    joint_tolerance: &'static str,
    layout_line: &'static str,
    wall_centre: &'static str,
    opening_centre: &'static str,
    finish_face: &'static str,
    anchor: &'static str,
    on_ll: &'static str,
    running: &'static str,
    stack: &'static str,
    /// Any other bond: the note's heading.
    bond: &'static str,
    offset: &'static str,
    /// What the picture always carries.
    head_joint: &'static str,
    bed_joint: &'static str,
    gauge_rod: &'static str,
    telltales: [&'static [&'static str]; 7],
}

fn vocabulary(language: Language) -> Vocabulary {
    match language {
        Language::En => Vocabulary {
            head_joints: "head joints",
            bed_joints: "bed joints",
            min_cut: "min. cut",
            joint_tolerance: "joint tolerance",
            layout_line: "layout line:",
            wall_centre: "centre of the wall",
            opening_centre: "centre of opening",
            finish_face: "finish face",
            anchor: "anchor:",
            on_ll: "on LL",
            running: "running",
            stack: "stack",
            bond: "bond:",
            offset: "offset",
            head_joint: "head joint",
            bed_joint: "bed joint",
            gauge_rod: "gauge rod",
            telltales: [
                &[],
                &["running", "stack", "bond"],
                &["offset"],
                &["head joints", "bed joints"],
                &["layout line:", "centre of", "finish face", "set out"],
                &["anchor:", "unit centre", "unit edge", "joint centre"],
                &["min. cut", "tolerance", "remainders"],
            ],
        },
        Language::De => Vocabulary {
            head_joints: "Stoßfugen",
            bed_joints: "Lagerfugen",
            min_cut: "Passstücke min.",
            joint_tolerance: "Fugentoleranz",
            layout_line: "Achse:",
            wall_centre: "Wandmitte",
            opening_centre: "Mitte Öffnung",
            finish_face: "Vorderkante",
            anchor: "Bezugspunkt:",
            on_ll: "auf LL",
            running: "Läuferverband",
            stack: "Stapelverband",
            bond: "Verband:",
            offset: "Versatz",
            head_joint: "Stoßfuge",
            bed_joint: "Lagerfuge",
            gauge_rod: "Höhenlatte",
            telltales: [
                &[],
                &["verband"],
                &["versatz"],
                &["stoßfugen", "lagerfugen"],
                &[
                    "achse:",
                    "wandmitte",
                    "mitte öffnung",
                    "vorderkante",
                    "eingeteilt",
                ],
                &["bezugspunkt:", "steinmitte", "steinkante", "stoßfugenmitte"],
                &["passstück", "fugentoleranz", "reste bis"],
            ],
        },
        Language::Nl => Vocabulary {
            head_joints: "stootvoegen",
            bed_joints: "lintvoegen",
            min_cut: "passtukken min.",
            joint_tolerance: "voegtolerantie",
            layout_line: "uitzetlijn:",
            wall_centre: "midden van de muur",
            opening_centre: "midden van sparing",
            finish_face: "afwerkvlak",
            anchor: "uitgangspunt:",
            on_ll: "op LL",
            running: "strekkend verband",
            stack: "stapelverband",
            bond: "verband:",
            offset: "verspringing",
            head_joint: "stootvoeg",
            bed_joint: "lintvoeg",
            gauge_rod: "maatlat",
            telltales: [
                &[],
                &["verband"],
                &["verspringing"],
                &["stootvoegen", "lintvoegen"],
                &[
                    "uitzetlijn:",
                    "midden van de muur",
                    "midden van sparing",
                    "afwerkvlak",
                    "uitgezet",
                ],
                &[
                    "uitgangspunt:",
                    "midden van een steen",
                    "kant van een steen",
                    "midden van een stootvoeg",
                ],
                &["passtuk", "voegtolerantie", "resten tot"],
            ],
        },
    }
}

/// For each note: words that the sheet has exactly when the note is stated.
fn stated_words(note: Note, rules: &AsmRep, locale: Locale) -> Vec<String> {
    let v = vocabulary(locale.language);
    let b = &rules.block;
    let l = &rules.layout;
    let after = |words: &str, mm: f64| format!("{words} {}", locale.length(mm));
    match note {
        Note::Unit => vec![locale.size(b.length, b.width, b.height)],
        Note::Bond => vec![match (rules.pattern.bond, locale.language) {
            (Bond::Stack, _) => v.stack,
            (Bond::Running, _) => v.running,
            (other, Language::En) => other.words(),
            _ => v.bond,
        }
        .into()],
        Note::Offset => vec![v.offset.into()],
        Note::Joints => vec![
            after(v.head_joints, rules.pattern.head_joint),
            after(v.bed_joints, rules.pattern.bed_joint),
        ],
        Note::Layout => vec![
            v.layout_line.into(),
            match l.align {
                Align::WallCenter => v.wall_centre,
                Align::OpeningCenter => v.opening_centre,
                Align::FinishFace => v.finish_face,
            }
            .into(),
        ],
        Note::Anchor => vec![v.anchor.into(), v.on_ll.into()],
        Note::Edge => vec![
            after(v.min_cut, l.edge.min_cut),
            format!(
                "{} {}",
                v.joint_tolerance,
                locale.range(l.edge.joint_range.min, l.edge.joint_range.max)
            ),
        ],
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

/// The sheet's text as read: the SVG's escapes undone (an inch mark is `&quot;` in it).
fn unescape(svg: &str) -> String {
    svg.replace("&quot;", "\"")
        .replace("&lt;", "<")
        .replace("&gt;", ">")
        .replace("&amp;", "&")
}

fn check_facts(svg: &str, rules: &AsmRep, wall: &asmrep::ElemRep, stated: draw::Notes, locale: Locale) {
    let svg = unescape(svg);
    let text = written(&svg).to_lowercase();
    let v = vocabulary(locale.language);
    for note in Note::ALL {
        if stated.contains(note) {
            for words in stated_words(note, rules, locale) {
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
            for words in v.telltales[note as usize] {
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
        format!("{} {}", v.head_joint, locale.length(p.head_joint)),
        format!("{} {}", v.bed_joint, locale.length(p.bed_joint)),
        ">LL</text>".into(),
        format!(">{}</text>", locale.figure(rules.block.width)),
        format!(">{}</text>", locale.figure(wall.wall.length)),
        format!(">{}</text>", v.gauge_rod),
    ] {
        assert!(svg.contains(&words), "the picture lacks {words:?}");
    }
    assert!(svg.contains(r#"class="anchor-mark""#) && svg.contains(r#"class="foot-anchor-mark""#));
    // A stretcher bond's offset, stepped to the right in the perpends' detail: its size and its
    // direction (a step of ¼ module, not ¾).
    if p.bond == Bond::Running && p.courses.is_empty() {
        let module = rules.block.length + p.head_joint;
        let step = format!(">{}</text>", locale.figure(p.offset * module));
        assert!(
            svg.contains(r#"class="enlarged-steps""#) && svg.contains(&step),
            "the perpends' detail steps {step}"
        );
    }
    assert!(svg.contains(r#"class="gauge-rod-levels""#));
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
    if locale.units == UnitSystem::Imperial {
        assert!(!text.contains(" mm"), "an imperial sheet writes no millimetres");
    }
}

include!(concat!(env!("OUT_DIR"), "/cases_draw.rs"));
