//! The project file corpus: `tests/project/<case>/asmrep.toml`, and the model it names
//! (ElemFile JSON or IFC, relative to it). Each case snapshots the diagnostics as `asmc check`
//! renders them and, when the file reads and names a model, which rules each wall gets (and
//! which walls get none). When every error carries a fix, the fixed text must read without
//! errors (and is snapshotted too).

mod support;

use asmrep::diagnostic::{apply_edits, Edit};
use asmrep::elem::ExtractOptions;
use asmrep::project::{self, Project};
use asmrep::report::render_human;
use asmrep::SourceFile;
use std::fmt::Write as _;
use std::path::Path;

/// Each wall and the rule file it gets, then the walls left without.
fn assignment(project: &Project, case: &Path) -> String {
    let model = project
        .model
        .as_ref()
        .expect("a case that assigns names its model");
    let loaded = support::load_model(&case.join(&model.value), &ExtractOptions::default());
    let walls = &loaded.elem.walls;
    let assigned = project.assign(walls);
    let mut out = String::new();
    for (rep, rule) in walls.iter().zip(&assigned) {
        let w = &rep.wall;
        let _ = writeln!(
            out,
            "{} ({}, {}, {}, {} mm) -> {}",
            w.id,
            w.name.as_deref().unwrap_or("no name"),
            w.ifc_class,
            w.storey.as_deref().unwrap_or("no storey"),
            w.thickness,
            rule.map_or("none".to_string(), |i| format!(
                "{} (walls #{})",
                project.walls[i].rules.value,
                i + 1
            )),
        );
    }
    let _ = writeln!(out, "unmatched: {:?}", Project::unmatched(&assigned, walls));
    out
}

fn run_case(case: &Path) {
    let text = std::fs::read_to_string(case.join(project::FILE_NAME)).expect("a case has asmrep.toml");
    let file = SourceFile::new(project::FILE_NAME, text.clone());
    let (project, diagnostics) = project::parse(&file);
    let has_errors = diagnostics.iter().any(|d| d.is_error());
    assert_eq!(
        project.is_some(),
        !has_errors,
        "a project exactly when the file has no errors"
    );
    let name = case.file_name().unwrap().to_string_lossy();
    // The case's name says what it shows: an error, a warning, or a clean file.
    if name.starts_with("error_") {
        assert!(has_errors, "an `error_` case has errors");
    } else if name.starts_with("warn_") {
        assert!(
            !has_errors && !diagnostics.is_empty(),
            "a `warn_` case has warnings only"
        );
    }
    insta::with_settings!({
        snapshot_path => case,
        prepend_module_to_snapshot => false,
        omit_expression => true,
    }, {
        insta::assert_snapshot!("diagnostics", render_human(&file, &diagnostics, false));
        if let Some(project) = project.as_ref().filter(|p| p.model.is_some()) {
            insta::assert_snapshot!("assignment", assignment(project, case));
        }
        let errors: Vec<_> = diagnostics.iter().filter(|d| d.is_error()).collect();
        if !errors.is_empty() && errors.iter().all(|d| !d.fixes.is_empty()) {
            let edits: Vec<Edit> = errors.iter().flat_map(|d| d.fixes[0].edits.clone()).collect();
            let fixed = apply_edits(&text, &edits);
            let (again, left) = project::parse(&SourceFile::new(project::FILE_NAME, fixed.clone()));
            assert!(again.is_some(), "the fixes leave errors: {left:#?}\n{fixed}");
            insta::assert_snapshot!("fixed", fixed);
        }
    });
}

include!(concat!(env!("OUT_DIR"), "/cases_project.rs"));
