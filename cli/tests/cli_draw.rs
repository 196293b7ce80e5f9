//! End-to-end tests of `asmc draw`: the formats by extension, the PNG's size, the note options,
//! exit codes, and that a failed run leaves no file behind and an old one untouched.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

fn asmc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_asmc"))
        .args(args)
        .output()
        .expect("asmc runs")
}

fn workspace() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("..")
}

fn example(name: &str) -> String {
    workspace().join("examples").join(name).display().to_string()
}

/// A fresh directory for one test.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("asmc-draw-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn s(p: &Path) -> String {
    p.display().to_string()
}

fn stderr(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// `asmc draw` of configuration `rules` on the paper's model, with `extra` arguments.
fn draw(rules: &str, output: &Path, extra: &[&str]) -> Output {
    let (rules, model, output) = (example(rules), example("wall_opening_column.ifc"), s(output));
    let mut args = vec!["draw", &rules, "--ifc", &model, "-o", &output];
    args.extend_from_slice(extra);
    asmc(&args)
}

fn files_in(dir: &Path) -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

#[test]
fn a_png_is_an_a3_sheet_at_120_dpi_unless_told_otherwise() {
    let dir = scratch("png");
    for (extra, size) in [(&[][..], (1984, 1403)), (&["--dpi", "60"][..], (992, 702))] {
        let png = dir.join("d.png");
        let out = draw("d_running_finish_face.asm", &png, extra);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        let bytes = std::fs::read(&png).unwrap();
        assert!(bytes.starts_with(b"\x89PNG\r\n\x1a\n"));
        let pixmap = tiny_skia::Pixmap::decode_png(&bytes).expect("the PNG decodes");
        assert_eq!((pixmap.width(), pixmap.height()), size, "{extra:?}");
        let dark = pixmap.pixels().iter().filter(|p| p.red() < 128).count();
        assert!(dark > 10_000, "the drawing is drawn: {dark} dark pixels");
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_svg_is_the_same_bytes_each_run_and_the_difficulty_decides_what_is_written() {
    let dir = scratch("svg");
    let read = |name: &str, extra: &[&str]| {
        let path = dir.join(name);
        let out = draw("b_running_wall_center.asm", &path, extra);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        std::fs::read_to_string(path).unwrap()
    };
    let easy = read("easy.svg", &["--difficulty", "easy"]);
    assert_eq!(read("again.svg", &["--difficulty", "easy"]), easy);
    assert!(easy.starts_with("<svg ") && easy.ends_with("</svg>\n"));
    assert!(easy.contains("running bond, 1/2 offset") && easy.contains("centre of the wall"));
    let hard = read("hard.svg", &["--difficulty", "hard"]);
    assert!(!hard.contains("running") && !hard.contains("centre of the wall"));
    assert!(!hard.contains("offset") && !hard.contains("head joints"));
    let chosen = read(
        "chosen.svg",
        &[
            "--difficulty",
            "hard",
            "--show-note",
            "bond,joints",
            "--hide-note",
            "edge",
        ],
    );
    assert!(
        chosen.contains("Bond: running bond, overlap min. 40 mm.") && chosen.contains("head joints 10 mm")
    );
    assert!(!chosen.contains("min. cut") && !chosen.contains("offset"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn an_output_that_is_neither_svg_nor_png_is_a_usage_error_and_writes_nothing() {
    let dir = scratch("extension");
    for name in ["drawing.pdf", "drawing"] {
        let out = draw("a_stack_wall_center.asm", &dir.join(name), &[]);
        assert_eq!(out.status.code(), Some(2), "{name}");
        assert!(stderr(&out).contains("`.svg` or `.png`"), "{}", stderr(&out));
    }
    let out = draw("a_stack_wall_center.asm", &dir.join("d.svg"), &["--dpi", "90"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("--dpi"), "{}", stderr(&out));
    let out = draw(
        "a_stack_wall_center.asm",
        &dir.join("d.png"),
        &["--hide-note", "bonds"],
    );
    assert_eq!(out.status.code(), Some(2));
    assert!(
        stderr(&out).contains("offset"),
        "the notes are listed: {}",
        stderr(&out)
    );
    assert!(files_in(&dir).is_empty(), "{:?}", files_in(&dir));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn rules_with_errors_exit_1_and_leave_an_old_drawing_untouched() {
    let dir = scratch("bad-rules");
    let rules = dir.join("bad.asm");
    std::fs::write(
        &rules,
        "asmrep 1\nblock { unit = NF }\npattern { bond = runing }\n",
    )
    .unwrap();
    let png = dir.join("d.png");
    std::fs::write(&png, b"old drawing").unwrap();
    let model = example("wall_opening_column.ifc");
    let out = asmc(&["draw", &s(&rules), "--ifc", &model, "-o", &s(&png)]);
    assert_eq!(out.status.code(), Some(1), "{}", stderr(&out));
    assert!(stderr(&out).contains("runing"), "{}", stderr(&out));
    assert_eq!(std::fs::read(&png).unwrap(), b"old drawing");
    assert_eq!(files_in(&dir), ["bad.asm", "d.png"]);
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn missing_rules_an_impossible_size_and_a_missing_folder_are_exit_2_without_a_file() {
    let dir = scratch("io");
    let model = example("wall_opening_column.ifc");
    let png = dir.join("d.png");
    let missing = s(&dir.join("none.asm"));
    let out = asmc(&["draw", &missing, "--ifc", &model, "-o", &s(&png)]);
    assert_eq!(out.status.code(), Some(2), "{}", stderr(&out));
    assert!(stderr(&out).contains("cannot read rules"), "{}", stderr(&out));

    let out = draw("a_stack_wall_center.asm", &png, &["--dpi", "100000"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("16384"), "{}", stderr(&out));
    assert!(files_in(&dir).is_empty(), "{:?}", files_in(&dir));

    let out = draw("a_stack_wall_center.asm", &dir.join("no/such/d.svg"), &[]);
    assert_eq!(out.status.code(), Some(2));
    assert!(stderr(&out).contains("cannot write"), "{}", stderr(&out));
    assert!(files_in(&dir).is_empty());
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn the_help_names_every_note_and_difficulty() {
    let out = asmc(&["draw", "--help"]);
    let help = String::from_utf8_lossy(&out.stdout);
    for word in [
        "unit", "bond", "offset", "joints", "layout", "anchor", "edge", "easy", "medium", "hard",
    ] {
        assert!(help.contains(word), "{word} in {help}");
    }
    for word in ["--units", "imperial", "--language", "nl"] {
        assert!(help.contains(word), "{word} in {help}");
    }
}

/// The title block's "Dimensions" field of `svg` (the text after its label).
fn dimensions_field(svg: &str, label: &str) -> String {
    let after = svg
        .split_once(&format!(">{label}</text>"))
        .unwrap_or_else(|| panic!("no {label} field"))
        .1;
    let value = after.split_once("</text>").unwrap().0;
    value.rsplit('>').next().unwrap().replace("&quot;", "\"")
}

#[test]
fn auto_units_are_the_rule_files_own_and_the_language_is_chosen() {
    let dir = scratch("locale");
    let cases = workspace().join("examples/eval");
    let inches = s(&cases.join("f_us_modular_inches_hand/rules.asm"));
    let wall = s(&cases.join("f_us_modular_inches_hand/elem.json"));
    let cm = s(&cases.join("e_third_running_cm_scanned_de/rules.asm"));
    let model = example("wall_opening_column.ifc");
    let svg = |name: &str, args: &[&str]| {
        let path = s(&dir.join(name));
        let mut all = vec!["draw"];
        all.extend_from_slice(args);
        all.extend_from_slice(&["-o", &path]);
        let out = asmc(&all);
        assert_eq!(out.status.code(), Some(0), "{}", stderr(&out));
        std::fs::read_to_string(&path).unwrap()
    };

    let us = svg("us.svg", &[&inches, "--elem", &wall]);
    assert_eq!(dimensions_field(&us, "Dimensions"), "ft-in (1/16\")");
    assert!(us.contains(">head joint 3/8&quot;</text>"), "joints in inches");
    assert!(!us.contains(" mm"), "no millimetres on an imperial sheet");
    let forced = svg("us-metric.svg", &[&inches, "--elem", &wall, "--units", "metric"]);
    assert_eq!(dimensions_field(&forced, "Dimensions"), "mm");
    assert!(forced.contains(">head joint 9.5 mm</text>"));

    let german = svg("de.svg", &[&cm, "--ifc", &model, "--language", "de"]);
    assert_eq!(dimensions_field(&german, "Maße"), "mm", "cm rules are metric");
    assert!(german.contains(">Lagerfuge 12,5 mm</text>"), "a decimal comma");
    assert!(german.contains(">Höhenlatte</text>") && german.contains(">HINWEISE</text>"));
    assert!(!german.contains(">NOTES</text>"));
    let english = svg("en.svg", &[&cm, "--ifc", &model, "--units", "auto"]);
    assert_eq!(dimensions_field(&english, "Dimensions"), "mm");
    assert!(english.contains(">bed joint 12.5 mm</text>"));
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn unknown_units_or_languages_are_usage_errors_naming_the_choices() {
    let dir = scratch("bad-locale");
    for (flag, value, choices) in [
        ("--units", "inches", ["auto", "metric", "imperial"]),
        ("--language", "fr", ["en", "de", "nl"]),
    ] {
        let out = draw("b_running_wall_center.asm", &dir.join("d.svg"), &[flag, value]);
        assert_eq!(out.status.code(), Some(2), "{flag} {value}");
        for choice in choices {
            assert!(stderr(&out).contains(choice), "{choice}: {}", stderr(&out));
        }
    }
    assert!(files_in(&dir).is_empty(), "{:?}", files_in(&dir));
    std::fs::remove_dir_all(&dir).unwrap();
}
