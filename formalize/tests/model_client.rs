//! The chat-completions client against a local scripted endpoint (no network).

mod support;

use asmrep_formalize::client::{
    ChatModel, EndpointConfig, HttpChatModel, Message, ModelError, Part, ResponseFormat, Role,
};
use std::time::{Duration, Instant};
use support::mock_model::{MockModel, Reply};

fn config(server: &MockModel) -> EndpointConfig {
    let mut config = EndpointConfig::new(&server.base_url, "mock-vlm", Some("sk-test-secret".into()));
    config.backoff = Duration::from_millis(10);
    config.retries = 2;
    config.timeout = Duration::from_secs(5);
    config
}

fn drawing_message() -> Vec<Message> {
    vec![
        Message::text(Role::System, "You formalize shop drawings."),
        Message {
            role: Role::User,
            parts: vec![
                Part::Text("Read this drawing.".into()),
                Part::Image("data:image/png;base64,iVBORw0KGgo=".into()),
            ],
        },
    ]
}

#[test]
fn sends_the_openai_request_shape_and_returns_the_answer() {
    let server = MockModel::start(vec![Reply::answer("asmrep 1\n")]);
    let answer = HttpChatModel::new(config(&server))
        .complete(&drawing_message(), &ResponseFormat::Text)
        .unwrap();
    assert_eq!(answer, "asmrep 1\n");
    let [request] = server.requests().try_into().unwrap();
    assert_eq!(request.method, "POST");
    assert_eq!(request.path, "/v1/chat/completions");
    assert_eq!(request.header("authorization"), Some("Bearer sk-test-secret"));
    assert_eq!(request.body["model"], "mock-vlm");
    assert_eq!(request.body["temperature"], 0);
    assert_eq!(request.body["messages"][0]["role"], "system");
    assert_eq!(
        request.body["messages"][1]["content"][1]["image_url"]["url"],
        "data:image/png;base64,iVBORw0KGgo="
    );
}

#[test]
fn a_429_is_retried_after_its_retry_after() {
    let server = MockModel::start(vec![
        Reply::status(429, r#"{"error":"slow down"}"#).with_header("Retry-After", "0"),
        Reply::answer("ok"),
    ]);
    let answer = HttpChatModel::new(config(&server)).complete(&drawing_message(), &ResponseFormat::Text);
    assert_eq!(answer.unwrap(), "ok");
    assert_eq!(server.requests().len(), 2);
}

#[test]
fn persistent_5xx_gives_up_after_the_retries() {
    let server = MockModel::start(vec![Reply::status(503, "busy"); 3]);
    let error = HttpChatModel::new(config(&server))
        .complete(&drawing_message(), &ResponseFormat::Text)
        .unwrap_err();
    assert_eq!(
        error,
        ModelError::Status {
            status: 503,
            body: "busy".into(),
            attempts: 3
        }
    );
    assert_eq!(server.requests().len(), 3);
}

#[test]
fn an_auth_error_is_not_retried_and_never_shows_the_key() {
    let server = MockModel::start(vec![Reply::status(401, r#"{"error":"bad key"}"#)]);
    let error = HttpChatModel::new(config(&server))
        .complete(&drawing_message(), &ResponseFormat::Text)
        .unwrap_err();
    let text = error.to_string();
    assert!(
        text.contains("HTTP 401") && text.contains("ASMREP_API_KEY"),
        "{text}"
    );
    assert!(!text.contains("sk-test-secret"));
    assert_eq!(server.requests().len(), 1);
}

/// An endpoint that echoes the key (OpenAI's 401 does: `Incorrect API key provided: sk-…`)
/// cannot put it into an error, nor into an answer that would end up in a rule file.
#[test]
fn an_echoed_key_is_redacted_from_errors_and_answers() {
    let server = MockModel::start(vec![
        Reply::status(401, r#"{"error":"Incorrect API key provided: sk-test-secret."}"#),
        Reply::answer("asmrep 1\n# key: sk-test-secret\n"),
    ]);
    let model = HttpChatModel::new(config(&server));
    let error = model
        .complete(&drawing_message(), &ResponseFormat::Text)
        .unwrap_err();
    let text = error.to_string();
    assert!(text.contains("Incorrect API key provided: ***."), "{text}");
    assert!(!format!("{error:?}").contains("sk-test-secret"));
    let answer = model.complete(&drawing_message(), &ResponseFormat::Text).unwrap();
    assert_eq!(answer, "asmrep 1\n# key: ***\n");
}

#[test]
fn a_slow_server_times_out_within_the_bound() {
    let server = MockModel::start(vec![Reply::answer("late").delayed(Duration::from_secs(2))]);
    let mut config = config(&server);
    config.timeout = Duration::from_millis(300);
    config.retries = 0;
    let started = Instant::now();
    let error = HttpChatModel::new(config)
        .complete(&drawing_message(), &ResponseFormat::Text)
        .unwrap_err();
    assert_eq!(error, ModelError::Timeout { attempts: 1 });
    assert!(
        started.elapsed() < Duration::from_secs(2),
        "the time-out bounds the call"
    );
}

#[test]
fn invalid_json_is_a_bad_response() {
    let server = MockModel::start(vec![Reply::status(200, "{not json")]);
    let error = HttpChatModel::new(config(&server))
        .complete(&drawing_message(), &ResponseFormat::Text)
        .unwrap_err();
    assert!(
        matches!(error, ModelError::BadResponse(ref m) if m.contains("invalid JSON")),
        "{error}"
    );
}

#[test]
fn a_closed_port_is_unreachable_with_a_hint() {
    let port = std::net::TcpListener::bind("127.0.0.1:0")
        .unwrap()
        .local_addr()
        .unwrap()
        .port();
    let mut config = EndpointConfig::new(format!("http://127.0.0.1:{port}/v1"), "m", None);
    config.retries = 1;
    config.backoff = Duration::from_millis(1);
    let error = HttpChatModel::new(config)
        .complete(&drawing_message(), &ResponseFormat::Text)
        .unwrap_err();
    assert!(
        matches!(error, ModelError::Unreachable { attempts: 2, .. }),
        "{error:?}"
    );
    assert!(error.to_string().contains("--endpoint"));
}
