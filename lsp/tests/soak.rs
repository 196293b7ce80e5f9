//! A soak test with the real binary over stdio: a long session of random edits (whole-text
//! changes, so every state is known here), requests of every kind at random positions, and
//! malformed messages among them. Every request is answered (the harness gives each 20 s),
//! every malformed message gets its error, and the session ends with `shutdown` and exit code 0.
//! The random sequence is seeded, so a failure replays.

mod support;

use serde_json::{json, Value};
use support::{scratch, Client};

/// A small deterministic generator (xorshift): the sequence is the same on every run.
struct Random(u64);

impl Random {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
}

const PIECES: &[&str] = &[
    "block {\n    size = 240 mm x 115 mm x 71 mm\n}\n",
    "pattern {\n    bond = running\n    offset = 1/2\n    head_joint = 10 mm\n    bed_joint = 12 mm\n}\n",
    "layout {\n    align = wall_center\n    anchor = unit_center\n}\n",
    "use std::formats::NF\n",
    "}}}{{",
    "offset = 7/0\n",
    "head_joint = -3 mm\n",
    "\"unterminated\n",
    "é🧱\r",
    "lintel { courses = 2 }\n",
    "# a comment\n",
];

const REQUESTS: &[&str] = &[
    "textDocument/hover",
    "textDocument/completion",
    "textDocument/definition",
    "textDocument/documentSymbol",
    "textDocument/semanticTokens/full",
    "textDocument/formatting",
    "textDocument/foldingRange",
    "textDocument/inlayHint",
    "textDocument/codeAction",
];

const MALFORMED: &[&[u8]] = &[
    b"Content-Length: 9\r\n\r\n{not json",
    b"Content-Length: 2\r\n\r\n[]",
    b"Content-Length: x\r\n\r\n",
];

#[test]
fn a_long_random_session_is_answered_throughout_and_ends_cleanly() {
    let dir = scratch("soak");
    let mut client = Client::start(&dir.join(".cache"));
    client.initialize(&dir, Value::Null);
    let uri = "untitled:soak.asm";
    let mut text = String::from("asmrep 1\n");
    client.notify(
        "textDocument/didOpen",
        json!({"textDocument": {"uri": uri, "languageId": "asmrep", "version": 1, "text": text}}),
    );
    let mut random = Random(0x5eed_a5a5_1217);
    let (mut version, mut answered, mut refused) = (1, 0, 0);
    for _ in 0..400 {
        match random.below(10) {
            // An edit: a piece inserted at a random character, or a stretch removed.
            0..=3 => {
                let chars: Vec<char> = text.chars().collect();
                let at = random.below(chars.len() + 1);
                if random.below(4) == 0 && !chars.is_empty() {
                    let to = (at + random.below(40)).min(chars.len());
                    text = chars[..at.min(to)].iter().chain(&chars[to..]).collect();
                } else {
                    let piece = PIECES[random.below(PIECES.len())];
                    text = chars[..at].iter().collect::<String>()
                        + piece
                        + &chars[at..].iter().collect::<String>();
                }
                version += 1;
                client.notify(
                    "textDocument/didChange",
                    json!({"textDocument": {"uri": uri, "version": version}, "contentChanges": [{"text": text}]}),
                );
            }
            // A malformed message, answered with an error that names no request.
            4 => {
                client.send_raw(MALFORMED[random.below(MALFORMED.len())]);
                let error = client.wait_for(|m| m["id"].is_null() && m.get("error").is_some());
                assert!(error["error"]["code"].as_i64().is_some(), "{error}");
                refused += 1;
            }
            // A request at a random position (past the end of the text too).
            _ => {
                let method = REQUESTS[random.below(REQUESTS.len())];
                let lines = text.split('\n').count() as u64;
                let position = json!({"line": random.next() % (lines + 2), "character": random.next() % 90});
                let params = json!({
                    "textDocument": {"uri": uri},
                    "position": position,
                    "range": {"start": {"line": 0, "character": 0}, "end": position},
                    "options": {"tabSize": 4, "insertSpaces": true},
                    "context": {"diagnostics": []},
                });
                let answer = client.request(method, params);
                // An answer, never the server's internal error.
                assert_ne!(answer["error"]["code"], json!(-32603), "{method}: {answer}");
                answered += 1;
            }
        }
    }
    assert!(
        answered > 100 && refused > 20,
        "{answered} requests, {refused} malformed"
    );
    assert_eq!(client.shutdown(), Some(0), "still alive, and it ends cleanly");
}
