//! Golden-file tests of the compiler: one folder per case under `tests/compile/`, holding the
//! rules (`rules.asm`, or `rules.json` in the AsmRep JSON form) and `elem.json` (ElemRep or
//! ElemFile JSON; its first wall is compiled).
//!
//! A case that compiles snapshots its task spec (`spec.snap`) and its elevation drawing
//! (`elevation.snap`, SVG); the spec must pass the
//! independent verifier, and compiling again must give the same bytes. A case whose inputs
//! have errors snapshots its diagnostics (`diagnostics.snap`) instead.

use asmrep::compile::input;
use asmrep::pipeline::Inputs;
use asmrep::spec::TaskSpec;
use asmrep::SourceFile;
use std::path::Path;

fn spec_bytes(rules_file: &SourceFile, model: &[u8]) -> Result<Vec<u8>, String> {
    let (rules, spans) = if rules_file.name.ends_with(".asm") {
        let analysis = asmrep::check::analyze(rules_file, &asmrep::check::StdlibOnly);
        match analysis.asmrep {
            Some(rules) => (rules, analysis.spans),
            None => {
                return Err(asmrep::report::render_human(
                    rules_file,
                    &analysis.diagnostics,
                    false,
                ))
            }
        }
    } else {
        input::rules_from_json(rules_file).map_err(|d| d.message)?
    };
    let walls = asmrep::elem::from_json(&String::from_utf8_lossy(model))
        .map_err(|d| {
            asmrep::report::render_human(
                &SourceFile::new("elem.json", String::from_utf8_lossy(model)),
                &[d],
                false,
            )
        })?
        .walls;
    let inputs = Inputs::new(&rules, &spans, rules_file, "elem.json", model);
    let wall = inputs.compile(&walls[0]);
    match wall.spec() {
        Some(spec) => Ok(spec.to_vec()),
        None => Err(asmrep::report::render_human_or_plain(
            rules_file,
            &wall.diagnostics,
            false,
        )),
    }
}

fn run_case(dir: &Path) {
    let name = if dir.join("rules.asm").exists() {
        "rules.asm"
    } else {
        "rules.json"
    };
    let rules_text = std::fs::read_to_string(dir.join(name)).expect("a case has rules.asm or rules.json");
    let rules_file = SourceFile::new(name, rules_text);
    let model = std::fs::read(dir.join("elem.json")).expect("a case has elem.json");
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
                insta::assert_snapshot!("spec", text);
                insta::assert_snapshot!("elevation", asmrep::render::elevation_svg(&parsed));
            }
            Err(diagnostics) => insta::assert_snapshot!("diagnostics", diagnostics),
        }
    });
}

include!(concat!(env!("OUT_DIR"), "/cases_compile.rs"));
