//! The stdio transport, guarded: every message from the client is framed and parsed here before
//! the server sees it, so that a malformed one (not JSON, a batch, no or a wrong
//! `Content-Length`) gets its JSON-RPC error and the session goes on. tower-lsp-server answers
//! the first such message and then ends the session.
//!
//! The server's own output is re-framed and written by the same writer as these errors, so the
//! two never interleave inside a message.

use crate::server::Backend;
use std::sync::Arc;
use tokio::io::{AsyncBufReadExt, AsyncRead, AsyncReadExt, AsyncWrite, AsyncWriteExt, BufReader};
use tokio::sync::mpsc::{unbounded_channel, UnboundedSender};
use tower_lsp_server::{ClientSocket, LspService, Server};

/// The pipe into the server: the client's messages are small.
const PIPE: usize = 1 << 16;
/// The longest header line read; a longer one is not a header.
const MAX_HEADER_LINE: u64 = 4096;
/// The largest message passed on (a document of this size is past every editor's limit).
const MAX_MESSAGE: usize = 64 << 20;
/// JSON-RPC's codes for a body that is not JSON, and one that is not a request object.
const PARSE_ERROR: i64 = -32700;
const INVALID_REQUEST: i64 = -32600;

/// Serves `service` over `input` and `output` until `exit` or the end of the input.
pub async fn serve(
    input: impl AsyncRead + Unpin,
    mut output: impl AsyncWrite + Unpin,
    service: LspService<Backend>,
    socket: ClientSocket,
) {
    // The answers the handlers write as JSON themselves are put in place on the way out.
    let prepared = Arc::clone(service.inner().prepared());
    prepared.enable();
    let (to_server, server_input) = tokio::io::duplex(PIPE);
    // The server writes an answer whole (a 2,000-line file's symbols are about a megabyte): a
    // pipe that takes it in one write spares the two tasks a switch for every 64 KB.
    let (server_output, from_server) = tokio::io::duplex(MAX_MESSAGE);
    let (frames, mut outgoing) = unbounded_channel::<Vec<u8>>();
    let server = Server::new(server_input, server_output, socket).serve(service);
    let client_to_server = forward_client(input, to_server, frames.clone());
    let server_to_client = async move {
        let mut from_server = BufReader::with_capacity(PIPE, from_server);
        while let Some(Frame::Message(body)) = read_frame(&mut from_server).await {
            let body = prepared.splice(&body).unwrap_or(body);
            if frames.send(framed(&body)).is_err() {
                break;
            }
        }
    };
    let write = async move {
        while let Some(frame) = outgoing.recv().await {
            if output.write_all(&frame).await.is_err() || output.flush().await.is_err() {
                break;
            }
        }
    };
    let run = async move {
        tokio::pin!(server);
        // After `exit` the client's input is not read again; at its end, the server finishes
        // what it has.
        tokio::select! {
            () = &mut server => {}
            () = client_to_server => (&mut server).await,
        }
    };
    tokio::join!(run, server_to_client, write);
}

/// What one read of the framing gives.
enum Frame {
    Message(Vec<u8>),
    /// Headers without a usable `Content-Length`, or a body over the limit: skipped.
    Malformed(String),
}

/// Passes the client's well-formed messages on to the server, answering the others.
async fn forward_client(
    input: impl AsyncRead + Unpin,
    mut to_server: impl AsyncWrite + Unpin,
    frames: UnboundedSender<Vec<u8>>,
) {
    let mut input = BufReader::new(input);
    while let Some(frame) = read_frame(&mut input).await {
        let refusal = match frame {
            Frame::Malformed(why) => Some((PARSE_ERROR, why)),
            Frame::Message(body) => match serde_json::from_slice::<serde_json::Value>(&body) {
                Ok(serde_json::Value::Object(_)) => {
                    if to_server.write_all(&framed(&body)).await.is_err() {
                        return;
                    }
                    None
                }
                Ok(serde_json::Value::Array(_)) => Some((
                    INVALID_REQUEST,
                    "a batch: the Language Server Protocol sends one message at a time".into(),
                )),
                Ok(_) => Some((INVALID_REQUEST, "not a JSON-RPC message object".into())),
                Err(e) => Some((PARSE_ERROR, format!("not JSON: {e}"))),
            },
        };
        if let Some((code, message)) = refusal {
            let error = serde_json::json!({
                "jsonrpc": "2.0",
                "id": null,
                "error": {"code": code, "message": message},
            });
            if frames.send(framed(error.to_string().as_bytes())).is_err() {
                return;
            }
        }
    }
}

/// The next message of `input`, `None` at its end. Headers are read up to the blank line; a
/// `Content-Length` that is missing or not a number makes the headers malformed.
async fn read_frame(input: &mut (impl AsyncBufReadExt + Unpin)) -> Option<Frame> {
    let mut length: Option<Result<usize, String>> = None;
    let mut line = Vec::new();
    loop {
        line.clear();
        let read = (&mut *input)
            .take(MAX_HEADER_LINE)
            .read_until(b'\n', &mut line)
            .await
            .ok()?;
        if read == 0 {
            return None;
        }
        let text = String::from_utf8_lossy(&line);
        let text = text.trim_end_matches(['\r', '\n']);
        // After a body shorter than its Content-Length said, the rest of the next message's
        // body runs into its successor's header: resynchronise there.
        let text = match text.to_ascii_lowercase().find("content-length:") {
            Some(at) if at > 0 => &text[at..],
            _ => text,
        };
        if text.is_empty() {
            // A blank line before any header is noise between messages.
            match length.take() {
                None => continue,
                Some(length) => break Some(body(input, length).await?),
            }
        }
        if let Some((name, value)) = text.split_once(':') {
            if name.trim().eq_ignore_ascii_case("content-length") {
                length = Some(
                    value
                        .trim()
                        .parse()
                        .map_err(|_| format!("Content-Length `{}` is not a byte count", value.trim())),
                );
            }
        } else if length.is_none() {
            length = Some(Err(format!("`{}` is not a header", short(text))));
        }
    }
}

/// The body of `length` bytes after the headers, or why it is skipped.
async fn body(input: &mut (impl AsyncBufReadExt + Unpin), length: Result<usize, String>) -> Option<Frame> {
    let length = match length {
        Ok(length) => length,
        Err(why) => return Some(Frame::Malformed(why)),
    };
    if length > MAX_MESSAGE {
        let skipped = tokio::io::copy(&mut (&mut *input).take(length as u64), &mut tokio::io::sink())
            .await
            .ok()?;
        return (skipped == length as u64).then(|| {
            Frame::Malformed(format!(
                "a message of {length} bytes, over the limit of {MAX_MESSAGE}"
            ))
        });
    }
    let mut body = vec![0; length];
    input.read_exact(&mut body).await.ok()?;
    Some(Frame::Message(body))
}

fn framed(body: &[u8]) -> Vec<u8> {
    let mut frame = format!("Content-Length: {}\r\n\r\n", body.len()).into_bytes();
    frame.extend_from_slice(body);
    frame
}

/// The start of a long line, for a message.
fn short(text: &str) -> &str {
    match text.char_indices().nth(60) {
        Some((at, _)) => &text[..at],
        None => text,
    }
}
