//! Sessions with the real `asm-lsp` binary over stdio, as data: one folder per case under
//! `tests/lsp/`, holding the documents (and any model and `asmrep.toml` they use) and a
//! `session.json` of steps. The answers are snapshotted as one transcript (`session.snap`).
//!
//! Steps, in order (positions are `[line, character]`, ranges `[l0, c0, l1, c1]`, 0-based,
//! UTF-16):
//! * `{"open": FILE}` (as language `asmrep`, or `"language": ID`); `{"change": FILE, "range": R,
//!   "text": T}` (an incremental edit);
//! * `{"diagnostics": FILE}`: waits for the diagnostics of FILE's current version;
//! * `{"request": METHOD, "file": FILE, "at": P, "range": R, "params": {…}}`: a request about
//!   FILE with the position, range and any further params;
//! * `{"apply": FILE}`: applies the previous answer's edits (a formatting result, the first code
//!   action, or a rename's workspace edit) as the editor would, by incremental changes;
//! * `{"notify": METHOD, "params": {…}}`;
//! * `{"write": FILE, "text": T}`: writes a file of the case folder, as another program would.
//!
//! The case folder is copied to a scratch folder first; `$CASE` in a step stands for its path,
//! and its path shows as `$CASE` in the answers. After the session, every stdlib copy the
//! server wrote for "go to definition" must be read-only.

mod support;

use serde_json::{json, Map, Value};
use std::collections::HashMap;
use std::path::Path;
use support::{file_uri, scratch, Client};

struct Session {
    client: Client,
    dir: std::path::PathBuf,
    versions: HashMap<String, i64>,
    last: Value,
}

impl Session {
    fn uri(&self, file: &str) -> String {
        file_uri(&self.dir.join(file))
    }

    fn text_document(&self, file: &str) -> Value {
        json!({"uri": self.uri(file)})
    }

    /// Sends incremental changes and returns the new version.
    fn change(&mut self, file: &str, changes: Vec<Value>) {
        let version = {
            let v = self.versions.get_mut(file).expect("the file is open");
            *v += 1;
            *v
        };
        let params =
            json!({"textDocument": {"uri": self.uri(file), "version": version}, "contentChanges": changes});
        self.client.notify("textDocument/didChange", params);
    }

    fn step(&mut self, step: &Value) -> Option<Value> {
        let s = |key: &str| step.get(key).and_then(Value::as_str);
        if let Some(file) = s("open") {
            let text = std::fs::read_to_string(self.dir.join(file)).expect("the document is in the case");
            self.versions.insert(file.to_string(), 1);
            let language = s("language").unwrap_or("asmrep");
            let params = json!({"textDocument": {"uri": self.uri(file), "languageId": language, "version": 1, "text": text}});
            self.client.notify("textDocument/didOpen", params);
            return None;
        }
        if let Some(file) = s("change") {
            let change = json!({"range": range(&step["range"]), "text": step["text"]});
            self.change(file, vec![change]);
            return None;
        }
        if let Some(file) = s("diagnostics") {
            let (uri, version) = (self.uri(file), self.versions[file]);
            return Some(self.client.diagnostics(&uri, version));
        }
        if let Some(file) = s("apply") {
            let answer = std::mem::take(&mut self.last);
            for (uri, edits) in edits_of(&answer, &self.uri(file)) {
                let name = uri
                    .strip_prefix(&file_uri(&self.dir))
                    .map(|n| n.trim_start_matches('/').to_string())
                    .expect("edits in the case's files");
                self.change(&name, edits);
            }
            return None;
        }
        if let Some(method) = s("notify") {
            let params = step["params"]
                .to_string()
                .replace("$CASE", &self.dir.display().to_string());
            self.client
                .notify(method, serde_json::from_str(&params).expect("JSON"));
            return None;
        }
        if let Some(file) = s("write") {
            std::fs::write(self.dir.join(file), s("text").expect("a text to write")).expect("written");
            return None;
        }
        let method = s("request").expect("a step is open, change, diagnostics, apply, notify or request");
        let mut params = Map::new();
        if let Some(file) = s("file") {
            params.insert("textDocument".into(), self.text_document(file));
        }
        if let Some(at) = step.get("at") {
            params.insert("position".into(), json!({"line": at[0], "character": at[1]}));
        }
        if let Some(r) = step.get("range") {
            params.insert("range".into(), range(r));
        }
        match method {
            "textDocument/formatting" => {
                params.insert("options".into(), json!({"tabSize": 4, "insertSpaces": true}));
            }
            "textDocument/codeAction" => {
                params.insert("context".into(), json!({"diagnostics": []}));
            }
            _ => {}
        }
        if let Some(Value::Object(extra)) = step.get("params") {
            params.extend(extra.clone());
        }
        let answer = self.client.request(method, Value::Object(params));
        self.last = answer.clone();
        Some(answer)
    }
}

fn range(r: &Value) -> Value {
    json!({"start": {"line": r[0], "character": r[1]}, "end": {"line": r[2], "character": r[3]}})
}

/// The text edits of an answer, by document, last first (so each applies to unshifted text).
fn edits_of(answer: &Value, uri: &str) -> Vec<(String, Vec<Value>)> {
    let changes: Vec<(String, Value)> = match answer {
        Value::Array(items) if items.first().is_some_and(|i| i.get("newText").is_some()) => {
            vec![(uri.to_string(), answer.clone())]
        }
        Value::Array(actions) => {
            let first = actions.first().expect("a code action to apply");
            object_changes(&first["edit"])
        }
        edit => object_changes(edit),
    };
    changes
        .into_iter()
        .map(|(uri, edits)| {
            let mut edits: Vec<Value> = edits.as_array().cloned().unwrap_or_default();
            let key = |e: &Value| {
                (
                    e["range"]["start"]["line"].as_u64(),
                    e["range"]["start"]["character"].as_u64(),
                )
            };
            edits.sort_by_key(|e| std::cmp::Reverse(key(e)));
            let changes = edits
                .into_iter()
                .map(|e| json!({"range": e["range"], "text": e["newText"]}))
                .collect();
            (uri, changes)
        })
        .collect()
}

fn object_changes(edit: &Value) -> Vec<(String, Value)> {
    let mut changes: Vec<(String, Value)> = edit["changes"]
        .as_object()
        .map(|c| c.iter().map(|(k, v)| (k.clone(), v.clone())).collect())
        .unwrap_or_default();
    changes.sort_by(|a, b| a.0.cmp(&b.0));
    changes
}

/// What a transcript keeps of an answer: an SVG by its size and opening tag, not in full (the
/// renderer has its own golden files), the case folder as `$CASE`, and a workspace edit's
/// documents in order (the protocol's `changes` is a map, in no order).
fn normalized(answer: Value, dir: &Path) -> Value {
    let mut answer = answer;
    if let Some(Value::Object(changes)) = answer.get_mut("changes") {
        changes.sort_keys();
    }
    if let Some(svg) = answer.get("svg").and_then(Value::as_str) {
        let opening = svg.split('>').next().unwrap_or("").to_string();
        answer["svg"] = json!(format!("{opening}> … ({} bytes)", svg.len()));
    }
    let text = serde_json::to_string(&answer).expect("JSON");
    let text = text.replace(&dir.display().to_string(), "$CASE");
    // The stdlib's cache folder is named by its content's hash.
    let text = match text.find("/asmrep/std-") {
        Some(at) => {
            let start = at + "/asmrep/std-".len();
            let end = text[start..].find('/').map_or(text.len(), |i| start + i);
            format!("{}HASH{}", &text[..start], &text[end..])
        }
        None => text,
    };
    serde_json::from_str(&text).expect("still JSON")
}

fn assert_stdlib_copies_read_only(dir: &Path) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for entry in entries {
        let path = entry.expect("an entry").path();
        if path.is_dir() {
            assert_stdlib_copies_read_only(&path);
        } else {
            let permissions = std::fs::metadata(&path).expect("metadata").permissions();
            assert!(permissions.readonly(), "{} is writable", path.display());
        }
    }
}

fn copy_case(from: &Path, to: &Path) {
    for entry in std::fs::read_dir(from).expect("a case folder") {
        let path = entry.expect("an entry").path();
        let name = path.file_name().expect("a name").to_string_lossy().into_owned();
        if path.is_file() && name != "session.json" && !name.ends_with(".snap") {
            std::fs::copy(&path, to.join(&name)).expect("copied");
        }
    }
}

fn run_case(case: &Path) {
    let name = case.file_name().expect("a name").to_string_lossy().into_owned();
    let dir = scratch(&format!("case-{name}"));
    copy_case(case, &dir);
    let session: Value = serde_json::from_str(
        &std::fs::read_to_string(case.join("session.json")).expect("a case has session.json"),
    )
    .expect("session.json is JSON");
    let mut client = Client::start(&dir.join(".cache"));
    let options = session
        .get("initializationOptions")
        .cloned()
        .unwrap_or(Value::Null);
    let initialized = client.initialize(&dir, options);
    assert_eq!(initialized["serverInfo"]["name"], "asm-lsp");
    let mut s = Session {
        client,
        dir: dir.clone(),
        versions: HashMap::new(),
        last: Value::Null,
    };
    let mut transcript = Vec::new();
    for step in session["steps"].as_array().expect("steps") {
        let answer = s.step(step);
        let mut entry = json!({"step": step});
        if let Some(answer) = answer {
            entry["answer"] = normalized(answer, &dir);
        }
        transcript.push(entry);
    }
    assert_eq!(s.client.shutdown(), Some(0), "exit after shutdown is exit code 0");
    assert_stdlib_copies_read_only(&dir.join(".cache"));
    insta::with_settings!({snapshot_path => case, prepend_module_to_snapshot => false, omit_expression => true}, {
        insta::assert_json_snapshot!("session", transcript);
    });
    let _ = std::fs::remove_dir_all(dir);
}

include!(concat!(env!("OUT_DIR"), "/cases_lsp.rs"));
