//! Thousands of random edits — insertions, deletions, unicode, pasted garbage and pieces of
//! other rule files, some at positions past the end — sent to the real `asm-lsp` binary, with
//! requests of every kind in between. The server must never crash, must answer every request
//! without an internal error (a caught panic is still a bug), and must publish diagnostics for
//! the last version. Bounded: a fixed number of edits from a fixed seed, and a deadline.

mod support;

use serde_json::{json, Value};
use std::time::{Duration, Instant};
use support::{file_uri, scratch, Client};

const EDITS: usize = 3000;
const DEADLINE: Duration = Duration::from_secs(120);

/// xorshift64*: reproducible without a dependency.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }

    fn pick<'a>(&mut self, items: &[&'a str]) -> &'a str {
        items[self.below(items.len())]
    }
}

const PIECES: &[&str] = &[
    "{",
    "}",
    "=",
    "\n",
    " ",
    "..",
    "::",
    "x",
    "×",
    "\"",
    "#",
    "use ",
    "with ",
    "std::",
    "std::formats::NF",
    "block",
    "pattern",
    "layout",
    "edge",
    "bond = running",
    "offset = 1/2",
    "head_joint = 10 mm",
    "7-5/8 in",
    "1/0",
    "-3",
    "99999999999999999999999999999999999999999",
    "🧱",
    "ß",
    "é",
    "\u{200b}",
    "\r\n",
    "\t",
    "\\",
    "\u{0}",
    "mm",
    "in",
    "unit = NF",
    "align = opening_center",
    "opening = \"W1\"",
    "use \"common.asm\"",
    "use \"../../../etc/passwd\"",
    "pattern p = p with { }",
    "{{{{",
    "}}}}",
];

/// The UTF-16 position of byte `offset` (on a character boundary).
fn position(text: &str, offset: usize) -> (usize, usize) {
    let before = &text[..offset];
    let line = before.matches('\n').count();
    let start = before.rfind('\n').map_or(0, |i| i + 1);
    (line, text[start..offset].encode_utf16().count())
}

fn boundary(text: &str, rng: &mut Rng) -> usize {
    let mut at = rng.below(text.len() + 1);
    while !text.is_char_boundary(at) {
        at -= 1;
    }
    at
}

fn lsp_position((line, character): (usize, usize)) -> Value {
    json!({"line": line, "character": character})
}

#[test]
fn random_edits_never_crash_the_server() {
    let examples = concat!(env!("CARGO_MANIFEST_DIR"), "/../examples");
    let mut pastes: Vec<String> = std::fs::read_dir(examples)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|path| path.is_file())
        .map(|path| std::fs::read_to_string(path).unwrap())
        .collect();
    pastes.sort();
    let dir = scratch("fuzz");
    let path = dir.join("fuzz.asm");
    let uri = file_uri(&path);
    let mut text = pastes[0].clone();
    std::fs::write(&path, &text).unwrap();

    let mut client = Client::start(&dir.join(".cache"));
    client.initialize(&dir, Value::Null);
    client.notify(
        "textDocument/didOpen",
        json!({"textDocument": {"uri": uri, "languageId": "asmrep", "version": 1, "text": text}}),
    );
    let mut rng = Rng(0x5eed_a5a5_0bad_cafe);
    let started = Instant::now();
    let mut version = 1;
    for edit in 0..EDITS {
        assert!(
            started.elapsed() < DEADLINE,
            "only {edit} edits within {DEADLINE:?}"
        );
        let start = boundary(&text, &mut rng);
        let end = match rng.below(3) {
            0 => start,
            _ => {
                let end = (start + rng.below(40)).min(text.len());
                (end..=text.len()).find(|&e| text.is_char_boundary(e)).unwrap()
            }
        };
        let inserted: String = match rng.below(10) {
            0 => {
                let paste = &pastes[rng.below(pastes.len())];
                let from = boundary(paste, &mut rng);
                paste[from..].chars().take(rng.below(200)).collect()
            }
            1 => (0..rng.below(8))
                .map(|_| char::from_u32(rng.below(0x2_0000) as u32).unwrap_or('?'))
                .collect(),
            2 => String::new(),
            _ => (0..1 + rng.below(3)).map(|_| rng.pick(PIECES)).collect(),
        };
        let (from, to) = (position(&text, start), position(&text, end));
        // Now and then a range past the end of the text, which the server must clamp.
        let to = if rng.below(50) == 0 {
            (to.0 + 1000, to.1 + 5)
        } else {
            to
        };
        let applied_end = if to.0 > 1000 { text.len() } else { end };
        text.replace_range(start..applied_end, &inserted);
        version += 1;
        client.notify(
            "textDocument/didChange",
            json!({
                "textDocument": {"uri": uri, "version": version},
                "contentChanges": [{"range": {"start": lsp_position(from), "end": lsp_position(to)}, "text": inserted}],
            }),
        );
        if edit % 25 == 0 {
            let at = lsp_position(position(&text, boundary(&text, &mut rng)));
            let document = json!({"uri": uri});
            let end = lsp_position(position(&text, text.len()));
            let requests = [
                (
                    "textDocument/hover",
                    json!({"textDocument": document, "position": at}),
                ),
                (
                    "textDocument/completion",
                    json!({"textDocument": document, "position": at}),
                ),
                (
                    "textDocument/definition",
                    json!({"textDocument": document, "position": at}),
                ),
                (
                    "textDocument/references",
                    json!({"textDocument": document, "position": at, "context": {"includeDeclaration": true}}),
                ),
                (
                    "textDocument/prepareRename",
                    json!({"textDocument": document, "position": at}),
                ),
                ("textDocument/documentSymbol", json!({"textDocument": document})),
                ("textDocument/foldingRange", json!({"textDocument": document})),
                (
                    "textDocument/semanticTokens/full",
                    json!({"textDocument": document}),
                ),
                (
                    "textDocument/inlayHint",
                    json!({"textDocument": document, "range": {"start": lsp_position((0, 0)), "end": end}}),
                ),
                (
                    "textDocument/formatting",
                    json!({"textDocument": document, "options": {"tabSize": 4, "insertSpaces": true}}),
                ),
                (
                    "textDocument/codeAction",
                    json!({"textDocument": document, "range": {"start": at, "end": at}, "context": {"diagnostics": []}}),
                ),
                ("asmrep/preview", json!({"textDocument": document})),
            ];
            let (method, params) = &requests[(edit / 25) % requests.len()];
            let answer = client.request(method, params.clone());
            assert!(
                answer.get("error").is_none_or(|e| e["code"] != -32603),
                "{method} after edit {edit} answered an internal error: {answer}\n--- text ---\n{text}"
            );
        }
    }
    // The last version is analysed and published, so the server has kept up, and it is the
    // text we have: a copy opened afresh gets the same diagnostics.
    let diagnostics = client.diagnostics(&uri, version);
    let copy = file_uri(&dir.join("copy.asm"));
    client.notify(
        "textDocument/didOpen",
        json!({"textDocument": {"uri": copy, "languageId": "asmrep", "version": 1, "text": text}}),
    );
    let of_copy = client.diagnostics(&copy, 1).to_string().replace(&copy, &uri);
    assert_eq!(
        of_copy,
        diagnostics.to_string(),
        "the server's text differs from ours"
    );
    let panics: Vec<&Value> = client
        .notifications
        .iter()
        .filter(|m| {
            m["method"] == "window/logMessage"
                && m["params"]["message"]
                    .as_str()
                    .is_some_and(|t| t.contains("internal error"))
        })
        .collect();
    assert!(panics.is_empty(), "caught panics: {panics:?}");
    assert_eq!(client.shutdown(), Some(0));
    let _ = std::fs::remove_dir_all(dir);
}
