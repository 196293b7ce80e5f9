//! Large answers serialised once, straight to JSON. tower-lsp-server turns every answer into a
//! `serde_json::Value` before it writes it: for a 2,000-line file's outline that is some
//! 70,000 small maps and strings, three times the time of writing the same answer directly
//! (1.7 ms against 0.5 ms), and what put `documentSymbol` over its 5 ms budget. So, where the
//! guarded transport ([`crate::transport`]) carries the session, the handler writes the answer's
//! JSON itself, stashes it here, and answers tower-lsp-server with a one-symbol outline whose
//! name is a marker; the transport, seeing that answer go out, puts the stashed JSON in its
//! place. In-process sessions (tests without the transport) get the ordinary answer.
//!
//! A marker names this process's nonce (random, so no document or client can forge one) and
//! the stash's key. An answer never sent (its request cancelled) stays stashed until
//! [`KEPT`] newer ones push it out.

use std::collections::hash_map::RandomState;
use std::collections::VecDeque;
use std::hash::BuildHasher;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::Mutex;

/// How many stashed answers are kept: far more than requests in flight at once.
const KEPT: usize = 64;
/// A frame carrying a marker is a marker's answer: anything longer is not.
const MARKER_FRAME_MAX: usize = 1024;
const PREFIX: &str = "\u{0}asm-lsp prepared answer ";

#[derive(Debug)]
pub struct Prepared {
    /// Set by the transport: only it puts the answers in place.
    enabled: AtomicBool,
    nonce: String,
    /// [`PREFIX`] as JSON writes it inside a string, to look for in an answer's bytes.
    written_prefix: String,
    next: AtomicU64,
    answers: Mutex<VecDeque<(u64, Vec<u8>)>>,
}

impl Default for Prepared {
    fn default() -> Self {
        Prepared {
            enabled: AtomicBool::new(false),
            nonce: format!("{:016x}", RandomState::new().hash_one(std::process::id())),
            written_prefix: PREFIX.replace('\u{0}', "\\u0000"),
            next: AtomicU64::new(0),
            answers: Mutex::new(VecDeque::new()),
        }
    }
}

impl Prepared {
    /// The transport will splice stashed answers in from now on.
    pub fn enable(&self) {
        self.enabled.store(true, Ordering::SeqCst);
    }

    pub fn enabled(&self) -> bool {
        self.enabled.load(Ordering::SeqCst)
    }

    /// Stashes `json`, the `result` of an answer, and returns the marker to answer with.
    pub fn stash(&self, json: Vec<u8>) -> String {
        let key = self.next.fetch_add(1, Ordering::SeqCst);
        let mut answers = self.answers.lock().unwrap_or_else(|e| e.into_inner());
        if answers.len() == KEPT {
            answers.pop_front();
        }
        answers.push_back((key, json));
        format!("{PREFIX}{} {key}", self.nonce)
    }

    /// `body` (an answer the server writes) with the stashed JSON as its `result`, where its
    /// result carries one of this process's markers; `None` for every other message.
    pub fn splice(&self, body: &[u8]) -> Option<Vec<u8>> {
        if body.len() > MARKER_FRAME_MAX || !self.enabled() {
            return None;
        }
        let text = std::str::from_utf8(body).ok()?;
        // A look for the marker as JSON writes it first: most short messages have none.
        if !text.contains(&self.written_prefix) {
            return None;
        }
        let message: serde_json::Value = serde_json::from_str(text).ok()?;
        let marker = message["result"][0]["name"].as_str()?;
        let key: u64 = marker
            .strip_prefix(PREFIX)?
            .strip_prefix(&self.nonce)?
            .trim()
            .parse()
            .ok()?;
        let json = {
            let mut answers = self.answers.lock().unwrap_or_else(|e| e.into_inner());
            let at = answers.iter().position(|(k, _)| *k == key)?;
            answers.remove(at)?.1
        };
        let mut out = Vec::with_capacity(json.len() + 64);
        out.extend_from_slice(b"{\"jsonrpc\":\"2.0\",\"result\":");
        out.extend_from_slice(&json);
        out.extend_from_slice(b",\"id\":");
        out.extend_from_slice(serde_json::to_string(&message["id"]).ok()?.as_bytes());
        out.push(b'}');
        Some(out)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn answer(id: i64, name: &str) -> Vec<u8> {
        serde_json::to_vec(
            &serde_json::json!({"jsonrpc": "2.0", "result": [{"name": name, "kind": 1}], "id": id}),
        )
        .unwrap()
    }

    #[test]
    fn a_marked_answer_gets_the_stashed_json_and_nothing_else_is_touched() {
        let prepared = Prepared::default();
        prepared.enable();
        let marker = prepared.stash(br#"[{"name":"block"}]"#.to_vec());
        let spliced = prepared.splice(&answer(7, &marker)).unwrap();
        let value: serde_json::Value = serde_json::from_slice(&spliced).unwrap();
        assert_eq!(
            value,
            serde_json::json!({"jsonrpc": "2.0", "result": [{"name": "block"}], "id": 7})
        );
        // Once only; and other answers, a forged nonce or a marker never stashed pass as they are.
        assert_eq!(prepared.splice(&answer(7, &marker)), None);
        assert_eq!(prepared.splice(&answer(8, "block")), None);
        let forged = format!("{PREFIX}0000000000000000 0");
        assert_eq!(prepared.splice(&answer(9, &forged)), None);
    }

    #[test]
    fn the_prefix_looked_for_is_the_one_json_writes() {
        let written = serde_json::to_string(PREFIX).unwrap();
        assert_eq!(Prepared::default().written_prefix, written[1..written.len() - 1]);
    }

    #[test]
    fn without_the_transport_nothing_is_spliced_and_old_answers_are_let_go() {
        let prepared = Prepared::default();
        let marker = prepared.stash(b"[]".to_vec());
        assert_eq!(prepared.splice(&answer(1, &marker)), None);
        prepared.enable();
        for _ in 0..KEPT {
            prepared.stash(b"[]".to_vec());
        }
        assert_eq!(
            prepared.splice(&answer(1, &marker)),
            None,
            "pushed out by newer ones"
        );
        assert_eq!(prepared.answers.lock().unwrap().len(), KEPT);
    }
}
