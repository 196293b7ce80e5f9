//! Malformed messages, with the real binary over stdio: each gets its JSON-RPC error and the
//! session goes on (issue 17: the server used to answer the first and exit).

mod support;

use serde_json::{json, Value};
use support::{scratch, Client};

fn framed(body: &str) -> Vec<u8> {
    format!("Content-Length: {}\r\n\r\n{body}", body.len()).into_bytes()
}

#[test]
fn each_malformed_message_gets_its_error_and_the_session_goes_on() {
    let dir = scratch("malformed");
    let mut client = Client::start(&dir.join(".cache"));
    let cases: [(Vec<u8>, i64, &str); 5] = [
        (framed("{not json"), -32700, "not JSON"),
        (
            framed(r#"[{"jsonrpc": "2.0", "id": 7, "method": "initialize"}]"#),
            -32600,
            "a batch",
        ),
        (framed("42"), -32600, "not a JSON-RPC message"),
        (b"no header here\r\n\r\n".to_vec(), -32700, "is not a header"),
        (
            b"Content-Length: many\r\n\r\n".to_vec(),
            -32700,
            "is not a byte count",
        ),
    ];
    for (bytes, code, says) in &cases {
        client.send_raw(bytes);
        let error = client.wait_for(|m| m["id"].is_null() && m.get("error").is_some());
        assert_eq!(error["error"]["code"], *code, "{error}");
        let message = error["error"]["message"].as_str().unwrap_or_default();
        assert!(message.contains(says), "{message}");
    }
    // A body shorter than its Content-Length says swallows what follows; the stream recovers
    // at the next message's headers.
    client.send_raw(b"Content-Length: 60\r\n\r\n{\"jsonrpc\": \"2.0\"}");
    client.send_raw(&framed(r#"{"jsonrpc": "2.0", "method": "$/noise"}"#));
    client.wait_for(|m| m["id"].is_null() && m["error"]["code"] == -32700);
    // Still serving: the session starts and ends as usual (`shutdown` answered, exit code 0).
    let capabilities = client.initialize(&dir, Value::Null);
    assert!(
        capabilities["capabilities"]["hoverProvider"] == json!(true),
        "{capabilities}"
    );
    assert_eq!(client.shutdown(), Some(0));
}
