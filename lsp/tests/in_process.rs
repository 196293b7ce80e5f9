//! The server driven in process through tower-lsp-server's service: the panic guard, stale
//! versions, settings that associate a model, and how analyses are scheduled (off the
//! executor, a burst of edits analysed once, importers re-analysed and no other documents).
//! The feature functions have their own unit tests; the stdio harness `tests/lsp.rs` runs
//! whole sessions against the binary.

use asm_lsp::server::Backend;
use futures::StreamExt;
use serde_json::{json, Value};
use std::time::Duration;
use tokio::sync::mpsc;
use tower::{Service, ServiceExt};
use tower_lsp_server::jsonrpc::{ErrorCode, Request};
use tower_lsp_server::LspService;

struct InProcess {
    service: LspService<Backend>,
    from_server: mpsc::UnboundedReceiver<Request>,
    next_id: i64,
}

impl InProcess {
    async fn start(options: Value) -> InProcess {
        let (service, mut socket) = asm_lsp::service();
        let (send, from_server) = mpsc::unbounded_channel();
        tokio::spawn(async move {
            while let Some(message) = socket.next().await {
                if send.send(message).is_err() {
                    break;
                }
            }
        });
        let mut server = InProcess {
            service,
            from_server,
            next_id: 1,
        };
        let init = server
            .request(
                "initialize",
                json!({"capabilities": {}, "initializationOptions": options}),
            )
            .await;
        assert_eq!(init["result"]["serverInfo"]["name"], "asm-lsp");
        server.notify("initialized", json!({})).await;
        server
    }

    async fn request(&mut self, method: &'static str, params: Value) -> Value {
        let id = self.next_id;
        self.next_id += 1;
        let request = Request::build(method).params(params).id(id).finish();
        let response = self.service.ready().await.unwrap().call(request).await.unwrap();
        let response = response.expect("a request gets a response");
        serde_json::to_value(response).unwrap()
    }

    async fn notify(&mut self, method: &'static str, params: Value) {
        let notification = Request::build(method).params(params).finish();
        let response = self
            .service
            .ready()
            .await
            .unwrap()
            .call(notification)
            .await
            .unwrap();
        assert!(response.is_none());
    }

    /// The next notification of `method` from the server.
    async fn next(&mut self, method: &str) -> Value {
        self.until(method, |_| true)
            .await
            .pop()
            .expect("at least the one awaited")
    }

    /// The notifications of `method` up to the first that `last` accepts, that one included.
    async fn until(&mut self, method: &str, last: impl Fn(&Value) -> bool) -> Vec<Value> {
        let mut seen = Vec::new();
        loop {
            let message = tokio::time::timeout(Duration::from_secs(20), self.from_server.recv())
                .await
                .expect("the server sends within 20 s")
                .expect("the server is running");
            if message.method() == method {
                let params = message.params().cloned().unwrap_or(Value::Null);
                let done = last(&params);
                seen.push(params);
                if done {
                    return seen;
                }
            }
        }
    }

    async fn open(&mut self, uri: &str, version: i32, text: &str) {
        let document = json!({"uri": uri, "languageId": "asmrep", "version": version, "text": text});
        self.notify("textDocument/didOpen", json!({"textDocument": document}))
            .await;
    }

    /// Replaces the whole text.
    async fn change(&mut self, uri: &str, version: i32, text: &str) {
        let change =
            json!({"textDocument": {"uri": uri, "version": version}, "contentChanges": [{"text": text}]});
        self.notify("textDocument/didChange", change).await;
    }
}

/// The diagnostics published for `uri` (a `file:` URI ending so) in `published`, by version.
fn published_for<'a>(published: &'a [Value], uri: &'a str) -> impl Iterator<Item = &'a Value> {
    published.iter().filter(move |p| p["uri"] == uri)
}

/// A folder of files for one test, removed at its end.
struct Folder(std::path::PathBuf);

impl Folder {
    fn new(name: &str) -> Folder {
        let dir = std::env::temp_dir().join(format!("asm-lsp-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        Folder(dir)
    }

    /// Writes a file; its `file:` URI.
    fn write(&self, name: &str, text: &str) -> String {
        std::fs::write(self.0.join(name), text).unwrap();
        format!("file://{}", self.0.join(name).display())
    }

    /// A named pipe the server's analysis blocks reading, until [`Folder::serve`] writes it: an
    /// import on a slow disk, without timing.
    fn pipe(&self, name: &str) {
        let made = std::process::Command::new("mkfifo")
            .arg(self.0.join(name))
            .status()
            .expect("mkfifo runs");
        assert!(made.success());
    }

    /// Gives `text` to the next reader of the pipe (the one analysis that reads it).
    fn serve(&self, name: &str, text: &'static str) {
        let path = self.0.join(name);
        // Opening for writing waits for a reader; a thread whose reader never comes stays
        // blocked until the test process ends.
        std::thread::spawn(move || std::fs::write(path, text));
    }
}

impl Drop for Folder {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

const LIBRARY: &str = "asmrep 1\npattern p {\n    bond = stack\n}\n";

const IMPORTING: &str = "asmrep 1\nuse \"lib.asm\"\nuse std::formats::NF\nblock {\n    unit = NF\n}\npattern = p\nlayout {\n    align  = wall_center\n    anchor = unit_center\n}\n";

const RULES: &str = "asmrep 1\nuse std::formats::NF\nblock {\n    unit = NF\n}\npattern = std::bonds::running\nlayout {\n    align  = opening_center\n    anchor = joint_center\n}\n";

#[tokio::test]
async fn a_panicking_feature_answers_an_error_and_the_server_keeps_serving() {
    let mut server = InProcess::start(Value::Null).await;
    let answer = server
        .service
        .inner()
        .guarded("hover", || -> u32 { panic!("boom at line 3") })
        .await;
    let error = answer.expect_err("a panic is an error answer");
    assert_eq!(error.code, ErrorCode::InternalError);
    assert_eq!(error.message, "asm-lsp: internal error in hover: boom at line 3");
    let logged = server.next("window/logMessage").await;
    assert_eq!(logged["type"], 1, "logged as an error");
    assert_eq!(
        logged["message"],
        "asm-lsp: internal error in hover: boom at line 3"
    );

    server
        .notify(
            "textDocument/didOpen",
            json!({"textDocument": {"uri": "untitled:a.asm", "languageId": "asmrep", "version": 1, "text": RULES}}),
        )
        .await;
    let hover = server
        .request(
            "textDocument/hover",
            json!({"textDocument": {"uri": "untitled:a.asm"}, "position": {"line": 7, "character": 5}}),
        )
        .await;
    assert!(hover["result"]["contents"]["value"]
        .as_str()
        .unwrap()
        .starts_with("**align**"));
}

#[tokio::test]
async fn an_older_version_never_replaces_a_newer_one() {
    let mut server = InProcess::start(Value::Null).await;
    let uri = "untitled:b.asm";
    server
        .notify(
            "textDocument/didOpen",
            json!({"textDocument": {"uri": uri, "languageId": "asmrep", "version": 5, "text": RULES}}),
        )
        .await;
    assert_eq!(server.next("textDocument/publishDiagnostics").await["version"], 5);
    let stale = json!({
        "textDocument": {"uri": uri, "version": 4},
        "contentChanges": [{"text": "garbage {"}],
    });
    server.notify("textDocument/didChange", stale).await;
    let symbols = server
        .request(
            "textDocument/documentSymbol",
            json!({"textDocument": {"uri": uri}}),
        )
        .await;
    let names: Vec<&str> = symbols["result"]
        .as_array()
        .unwrap()
        .iter()
        .map(|s| s["name"].as_str().unwrap())
        .collect();
    assert_eq!(
        names,
        ["std::formats::NF", "block", "pattern", "layout"],
        "version 5 is kept"
    );
}

#[tokio::test]
async fn settings_associate_a_model_for_preview_and_wall_diagnostics() {
    let model = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../tests/compile/error_opening_center_without_openings/elem.json"
    );
    let dir = std::env::temp_dir().join(format!("asm-lsp-in-process-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("rules.asm");
    std::fs::write(&path, RULES).unwrap();
    let uri = format!("file://{}", path.display());
    let mut server = InProcess::start(Value::Null).await;
    server
        .notify(
            "textDocument/didOpen",
            json!({"textDocument": {"uri": uri, "languageId": "asmrep", "version": 1, "text": RULES}}),
        )
        .await;
    assert_eq!(
        server.next("textDocument/publishDiagnostics").await["diagnostics"],
        json!([])
    );
    let preview = server
        .request("asmrep/preview", json!({"textDocument": {"uri": uri}}))
        .await;
    assert!(preview["result"]["message"]
        .as_str()
        .unwrap()
        .starts_with("no model is associated"));

    server
        .notify(
            "workspace/didChangeConfiguration",
            json!({"settings": {"preview": {"model": model, "wall": ""}}}),
        )
        .await;
    let published = server.next("textDocument/publishDiagnostics").await;
    let diagnostic = &published["diagnostics"][0];
    assert_eq!(diagnostic["source"], "asmrep compile");
    assert_eq!(diagnostic["severity"], 1);
    assert_eq!(
        diagnostic["range"]["start"]["line"], 7,
        "at `align = opening_center`"
    );
    let preview = server
        .request("asmrep/preview", json!({"textDocument": {"uri": uri}}))
        .await;
    assert!(
        preview["result"]["message"]
            .as_str()
            .unwrap()
            .starts_with("wall "),
        "{preview}"
    );
    let _ = std::fs::remove_dir_all(dir);
}

#[tokio::test]
async fn an_edit_re_analyses_the_documents_importing_it_and_no_others() {
    let folder = Folder::new("importers");
    let lib = folder.write("lib.asm", LIBRARY);
    let main = folder.write("main.asm", IMPORTING);
    let other = folder.write("other.asm", RULES);
    let mut server = InProcess::start(Value::Null).await;
    for (uri, text) in [(&lib, LIBRARY), (&main, IMPORTING), (&other, RULES)] {
        server.open(uri, 1, text).await;
    }
    let first = server.until("textDocument/publishDiagnostics", |_| true).await;
    let mut published = first;
    while ["lib.asm", "main.asm", "other.asm"]
        .iter()
        .any(|f| !published.iter().any(|p| p["uri"].as_str().unwrap().ends_with(f)))
    {
        published.extend(server.until("textDocument/publishDiagnostics", |_| true).await);
    }
    assert!(
        published.iter().all(|p| p["diagnostics"] == json!([])),
        "{published:?}"
    );

    // The library breaks: its importer says so; the unrelated document is not re-checked.
    server
        .change(&lib, 2, "asmrep 1\npattern p {\n    bond = stak\n}\n")
        .await;
    let published = server
        .until("textDocument/publishDiagnostics", |p| {
            p["uri"] == main.as_str() && p["diagnostics"] != json!([])
        })
        .await;
    let of_main = published.last().unwrap();
    assert_eq!(of_main["version"], 1, "its own text did not change");
    assert_eq!(of_main["diagnostics"][0]["code"], "E0111", "{of_main}");
    server.change(&other, 2, RULES).await;
    let published_later = server
        .until("textDocument/publishDiagnostics", |p| p["uri"] == other.as_str())
        .await;
    let all: Vec<Value> = published.into_iter().chain(published_later).collect();
    let versions: Vec<&Value> = published_for(&all, &other).map(|p| &p["version"]).collect();
    assert_eq!(versions, [&json!(2)], "other.asm only for its own edit");
    assert_eq!(
        published_for(&all, &lib).count(),
        1,
        "lib.asm once, for version 2"
    );
}

#[tokio::test]
async fn a_burst_of_edits_publishes_only_for_its_last_version() {
    let folder = Folder::new("burst");
    folder.pipe("lib.asm");
    let main = folder.write("main.asm", IMPORTING);
    let mut server = InProcess::start(Value::Null).await;
    // The analysis of version 1 waits for its import; another document's analysis and
    // publication mean the first has started meanwhile.
    server.open(&main, 1, IMPORTING).await;
    server.open("untitled:other.asm", 1, RULES).await;
    server
        .until("textDocument/publishDiagnostics", |p| {
            p["uri"] == "untitled:other.asm"
        })
        .await;
    // The edits drop the import, so no later analysis waits.
    for version in 2..=5 {
        let text = format!("{RULES}# edit {version}\n");
        server.change(&main, version, &text).await;
    }
    folder.serve("lib.asm", LIBRARY);
    let published = server
        .until("textDocument/publishDiagnostics", |p| p["uri"] == main.as_str())
        .await;
    let first = published.last().unwrap();
    assert_eq!(first["version"], 5, "the first publication is the last version's");
    assert_eq!(first["diagnostics"], json!([]));
}

#[tokio::test]
async fn a_slow_analysis_does_not_hold_up_other_documents() {
    let folder = Folder::new("slow");
    folder.pipe("lib.asm");
    let slow = folder.write("main.asm", IMPORTING);
    let mut server = InProcess::start(Value::Null).await;
    server.open(&slow, 1, IMPORTING).await;
    // While main.asm's analysis waits for its import (nothing writes it yet), another
    // document is analysed and answered.
    server.open("untitled:other.asm", 1, RULES).await;
    let published = server
        .until("textDocument/publishDiagnostics", |p| {
            p["uri"] == "untitled:other.asm"
        })
        .await;
    assert!(published_for(&published, &slow).next().is_none());
    let symbols = server
        .request(
            "textDocument/documentSymbol",
            json!({"textDocument": {"uri": "untitled:other.asm"}}),
        )
        .await;
    assert_eq!(symbols["result"][1]["name"], "block", "{symbols}");
    folder.serve("lib.asm", LIBRARY);
    let published = server
        .until("textDocument/publishDiagnostics", |p| p["uri"] == slow.as_str())
        .await;
    assert_eq!(published.last().unwrap()["diagnostics"], json!([]));
}
