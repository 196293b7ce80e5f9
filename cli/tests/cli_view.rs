//! End-to-end tests of `asmc view`: a spec and the rules compiled on the wall give the same
//! page, byte for byte on every run; the page loads nothing from outside; an id cannot break out
//! of the data element; what is not a spec, or whose sequence does not lay each unit once,
//! exits 1. What the page draws is tested in a browser (cli/tests/browser).

mod support;
use support::{asmc, scratch, workspace};

fn example(name: &str) -> String {
    workspace().join("examples").join(name).display().to_string()
}

/// Compiles configuration (c) on the shipped model into `dir/c.json`.
fn spec(dir: &std::path::Path) -> String {
    let path = dir.join("c.json").display().to_string();
    let out = asmc(&[
        "compile",
        &example("c_running_opening_center.asm"),
        "--ifc",
        &example("wall_opening_column.ifc"),
        "-o",
        &path,
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    path
}

fn view(args: &[&str]) -> (i32, String, String) {
    let out = asmc(&[&["view"], args].concat());
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn a_spec_and_its_rules_give_the_same_self_contained_page() {
    let dir = scratch("asmc-view", "same");
    let spec = spec(&dir);
    let (code, page, err) = view(&[&spec, "-o", "-"]);
    assert_eq!(code, 0, "{err}");
    let (code, again, _) = view(&[&spec, "-o", "-"]);
    assert_eq!(code, 0);
    assert!(page == again, "the same spec gives the same page");
    let (code, compiled, err) = view(&[
        &example("c_running_opening_center.asm"),
        "--ifc",
        &example("wall_opening_column.ifc"),
        "-o",
        "-",
    ]);
    assert_eq!(code, 0, "{err}");
    assert!(page == compiled, "compiling first gives the spec's page");

    assert!(page.starts_with("<!DOCTYPE html>"));
    assert!(page.contains(r#"<script id="asmrep-data" type="application/json">{"title":"wall 1Zmlh46q91mB9EyXQvK4hq: 856 units""#));
    assert!(
        page.contains("Copyright © 2010-2026 three.js authors"),
        "three's licence"
    );
    // No element that fetches (the browser test runs the page with the network off).
    for tag in ["<script src", "<link", "<img", "<iframe", "import("] {
        assert!(!page.contains(tag), "the page loads nothing: {tag}");
    }

    let out = dir.join("plan.html");
    let (code, _, err) = view(&[&spec, "-o", &out.display().to_string()]);
    assert_eq!(code, 0, "{err}");
    assert!(std::fs::read_to_string(&out).unwrap() == page);
}

#[test]
fn an_id_cannot_end_the_data_element() {
    let dir = scratch("asmc-view", "escape");
    let text = std::fs::read_to_string(spec(&dir)).unwrap();
    let evil = text.replace("\"c0u0\"", "\"</script><script>alert(1)</script><!--\"");
    assert_ne!(evil, text);
    let path = dir.join("evil.json");
    std::fs::write(&path, evil).unwrap();
    let (code, page, err) = view(&[&path.display().to_string(), "-o", "-"]);
    assert_eq!(code, 0, "{err}");
    assert!(page.contains(r#"\u003c/script>\u003cscript>alert(1)\u003c/script>\u003c!--"#));
    assert_eq!(
        page.matches("</script>").count(),
        3,
        "three.js, the data, the viewer"
    );
}

#[test]
fn what_cannot_be_stepped_through_exits_1() {
    let dir = scratch("asmc-view", "errors");
    let text = std::fs::read_to_string(spec(&dir)).unwrap();
    let edit = |change: &dyn Fn(&mut serde_json::Value)| {
        let mut spec: serde_json::Value = serde_json::from_str(&text).unwrap();
        change(&mut spec);
        spec.to_string()
    };
    let write = |name: &str, body: &str| {
        let path = dir.join(name);
        std::fs::write(&path, body).unwrap();
        path.display().to_string()
    };
    let cases = [
        (write("not.json", "{\"units\": 3}"), "not a task spec"),
        (write("empty.json", ""), "not a task spec"),
        (
            write(
                "twice.json",
                &edit(&|s| s["sequence"][1] = s["sequence"][0].clone()),
            ),
            "twice",
        ),
        (
            write("unknown.json", &edit(&|s| s["sequence"][0] = "c99u9".into())),
            "lays `c99u9`, which is not a unit",
        ),
        (
            write(
                "never.json",
                &edit(&|s| drop(s["sequence"].as_array_mut().unwrap().pop())),
            ),
            "never lays",
        ),
        (
            write(
                "two.json",
                &edit(&|s| s["units"][1]["id"] = s["units"][0]["id"].clone()),
            ),
            "two units have the id",
        ),
    ];
    for (path, why) in cases {
        let (code, page, err) = view(&[&path, "-o", "-"]);
        assert_eq!(code, 1, "{path}: {err}");
        assert!(page.is_empty() && err.contains(why), "{path}: {err}");
    }
    let (code, _, err) = view(&[&dir.join("missing.json").display().to_string(), "-o", "-"]);
    assert_eq!(code, 2, "{err}");
    let (code, _, err) = view(&[&write("c2.json", &text), "--wall", "W", "-o", "-"]);
    assert_eq!(code, 2, "{err}");
}

/// A re-planned spec's built units are a colour group of their own: the shipped measurements
/// of configuration (c) build 56 units.
#[test]
fn built_units_are_shown_apart_from_planned_ones() {
    let dir = scratch("asmc-view", "built");
    let planned = spec(&dir);
    let replanned = dir.join("c.next.json").display().to_string();
    let out = asmc(&[
        "replan",
        &planned,
        "--as-built",
        &example("c_running_opening_center.as_built.json"),
        "-o",
        &replanned,
    ]);
    assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
    let (code, page, stderr) = view(&[&replanned, "-o", "-"]);
    assert_eq!(code, 0, "{stderr}");
    assert!(
        page.contains(r#""label":"built (measured)""#),
        "the legend lists the built group"
    );
    assert_eq!(page.matches(r#""group":5,"#).count(), 56);
    let (_, plan_page, _) = view(&[&planned, "-o", "-"]);
    assert_eq!(plan_page.matches(r#""group":5,"#).count(), 0);
}
