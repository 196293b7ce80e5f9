//! The protocol's end of a session, with the real binary: `exit` after `shutdown` ends the
//! process with code 0, `exit` alone with 1; requests after `shutdown` are refused.

mod support;

use serde_json::{json, Value};
use support::{scratch, Client};

#[test]
fn exit_after_shutdown_is_success_and_exit_alone_is_failure() {
    let dir = scratch("exit");
    let mut client = Client::start(&dir.join(".cache"));
    client.initialize(&dir, Value::Null);
    assert_eq!(client.shutdown(), Some(0));

    let mut client = Client::start(&dir.join(".cache"));
    client.initialize(&dir, Value::Null);
    assert_eq!(client.exit(), Some(1));

    let mut client = Client::start(&dir.join(".cache"));
    client.initialize(&dir, Value::Null);
    assert_eq!(client.request("shutdown", Value::Null), Value::Null);
    let refused = client.request(
        "textDocument/documentSymbol",
        json!({"textDocument": {"uri": "untitled:x"}}),
    );
    assert_eq!(
        refused["error"]["code"], -32600,
        "an invalid request after shutdown: {refused}"
    );
    assert_eq!(client.exit(), Some(0));
    let _ = std::fs::remove_dir_all(dir);
}
