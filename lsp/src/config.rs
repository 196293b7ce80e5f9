//! Which model a rule file is compiled against for the preview and the wall-dependent checks,
//! without touching the rules: an `asmrep.toml` in the file's folder or one above it
//!
//! ```toml
//! [preview]                       # for every rule file below this folder
//! model = "models/house.ifc"      # an IFC model, or ElemRep / ElemFile JSON
//! wall  = "Wall-A"                # GlobalId, name or STEP id (`#44`); else the first wall
//!
//! [preview.files."c.asm"]         # for one file, overriding [preview]
//! model = "models/opening.json"
//! ```
//!
//! (paths relative to the `asmrep.toml`), or the client's settings `{preview: {model, wall}}`
//! (initializationOptions or workspace/didChangeConfiguration; paths relative to the workspace
//! root). A per-file table wins over the client's setting, which wins over `[preview]`.

use serde::Deserialize;
use std::path::{Path, PathBuf};

pub const FILE_NAME: &str = "asmrep.toml";

/// The client's `preview` settings; empty strings mean unset.
#[derive(Debug, Default, Clone, PartialEq, Eq, Deserialize)]
pub struct PreviewSettings {
    #[serde(default)]
    pub model: String,
    #[serde(default)]
    pub wall: String,
}

impl PreviewSettings {
    /// From `{preview: {…}}`, or the same under `asmrep` (how some clients nest settings).
    pub fn from_json(settings: &serde_json::Value) -> PreviewSettings {
        let settings = settings.get("asmrep").unwrap_or(settings);
        settings
            .get("preview")
            .and_then(|p| serde_json::from_value(p.clone()).ok())
            .unwrap_or_default()
    }
}

/// A model file and the wall in it.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Association {
    pub model: PathBuf,
    pub wall: Option<String>,
}

/// The association of the rule file at `rules` (`None` for an unsaved buffer).
pub fn associate(
    rules: Option<&Path>,
    client: &PreviewSettings,
    root: Option<&Path>,
) -> Result<Association, String> {
    let found = match rules.and_then(|r| r.parent()).and_then(find_config) {
        Some(config) => Some(read_config(&config, rules)?),
        None => None,
    };
    let (per_file, general) = found.unwrap_or((None, None));
    if let Some(association) = per_file {
        return Ok(association);
    }
    if !client.model.is_empty() {
        let model = Path::new(&client.model);
        let base = root.or(rules.and_then(Path::parent)).unwrap_or(Path::new(""));
        return Ok(Association {
            model: base.join(model),
            wall: Some(client.wall.clone()).filter(|w| !w.is_empty()),
        });
    }
    general.ok_or_else(|| {
        format!(
            "no model is associated with this file: add an `{FILE_NAME}` with `[preview] model = \"…\"` \
             beside it, or set the `asmrep.preview.model` setting"
        )
    })
}

/// The nearest `asmrep.toml` in `dir` or a folder above.
fn find_config(dir: &Path) -> Option<PathBuf> {
    dir.ancestors().map(|d| d.join(FILE_NAME)).find(|p| p.is_file())
}

/// The per-file and the general association of an `asmrep.toml`.
fn read_config(
    config: &Path,
    rules: Option<&Path>,
) -> Result<(Option<Association>, Option<Association>), String> {
    let text = std::fs::read_to_string(config).map_err(|e| format!("{}: {e}", config.display()))?;
    parse_config(&text, config.parent().unwrap_or(Path::new("")), rules)
        .map_err(|e| format!("{}: {e}", config.display()))
}

fn parse_config(
    text: &str,
    base: &Path,
    rules: Option<&Path>,
) -> Result<(Option<Association>, Option<Association>), String> {
    let document: toml_edit::DocumentMut = text
        .parse()
        .map_err(|e: toml_edit::TomlError| e.message().to_string())?;
    let Some(preview) = document.get("preview") else {
        return Ok((None, None));
    };
    let table = |item: &toml_edit::Item, what: &str| -> Result<Option<Association>, String> {
        let model = item.get("model");
        let Some(model) = model else { return Ok(None) };
        let model = model
            .as_str()
            .ok_or_else(|| format!("`model` in {what} must be a string (a path)"))?;
        let wall = match item.get("wall") {
            Some(wall) => Some(
                wall.as_str()
                    .ok_or_else(|| format!("`wall` in {what} must be a string (an id or name)"))?
                    .to_string(),
            ),
            None => None,
        };
        Ok(Some(Association {
            model: base.join(model),
            wall,
        }))
    };
    let general = table(preview, "[preview]")?;
    let same_file = |name: &str| {
        let (Ok(a), Some(Ok(b))) = (base.join(name).canonicalize(), rules.map(Path::canonicalize)) else {
            return false;
        };
        a == b
    };
    let per_file = match preview.get("files").and_then(|f| f.as_table_like()) {
        Some(files) => match files.iter().find(|(name, _)| same_file(name)) {
            Some((name, item)) => table(item, &format!("[preview.files.\"{name}\"]"))?,
            None => None,
        },
        None => None,
    };
    Ok((per_file, general))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn folder(name: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("asm-lsp-config-{name}-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("rules")).unwrap();
        dir
    }

    #[test]
    fn settings_come_flat_or_under_asmrep() {
        let flat = serde_json::json!({"preview": {"model": "m.json", "wall": "W"}});
        let nested = serde_json::json!({"asmrep": {"preview": {"model": "m.json"}}});
        assert_eq!(PreviewSettings::from_json(&flat).wall, "W");
        assert_eq!(PreviewSettings::from_json(&nested).model, "m.json");
        assert_eq!(
            PreviewSettings::from_json(&serde_json::json!(null)),
            PreviewSettings::default()
        );
    }

    #[test]
    fn per_file_table_then_client_setting_then_general_table() {
        let dir = folder("precedence");
        let (a, b) = (dir.join("rules/a.asm"), dir.join("rules/b.asm"));
        std::fs::write(&a, "").unwrap();
        std::fs::write(&b, "").unwrap();
        std::fs::write(
            dir.join(FILE_NAME),
            "[preview]\nmodel = \"house.json\"\n\n[preview.files.\"rules/a.asm\"]\nmodel = \"a.json\"\nwall = \"W1\"\n",
        )
        .unwrap();
        let none = PreviewSettings::default();
        let client = PreviewSettings {
            model: "c.json".into(),
            wall: String::new(),
        };
        let got = |rules: &Path, settings: &PreviewSettings| {
            associate(Some(rules), settings, Some(Path::new("/ws"))).unwrap()
        };
        assert_eq!(
            got(&a, &client),
            Association {
                model: dir.join("a.json"),
                wall: Some("W1".into())
            }
        );
        assert_eq!(
            got(&b, &client),
            Association {
                model: "/ws/c.json".into(),
                wall: None
            }
        );
        assert_eq!(
            got(&b, &none),
            Association {
                model: dir.join("house.json"),
                wall: None
            }
        );
        std::fs::write(dir.join(FILE_NAME), "[preview]\nmodel = 3\n").unwrap();
        let bad = associate(Some(&b), &none, None).unwrap_err();
        assert!(
            bad.ends_with("asmrep.toml: `model` in [preview] must be a string (a path)"),
            "{bad}"
        );
        std::fs::write(dir.join(FILE_NAME), "[preview\n").unwrap();
        assert!(associate(Some(&b), &none, None).is_err());
        std::fs::remove_dir_all(dir).unwrap();
    }

    #[test]
    fn without_any_association_the_message_says_how_to_make_one() {
        let why = associate(None, &PreviewSettings::default(), None).unwrap_err();
        assert!(why.contains("[preview] model"), "{why}");
    }
}
