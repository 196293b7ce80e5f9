//! An OpenAI-compatible chat-completions client: one request shape that OpenAI, Gemini's
//! OpenAI-compatible endpoint, vLLM, llama.cpp's server and Ollama all accept.
//!
//! The endpoint is the API base URL as OpenAI clients take it (`https://api.openai.com/v1`,
//! `http://localhost:11434/v1`); requests go to `{endpoint}/chat/completions`. Temperature is
//! 0. Time-outs bound every call; 429 and 5xx answers are retried with exponential back-off
//! (honouring `Retry-After`). The API key is sent as a bearer token and never printed: it is
//! kept out of `Debug` output and out of every error message.

use serde_json::{json, Value};
use std::fmt;
use std::time::Duration;

/// Where and how to reach the model.
#[derive(Clone)]
pub struct EndpointConfig {
    pub endpoint: String,
    pub model: String,
    pub api_key: Option<String>,
    /// Bound on one whole HTTP call (connect, send, wait, receive).
    pub timeout: Duration,
    /// Further attempts after a 429, a 5xx or a dropped connection.
    pub retries: u32,
    /// The first back-off; each retry doubles it.
    pub backoff: Duration,
    /// The longest single wait, whatever `Retry-After` asks for.
    pub max_backoff: Duration,
}

impl EndpointConfig {
    pub fn new(endpoint: impl Into<String>, model: impl Into<String>, api_key: Option<String>) -> Self {
        EndpointConfig {
            endpoint: endpoint.into(),
            model: model.into(),
            api_key,
            timeout: Duration::from_secs(180),
            retries: 4,
            backoff: Duration::from_millis(500),
            max_backoff: Duration::from_secs(30),
        }
    }

    fn url(&self) -> String {
        format!("{}/chat/completions", self.endpoint.trim_end_matches('/'))
    }
}

impl fmt::Debug for EndpointConfig {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("EndpointConfig")
            .field("endpoint", &self.endpoint)
            .field("model", &self.model)
            .field("api_key", &self.api_key.as_ref().map(|_| "***"))
            .field("timeout", &self.timeout)
            .field("retries", &self.retries)
            .finish()
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Role {
    System,
    User,
    Assistant,
}

#[derive(Debug, Clone, PartialEq)]
pub enum Part {
    Text(String),
    /// An image as a `data:` URL (`data:image/png;base64,…`).
    Image(String),
}

#[derive(Debug, Clone, PartialEq)]
pub struct Message {
    pub role: Role,
    pub parts: Vec<Part>,
}

impl Message {
    pub fn text(role: Role, text: impl Into<String>) -> Self {
        Message {
            role,
            parts: vec![Part::Text(text.into())],
        }
    }

    fn to_json(&self) -> Value {
        let role = match self.role {
            Role::System => "system",
            Role::User => "user",
            Role::Assistant => "assistant",
        };
        // A lone text part is sent as a plain string: some servers accept nothing else.
        let content = match self.parts.as_slice() {
            [Part::Text(text)] => json!(text),
            parts => Value::Array(
                parts
                    .iter()
                    .map(|part| match part {
                        Part::Text(text) => json!({"type": "text", "text": text}),
                        Part::Image(url) => json!({"type": "image_url", "image_url": {"url": url}}),
                    })
                    .collect(),
            ),
        };
        json!({"role": role, "content": content})
    }
}

/// How the answer is constrained.
#[derive(Debug, Clone, PartialEq)]
pub enum ResponseFormat {
    /// Free text.
    Text,
    /// OpenAI structured output: `response_format = {type: json_schema, …}`.
    JsonSchema { name: String, schema: Value },
    /// A GBNF grammar, as llama.cpp's server takes it in the request's `grammar` field.
    Grammar(String),
}

/// Why a model call failed, with what to do about it.
#[derive(Debug, Clone, PartialEq)]
pub enum ModelError {
    /// The server answered with an error status that retrying does not cure (or retries ran out).
    Status {
        status: u16,
        body: String,
        attempts: u32,
    },
    /// No complete answer within the time-out.
    Timeout { attempts: u32 },
    /// The server could not be reached (refused, unknown host, TLS failure).
    Unreachable { detail: String, attempts: u32 },
    /// The server answered 200 with something that is not a chat completion.
    BadResponse(String),
}

impl fmt::Display for ModelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ModelError::Status { status, body, attempts } => {
                write!(f, "the model endpoint answered HTTP {status} (after {attempts} attempt(s)): {body}")?;
                let hint = match status {
                    401 | 403 => "check ASMREP_API_KEY (or --api-key-env)",
                    404 => "check --endpoint: it is the API base URL, e.g. http://localhost:11434/v1, and --model",
                    429 => "the endpoint is rate-limiting; try again later or raise --retries",
                    _ => "see the endpoint's documentation for this status",
                };
                write!(f, "\n  hint: {hint}")
            }
            ModelError::Timeout { attempts } => write!(
                f,
                "the model endpoint did not answer in time ({attempts} attempt(s))\n  hint: raise --timeout, or check that the server is not overloaded"
            ),
            ModelError::Unreachable { detail, attempts } => write!(
                f,
                "cannot reach the model endpoint ({attempts} attempt(s)): {detail}\n  hint: check --endpoint (or ASMREP_ENDPOINT) and that the server is running"
            ),
            ModelError::BadResponse(detail) => write!(
                f,
                "the model endpoint's answer is not a chat completion: {detail}\n  hint: is --endpoint an OpenAI-compatible API base URL?"
            ),
        }
    }
}

impl std::error::Error for ModelError {}

impl ModelError {
    /// The same error with `f` applied to every text in it that came from the endpoint.
    pub fn map_text(self, f: impl Fn(&str) -> String) -> ModelError {
        match self {
            ModelError::Status {
                status,
                body,
                attempts,
            } => ModelError::Status {
                status,
                body: f(&body),
                attempts,
            },
            ModelError::Unreachable { detail, attempts } => ModelError::Unreachable {
                detail: f(&detail),
                attempts,
            },
            ModelError::BadResponse(detail) => ModelError::BadResponse(f(&detail)),
            timeout @ ModelError::Timeout { .. } => timeout,
        }
    }
}

/// Anything that answers chat messages: the HTTP client, or a scripted model in tests.
pub trait ChatModel {
    fn complete(&self, messages: &[Message], format: &ResponseFormat) -> Result<String, ModelError>;
}

/// The request body, separate from sending it so that tests and `--dry-run`s can see it.
pub fn request_body(model: &str, messages: &[Message], format: &ResponseFormat) -> Value {
    let mut body = json!({
        "model": model,
        "temperature": 0,
        "messages": messages.iter().map(Message::to_json).collect::<Vec<_>>(),
    });
    match format {
        ResponseFormat::Text => {}
        ResponseFormat::JsonSchema { name, schema } => {
            body["response_format"] = json!({"type": "json_schema", "json_schema": {"name": name, "schema": schema, "strict": true}});
        }
        ResponseFormat::Grammar(grammar) => body["grammar"] = json!(grammar),
    }
    body
}

/// The text of the first choice of a chat-completions answer.
pub fn answer_text(response: &Value) -> Result<String, ModelError> {
    let message = &response["choices"][0]["message"];
    match &message["content"] {
        Value::String(text) => Ok(text.clone()),
        // Some servers answer with content parts even for text.
        Value::Array(parts) => Ok(parts
            .iter()
            .filter_map(|p| p["text"].as_str())
            .collect::<Vec<_>>()
            .join("")),
        _ if message["refusal"].is_string() => Err(ModelError::BadResponse(format!(
            "the model refused: {}",
            message["refusal"]
        ))),
        _ => Err(ModelError::BadResponse(excerpt(&response.to_string()))),
    }
}

fn excerpt(text: &str) -> String {
    const MAX: usize = 300;
    match text.char_indices().nth(MAX) {
        Some((cut, _)) => format!("{}…", &text[..cut]),
        None => text.to_string(),
    }
}

pub struct HttpChatModel {
    config: EndpointConfig,
    agent: ureq::Agent,
}

impl HttpChatModel {
    pub fn new(config: EndpointConfig) -> Self {
        // ring rather than aws-lc-rs keeps the build free of a large C library; rustls only
        // deprecates it for lacking post-quantum key exchange, which model calls can do without.
        #[allow(deprecated)]
        let crypto = rustls::crypto::ring::default_provider();
        let tls = ureq::tls::TlsConfig::builder()
            .provider(ureq::tls::TlsProvider::Rustls)
            .root_certs(ureq::tls::RootCerts::WebPki)
            .unversioned_rustls_crypto_provider(std::sync::Arc::new(crypto))
            .build();
        let agent = ureq::Agent::config_builder()
            .tls_config(tls)
            .timeout_global(Some(config.timeout))
            .http_status_as_error(false)
            .build()
            .new_agent();
        HttpChatModel { config, agent }
    }

    fn attempt(&self, body: &Value) -> Attempt {
        let mut request = self
            .agent
            .post(self.config.url())
            .header("Content-Type", "application/json");
        if let Some(key) = &self.config.api_key {
            request = request.header("Authorization", format!("Bearer {key}"));
        }
        match request.send_json(body) {
            Ok(mut response) => {
                let status = response.status().as_u16();
                let retry_after = response
                    .headers()
                    .get("retry-after")
                    .and_then(|v| v.to_str().ok())
                    .and_then(|v| v.trim().parse::<u64>().ok())
                    .map(Duration::from_secs);
                let text = match response.body_mut().read_to_string() {
                    Ok(text) => text,
                    Err(ureq::Error::Timeout(_)) => return Attempt::Retry(Failure::Timeout, None),
                    Err(e) => return Attempt::Retry(Failure::Unreachable(e.to_string()), None),
                };
                if status == 200 {
                    Attempt::Done(serde_json::from_str::<Value>(&text).map_err(|e| {
                        ModelError::BadResponse(format!("invalid JSON ({e}): {}", excerpt(&text)))
                    }))
                } else if status == 429 || status >= 500 {
                    Attempt::Retry(Failure::Status(status, excerpt(&text)), retry_after)
                } else {
                    Attempt::Fail(status, excerpt(&text))
                }
            }
            Err(ureq::Error::Timeout(_)) => Attempt::Retry(Failure::Timeout, None),
            Err(e) => Attempt::Retry(Failure::Unreachable(e.to_string()), None),
        }
    }

    fn redact(&self, text: &str) -> String {
        match &self.config.api_key {
            Some(key) if !key.is_empty() => text.replace(key.as_str(), "***"),
            _ => text.to_string(),
        }
    }
}

enum Failure {
    Status(u16, String),
    Timeout,
    Unreachable(String),
}

enum Attempt {
    Done(Result<Value, ModelError>),
    Retry(Failure, Option<Duration>),
    Fail(u16, String),
}

impl ChatModel for HttpChatModel {
    /// Everything the endpoint sends back, answers and error bodies alike, has the key
    /// replaced by `***`: a server that echoes it (`Incorrect API key provided: sk-…`) cannot
    /// put it into a message, a diagnostic, a rule file or a transcript.
    fn complete(&self, messages: &[Message], format: &ResponseFormat) -> Result<String, ModelError> {
        match self.send(messages, format) {
            Ok(answer) => Ok(self.redact(&answer)),
            Err(e) => Err(e.map_text(|text| self.redact(text))),
        }
    }
}

impl HttpChatModel {
    fn send(&self, messages: &[Message], format: &ResponseFormat) -> Result<String, ModelError> {
        let body = request_body(&self.config.model, messages, format);
        let mut backoff = self.config.backoff;
        let mut attempts = 0;
        loop {
            attempts += 1;
            let failure = match self.attempt(&body) {
                Attempt::Done(response) => return answer_text(&response?),
                Attempt::Fail(status, body) => {
                    return Err(ModelError::Status {
                        status,
                        body,
                        attempts,
                    })
                }
                Attempt::Retry(failure, retry_after) => {
                    if attempts > self.config.retries {
                        failure
                    } else {
                        let wait = retry_after.unwrap_or(backoff).min(self.config.max_backoff);
                        std::thread::sleep(wait);
                        backoff = (backoff * 2).min(self.config.max_backoff);
                        continue;
                    }
                }
            };
            return Err(match failure {
                Failure::Status(status, body) => ModelError::Status {
                    status,
                    body,
                    attempts,
                },
                Failure::Timeout => ModelError::Timeout { attempts },
                Failure::Unreachable(detail) => ModelError::Unreachable { detail, attempts },
            });
        }
    }
}

/// The `data:` URL of an image file, by its content (PNG, JPEG) — the file name may lie.
pub fn image_data_url(bytes: &[u8]) -> Option<String> {
    use base64::Engine as _;
    let mime = if bytes.starts_with(b"\x89PNG\r\n\x1a\n") {
        "image/png"
    } else if bytes.starts_with(&[0xff, 0xd8, 0xff]) {
        "image/jpeg"
    } else {
        return None;
    };
    Some(format!(
        "data:{mime};base64,{}",
        base64::engine::general_purpose::STANDARD.encode(bytes)
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_key_never_shows_in_debug_output() {
        let config = EndpointConfig::new("http://localhost:1/v1", "m", Some("sk-secret".into()));
        assert!(!format!("{config:?}").contains("sk-secret"));
    }

    #[test]
    fn request_shape_per_format() {
        let messages = [Message {
            role: Role::User,
            parts: vec![
                Part::Text("read".into()),
                Part::Image("data:image/png;base64,AA==".into()),
            ],
        }];
        let text = request_body("m", &messages, &ResponseFormat::Text);
        assert_eq!(text["temperature"], 0);
        assert_eq!(
            text["messages"][0]["content"][1]["image_url"]["url"],
            "data:image/png;base64,AA=="
        );
        assert!(text.get("response_format").is_none());
        let schema = request_body(
            "m",
            &messages,
            &ResponseFormat::JsonSchema {
                name: "asmrep".into(),
                schema: json!({"type": "object"}),
            },
        );
        assert_eq!(schema["response_format"]["type"], "json_schema");
        assert_eq!(
            schema["response_format"]["json_schema"]["schema"]["type"],
            "object"
        );
        let grammar = request_body("m", &messages, &ResponseFormat::Grammar("root ::= \"a\"".into()));
        assert_eq!(grammar["grammar"], "root ::= \"a\"");
    }

    #[test]
    fn answers_with_text_parts_or_a_refusal() {
        let parts = json!({"choices": [{"message": {"content": [{"type": "text", "text": "a"}, {"type": "text", "text": "b"}]}}]});
        assert_eq!(answer_text(&parts).unwrap(), "ab");
        let refusal = json!({"choices": [{"message": {"content": null, "refusal": "no"}}]});
        assert!(matches!(answer_text(&refusal), Err(ModelError::BadResponse(m)) if m.contains("refused")));
    }

    #[test]
    fn images_are_recognised_by_content() {
        assert!(image_data_url(b"\x89PNG\r\n\x1a\nrest")
            .unwrap()
            .starts_with("data:image/png;base64,"));
        assert!(image_data_url(&[0xff, 0xd8, 0xff, 0xe0])
            .unwrap()
            .starts_with("data:image/jpeg;base64,"));
        assert_eq!(image_data_url(b"<svg"), None);
    }
}
