//! Every request as an editor sends it, over stdio to the real `asm-lsp` binary, on a generated
//! 2,000-line rule file: the time from the request's last byte written to its answer read, at
//! random positions (seeded), `REQUESTS` times per method. Target: p99 ≤ 5 ms for every
//! method. Prints p50, p95, p99 and the maximum per method; fails (exit 1) over the target.
//! Run: `cargo bench -p asm-lsp --bench stdio`.

mod common;

use serde_json::{json, Value};
use std::io::{BufRead, BufReader, Read, Write};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const REQUESTS: usize = 300;
const TARGET: Duration = Duration::from_millis(5);

const METHODS: &[&str] = &[
    "textDocument/hover",
    "textDocument/completion",
    "textDocument/definition",
    "textDocument/references",
    "textDocument/documentSymbol",
    "textDocument/semanticTokens/full",
    "textDocument/foldingRange",
    "textDocument/inlayHint",
    "textDocument/codeAction",
    "textDocument/formatting",
];

struct Server {
    input: std::process::ChildStdin,
    output: BufReader<std::process::ChildStdout>,
    next_id: i64,
}

impl Server {
    fn send(&mut self, message: &Value) {
        let body = message.to_string();
        write!(self.input, "Content-Length: {}\r\n\r\n{body}", body.len()).unwrap();
        self.input.flush().unwrap();
    }

    /// The next message's body, as bytes: what the server sent, before the client parses it.
    fn read_body(&mut self) -> Vec<u8> {
        let mut length = 0;
        loop {
            let mut line = String::new();
            self.output.read_line(&mut line).unwrap();
            let line = line.trim_end();
            if line.is_empty() {
                break;
            }
            if let Some(n) = line.strip_prefix("Content-Length: ") {
                length = n.parse().unwrap();
            }
        }
        let mut body = vec![0; length];
        self.output.read_exact(&mut body).unwrap();
        body
    }

    /// The request's answer, and how long it took until its last byte was read (the client's
    /// parsing of a large answer is the client's time, not the server's); notifications on the
    /// way are dropped.
    fn request(&mut self, method: &str, params: Value) -> (Value, Duration) {
        let id = self.next_id;
        self.next_id += 1;
        let message = json!({"jsonrpc": "2.0", "id": id, "method": method, "params": params});
        let started = Instant::now();
        self.send(&message);
        loop {
            let body = self.read_body();
            let took = started.elapsed();
            let answer: Value = serde_json::from_slice(&body).unwrap();
            if answer["id"] == json!(id) && answer.get("method").is_none() {
                return (answer, took);
            }
        }
    }
}

fn main() {
    let cache = std::env::temp_dir().join(format!("asm-lsp-stdio-bench-{}", std::process::id()));
    let mut child = Command::new(env!("CARGO_BIN_EXE_asm-lsp"))
        .env("XDG_CACHE_HOME", &cache)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .spawn()
        .expect("asm-lsp starts");
    let mut server = Server {
        input: child.stdin.take().unwrap(),
        output: BufReader::new(child.stdout.take().unwrap()),
        next_id: 1,
    };
    server.request(
        "initialize",
        json!({"processId": null, "rootUri": null, "capabilities": {}}),
    );
    server.send(&json!({"jsonrpc": "2.0", "method": "initialized", "params": {}}));
    let text = common::generated(2000);
    let lines = text.lines().count() as u64;
    let uri = "untitled:bench.asm";
    server.send(&json!({"jsonrpc": "2.0", "method": "textDocument/didOpen",
        "params": {"textDocument": {"uri": uri, "languageId": "asmrep", "version": 1, "text": text}}}));
    // Wait for the analysis: the first answer comes after it.
    server.request(
        "textDocument/documentSymbol",
        json!({"textDocument": {"uri": uri}}),
    );

    let mut seed: u64 = 0x1217_5eed;
    let mut random = move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        seed
    };
    println!(
        "{:<34} {:>9} {:>9} {:>9} {:>9}",
        "method (2,000 lines)", "p50", "p95", "p99", "max"
    );
    let mut over = Vec::new();
    for method in METHODS {
        let mut times: Vec<Duration> = (0..REQUESTS)
            .map(|_| {
                let position = json!({"line": random() % lines, "character": random() % 40});
                // Each method's context, as the protocol types it.
                let context = match *method {
                    "textDocument/completion" => json!({"triggerKind": 1}),
                    "textDocument/references" => json!({"includeDeclaration": true}),
                    _ => json!({"diagnostics": []}),
                };
                let params = json!({
                    "textDocument": {"uri": uri},
                    "position": position,
                    "range": {"start": position, "end": position},
                    "context": context,
                    "options": {"tabSize": 4, "insertSpaces": true},
                });
                let (answer, took) = server.request(method, params);
                assert!(answer.get("error").is_none(), "{method}: {answer}");
                took
            })
            .collect();
        times.sort_unstable();
        let at = |q: f64| times[((times.len() as f64 * q).ceil() as usize).clamp(1, times.len()) - 1];
        let ms = |d: Duration| format!("{:.3} ms", d.as_secs_f64() * 1e3);
        println!(
            "{method:<34} {:>9} {:>9} {:>9} {:>9}",
            ms(at(0.5)),
            ms(at(0.95)),
            ms(at(0.99)),
            ms(at(1.0))
        );
        if at(0.99) > TARGET {
            over.push(*method);
        }
    }
    server.request("shutdown", Value::Null);
    server.send(&json!({"jsonrpc": "2.0", "method": "exit"}));
    let _ = child.wait();
    let _ = std::fs::remove_dir_all(&cache);
    if !over.is_empty() {
        eprintln!("p99 over {TARGET:?}: {over:?}");
        std::process::exit(1);
    }
}
