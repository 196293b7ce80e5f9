//! The server driven in process through tower-lsp-server's service: the panic guard, stale
//! versions, and settings that associate a model (the feature functions have their own unit
//! tests; the stdio harness `tests/lsp.rs` runs whole sessions against the binary).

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
        loop {
            let message = tokio::time::timeout(Duration::from_secs(20), self.from_server.recv())
                .await
                .expect("the server sends within 20 s")
                .expect("the server is running");
            if message.method() == method {
                return message.params().cloned().unwrap_or(Value::Null);
            }
        }
    }
}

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
