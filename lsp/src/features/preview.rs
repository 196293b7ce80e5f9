//! `asmrep/preview` and the wall-dependent diagnostics: the document's rules compiled against
//! the model associated with it (see [`crate::config`]), drawn by the renderer of `asmc render`.
//! With an as-built file beside the rule file (`NAME.asbuilt.json` beside `NAME.asm`), the
//! preview draws the wall re-planned for it, as `asmc replan` would, built units apart; a file
//! that cannot be read or re-planned is the preview's message.

use crate::documents::Document;
use asmrep::compile::UnitKind;
use asmrep::pipeline::Inputs;
use asmrep::replan::{self, asbuilt};
use asmrep::spec::{SpecKind, TaskSpec};
use asmrep::ElemRep;
use serde::{Deserialize, Serialize};

/// The request's parameters: `{textDocument: {uri}}`, and `spec: true` for the task spec
/// instead of the SVG (the extension's 3D view, which `asmc view` draws from it).
#[derive(Debug, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct PreviewParams {
    pub text_document: tower_lsp_server::ls_types::TextDocumentIdentifier,
    #[serde(default)]
    pub spec: bool,
}

/// The answer the extension's webview shows: the SVG and the counts, or why there is none.
#[derive(Debug, Default, Clone, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase")]
pub struct PreviewResult {
    #[serde(skip_serializing_if = "Option::is_none")]
    pub svg: Option<String>,
    /// The task spec's JSON, when asked for.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub spec: Option<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub units: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub cut: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub courses: Option<usize>,
    /// The units built, when an as-built file beside the rule file re-plans the wall.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub built: Option<usize>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub message: Option<String>,
}

impl PreviewResult {
    pub fn message(text: impl Into<String>) -> PreviewResult {
        PreviewResult {
            message: Some(text.into()),
            ..PreviewResult::default()
        }
    }
}

/// A geometry file, read: the walls chosen (the first is previewed), and its bytes for the
/// spec's provenance.
pub struct Model {
    pub name: String,
    pub bytes: std::sync::Arc<[u8]>,
    /// Never empty.
    pub walls: Vec<ElemRep>,
}

impl Model {
    /// Reads an IFC model or ElemRep / ElemFile JSON as `asmc elem` does, keeping the walls
    /// whose GlobalId, name or STEP id (`#44`) is `wall`, or every wall.
    pub fn read(path: &std::path::Path, wall: Option<&str>) -> Result<Model, String> {
        let name = path.display().to_string();
        let options = asmrep::elem::ExtractOptions {
            wall: wall.filter(|w| !w.is_empty()).map(String::from),
            ..asmrep::elem::ExtractOptions::default()
        };
        let bytes: std::sync::Arc<[u8]> = std::fs::read(path)
            .map_err(|e| format!("the model {name}: {e}"))?
            .into();
        let loaded = asmrep::elem::read(&name, bytes.clone(), &options).map_err(|e| match &e {
            asmrep::elem::LoadError::Input { diagnostics, .. } => match diagnostics.first() {
                Some(first) => format!("the model {e}; the first: {}", first.message),
                None => format!("the model {e}"),
            },
            _ => format!("the model {name}: {e}"),
        })?;
        if loaded.elem.walls.is_empty() {
            return Err(format!("the model {name} has no wall that can be read"));
        }
        Ok(Model {
            name,
            bytes,
            walls: loaded.elem.walls,
        })
    }

    /// The wall previewed and checked: the first chosen.
    pub fn wall(&self) -> &ElemRep {
        &self.walls[0]
    }
}

/// The model a document is compiled against, or why there is none.
pub type Association<'a> = Result<&'a Model, String>;

/// The document's rules with the model they are compiled against, or why there are none.
fn inputs<'a>(
    document: &'a Document,
    association: Association<'a>,
) -> Result<(Inputs<'a>, &'a ElemRep), String> {
    let model = association?;
    let analysis = &document.analysis;
    let Some(rules) = &analysis.asmrep else {
        return Err(if analysis.has_errors() {
            "the rules have errors: fix them to see the wall".into()
        } else {
            "this file has no rules (only definitions): nothing to lay".into()
        });
    };
    let inputs = Inputs::new(
        rules,
        &analysis.spans,
        &document.source,
        &model.name,
        &model.bytes,
    );
    Ok((inputs, model.wall()))
}

/// The compiler's diagnostics of the document's rules on its wall (none without a wall).
pub fn wall_diagnostics(document: &Document, association: Association) -> Vec<asmrep::Diagnostic> {
    inputs(document, association)
        .map_or_else(|_| Vec::new(), |(inputs, elem)| inputs.compile(elem).diagnostics)
}

/// The document's wall as SVG, or with `spec` as its task spec, with the counts.
pub fn preview(document: &Document, association: Association, spec: bool) -> PreviewResult {
    let (inputs, elem) = match inputs(document, association) {
        Ok(found) => found,
        Err(why) => return PreviewResult::message(why),
    };
    let wall = inputs.compile(elem);
    let Some(laid) = wall.spec() else {
        let first = wall.diagnostics.iter().find(|d| d.is_error());
        return PreviewResult::message(format!(
            "wall {} cannot be laid: {}",
            elem.wall.id,
            first.map_or("the compiler stopped", |d| d.message.as_str())
        ));
    };
    let Some(path) = crate::documents::path_of(&document.uri).and_then(|p| as_built_beside(&p)) else {
        let layout = laid.layout;
        let (svg, spec) = if spec {
            // The spec writer writes UTF-8 (its texts come from the rules and the model's strings).
            (None, Some(String::from_utf8_lossy(&laid.to_vec()).into_owned()))
        } else {
            (Some(laid.elevation_svg()), None)
        };
        return PreviewResult {
            svg,
            spec,
            units: Some(layout.units.len()),
            cut: Some(layout.units.iter().filter(|u| u.kind == UnitKind::Cut).count()),
            courses: Some(layout.courses.len()),
            built: None,
            message: None,
        };
    };
    match replanned(&laid.to_vec(), &path) {
        Ok((bytes, new)) => PreviewResult {
            svg: (!spec).then(|| asmrep::render::elevation_svg(&new)),
            spec: spec.then(|| String::from_utf8_lossy(&bytes).into_owned()),
            units: Some(new.units.len()),
            cut: Some(new.units.iter().filter(|u| u.kind == SpecKind::Cut).count()),
            courses: Some(new.courses.len()),
            built: Some(new.units.iter().filter(|u| u.status.is_some()).count()),
            message: None,
        },
        Err(why) => PreviewResult::message(format!("{}: {why}", path.display())),
    }
}

/// The as-built file of the rule file at `rules`: `NAME.asbuilt.json` beside `NAME.asm`, if
/// there is one.
fn as_built_beside(rules: &std::path::Path) -> Option<std::path::PathBuf> {
    let stem = rules.file_stem()?.to_string_lossy();
    let path = rules.with_file_name(format!("{stem}.asbuilt.json"));
    path.is_file().then_some(path)
}

/// The compiled `spec` re-planned for the as-built file at `path`, as `asmc replan` does (its
/// bytes and as read back); why not, when the file cannot be read or the wall cannot be
/// re-planned.
fn replanned(spec: &[u8], path: &std::path::Path) -> Result<(Vec<u8>, TaskSpec), String> {
    let text = std::fs::read_to_string(path).map_err(|e| e.to_string())?;
    let as_built = asbuilt::parse(text.strip_prefix('\u{feff}').unwrap_or(&text)).map_err(|d| d.message)?;
    let spec_text = std::str::from_utf8(spec).map_err(|e| e.to_string())?;
    let parsed: TaskSpec = serde_json::from_str(spec_text).map_err(|e| e.to_string())?;
    let out = replan::replan(spec_text, &parsed, &as_built);
    let first = out.diagnostics.iter().find(|d| d.is_error());
    match (out.spec, first) {
        (Some(bytes), None) => {
            let new = serde_json::from_slice(&bytes).map_err(|e| e.to_string())?;
            Ok((bytes, new))
        }
        (_, first) => Err(format!(
            "the wall cannot be re-planned: {}",
            first.map_or("re-planning stopped", |d| d.message.as_str())
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::features::tests::doc;

    fn model(case: &str) -> Model {
        let path = format!("{}/../tests/compile/{case}/elem.json", env!("CARGO_MANIFEST_DIR"));
        Model::read(std::path::Path::new(&path), None).unwrap()
    }

    const RULES: &str = "asmrep 1\nuse std::formats::NF\nblock {\n    unit = NF\n}\npattern = std::bonds::running\nlayout {\n    align  = opening_center\n    anchor = joint_center\n}\n";

    #[test]
    fn preview_draws_the_wall_with_its_counts() {
        let model = model("paper_c_running_opening_center");
        let result = preview(&doc(RULES), Ok(&model), false);
        assert_eq!(result.message, None);
        assert!(result.svg.as_deref().unwrap().starts_with("<svg"), "an SVG");
        // 3000 mm of wall: 11 courses to the sill, 18 to the head, 8 to the top (one of them a
        // levelling course); units of every course, some cut at the ends.
        assert_eq!(result.courses, Some(37));
        assert!(
            result.units.unwrap() > 36 * 20 && result.cut.unwrap() > 0,
            "{result:?}"
        );
    }

    #[test]
    fn the_3d_view_gets_the_task_spec_instead_of_the_svg() {
        let model = model("paper_c_running_opening_center");
        let result = preview(&doc(RULES), Ok(&model), true);
        assert_eq!((result.svg.as_deref(), result.message.as_deref()), (None, None));
        let spec: asmrep::spec::TaskSpec = serde_json::from_str(result.spec.as_deref().unwrap()).unwrap();
        assert_eq!(Some(spec.units.len()), result.units);
        assert_eq!(spec.sequence.len(), spec.units.len());
    }

    #[test]
    fn an_ifc_model_is_read_directly() {
        let path = format!(
            "{}/../tests/fixtures/ifc/bsi-wall-with-opening-and-window.ifc",
            env!("CARGO_MANIFEST_DIR")
        );
        let model = Model::read(std::path::Path::new(&path), None).unwrap();
        let result = preview(&doc(RULES), Ok(&model), false);
        assert_eq!(result.message, None);
        assert!(
            result.svg.is_some() && result.units.unwrap() > 0 && result.courses.unwrap() > 0,
            "{result:?}"
        );
        let missing = Model::read(std::path::Path::new("/nonexistent/model.ifc"), None)
            .err()
            .unwrap();
        assert!(
            missing.starts_with("the model /nonexistent/model.ifc: "),
            "{missing}"
        );
    }

    #[test]
    fn no_preview_says_why() {
        let model = model("paper_c_running_opening_center");
        let broken = preview(&doc("pattern {\n    bond = stak\n}\n"), Ok(&model), false);
        assert_eq!(
            broken.message.as_deref(),
            Some("the rules have errors: fix them to see the wall")
        );
        let path = format!(
            "{}/../tests/compile/paper_c_running_opening_center/elem.json",
            env!("CARGO_MANIFEST_DIR")
        );
        let why = Model::read(std::path::Path::new(&path), Some("nope"))
            .err()
            .unwrap();
        assert!(
            why.ends_with(
                "paper_c_running_opening_center/elem.json: no wall has the id, name or STEP id `nope`; \
             the walls are: 1Zmlh46q91mB9EyXQvK4hq (Wall-A)"
            ),
            "{why}"
        );
        let chosen = Model::read(std::path::Path::new(&path), Some("Wall-A")).unwrap();
        assert_eq!(chosen.wall().wall.id, "1Zmlh46q91mB9EyXQvK4hq");
        let none = preview(&doc(RULES), Err("no model".into()), false);
        assert_eq!(none, PreviewResult::message("no model"));
    }

    #[test]
    fn wall_dependent_errors_become_diagnostics() {
        let model = model("error_opening_center_without_openings");
        let diagnostics = wall_diagnostics(&doc(RULES), Ok(&model));
        assert!(diagnostics.iter().any(|d| d.is_error()), "{diagnostics:?}");
        let at = diagnostics[0].span.expect("the error points at the rule");
        assert_eq!(&RULES[at.start..at.end], "align  = opening_center");
    }
}
