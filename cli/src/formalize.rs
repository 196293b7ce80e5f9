//! `asmc formalize DRAWING`: a vision-language model reads a shop drawing and writes its rule
//! file; the checker's diagnostics go back to the model until the file is clean.

use crate::inputs;
use crate::raster::{svg_to_png, PngSize};
use asmrep::report::render_human;
use asmrep_formalize::client::{
    image_data_url, EndpointConfig, HttpChatModel, Message, Part, ResponseFormat,
};
use asmrep_formalize::prompt::{strict_asmrep_schema, system_prompt, AnswerForm};
use asmrep_formalize::repair::{formalize, repairs_text, written_text, Drawing, Outcome, Request};
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::process::ExitCode;
use std::time::Duration;

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Mode {
    /// The model writes `.asm`; a fenced block is taken out of any prose around it.
    Text,
    /// Structured output under the AsmRep JSON Schema, written as `.asm`.
    JsonSchema,
    /// The model writes `.asm` under the language's GBNF grammar (`asmc grammar --format
    /// gbnf`), for servers that constrain decoding (llama.cpp).
    Grammar,
}

impl Mode {
    pub fn form(self) -> AnswerForm {
        match self {
            Mode::Text => AnswerForm::Text,
            Mode::JsonSchema => AnswerForm::JsonSchema,
            Mode::Grammar => AnswerForm::Grammar,
        }
    }

    pub fn response_format(self) -> ResponseFormat {
        match self {
            Mode::Text => ResponseFormat::Text,
            Mode::JsonSchema => ResponseFormat::JsonSchema {
                name: "asmrep".into(),
                schema: strict_asmrep_schema(),
            },
            Mode::Grammar => ResponseFormat::Grammar(asmrep::grammar::grammar().to_gbnf()),
        }
    }
}

/// Where the model is and how to talk to it; shared with `asmc eval`.
#[derive(clap::Args)]
pub struct EndpointArgs {
    /// The API base URL, as OpenAI clients take it (`https://api.openai.com/v1`,
    /// `http://localhost:11434/v1`); requests go to `{endpoint}/chat/completions`.
    #[arg(long, env = "ASMREP_ENDPOINT")]
    pub endpoint: Option<String>,
    /// The environment variable that holds the API key (never pass a key on the command line:
    /// it would show in the shell's history and in `ps`).
    #[arg(long, value_name = "VAR", default_value = "ASMREP_API_KEY")]
    pub api_key_env: String,
    /// How to ask: free text, JSON under the AsmRep schema, or text under the language's grammar.
    #[arg(long, value_enum, default_value = "text")]
    pub mode: Mode,
    /// Repair rounds after the first answer: each sends the checker's diagnostics back.
    #[arg(long, default_value_t = 3)]
    pub rounds: u32,
    /// Seconds one model call may take.
    #[arg(long, value_name = "SECONDS", default_value_t = 180.0, value_parser = positive_seconds)]
    pub timeout: f64,
    /// Further attempts of a call after a 429, a 5xx or a dropped connection.
    #[arg(long, default_value_t = 4)]
    pub retries: u32,
}

impl EndpointArgs {
    /// The endpoint configuration for `model`, or why there is none (exit 2).
    pub fn config(&self, model: Option<&str>) -> Result<EndpointConfig, ExitCode> {
        let (Some(endpoint), Some(model)) = (&self.endpoint, model) else {
            eprintln!(
                "error: no model endpoint given\n  hint: pass --endpoint URL --model NAME, or set ASMREP_ENDPOINT and ASMREP_MODEL \
                 (e.g. --endpoint http://localhost:11434/v1 --model qwen2.5vl:7b for a local Ollama)"
            );
            return Err(ExitCode::from(2));
        };
        let api_key = std::env::var(&self.api_key_env).ok().filter(|k| !k.is_empty());
        let mut config = EndpointConfig::new(endpoint.as_str(), model, api_key);
        config.timeout = Duration::from_secs_f64(self.timeout);
        config.retries = self.retries;
        Ok(config)
    }

    pub fn request(&self) -> Request {
        Request {
            form: self.mode.form(),
            response_format: self.mode.response_format(),
            max_repairs: self.rounds,
        }
    }
}

fn positive_seconds(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(seconds) if seconds > 0.0 && seconds <= 86_400.0 => Ok(seconds),
        _ => Err("a number of seconds, more than 0 and at most a day".into()),
    }
}

#[derive(clap::Args)]
pub struct Args {
    /// The shop drawing: PNG, JPEG or SVG (sent as PNG).
    #[arg(required_unless_present = "print_prompt")]
    drawing: Option<PathBuf>,
    /// Where to write the rules (`-` for standard output); default: the drawing's name with `.asm`.
    #[arg(short, long)]
    output: Option<PathBuf>,
    /// The model name the endpoint knows (`gpt-4o`, `gemini-2.5-pro`, `qwen2.5vl:7b`).
    #[arg(long, env = "ASMREP_MODEL")]
    model: Option<String>,
    #[command(flatten)]
    endpoint: EndpointArgs,
    /// Write the rules even if they still have errors, and over an existing file.
    #[arg(long)]
    force: bool,
    /// Also write the whole conversation as JSON (images shortened), for a look at what the
    /// model was told and answered.
    #[arg(long, value_name = "FILE.json")]
    transcript: Option<PathBuf>,
    /// Print the system prompt of the chosen --mode and exit.
    #[arg(long)]
    print_prompt: bool,
}

pub fn run(args: Args) -> ExitCode {
    if args.print_prompt {
        return match inputs::print(system_prompt(args.endpoint.mode.form()).as_bytes()) {
            Ok(()) => ExitCode::SUCCESS,
            Err(failure) => ExitCode::from(failure.code()),
        };
    }
    let Some(drawing_path) = &args.drawing else {
        return ExitCode::from(2);
    };
    // `None` is standard output.
    let output = match &args.output {
        Some(path) if path.as_os_str() == "-" => None,
        Some(path) => Some(path.clone()),
        None => Some(drawing_path.with_extension("asm")),
    };
    // Before the model is asked: a refusal afterwards would waste the call.
    if let Some(path) = output.as_ref().filter(|p| !args.force && p.exists()) {
        eprintln!(
            "error: {} exists\n  hint: pass --force to overwrite it, or -o another path",
            path.display()
        );
        return ExitCode::from(2);
    }
    let config = match args.endpoint.config(args.model.as_deref()) {
        Ok(config) => config,
        Err(code) => return code,
    };
    let drawing = match read_drawing(drawing_path) {
        Ok(drawing) => drawing,
        Err(code) => return code,
    };
    let model_name = config.model.clone();
    let outcome = match formalize(&HttpChatModel::new(config), &drawing, &args.endpoint.request()) {
        Ok(outcome) => outcome,
        Err(e) => {
            eprintln!("error: {e}");
            return ExitCode::from(2);
        }
    };
    if let Some(path) = &args.transcript {
        if let Err(failure) = inputs::write_file(path, transcript_json(&outcome.transcript).as_bytes()) {
            return ExitCode::from(failure.code());
        }
    }
    report(
        &outcome,
        output.as_deref(),
        args.force,
        &drawing.name,
        &model_name,
        args.endpoint.mode,
    )
}

fn report(
    outcome: &Outcome,
    output: Option<&Path>,
    force: bool,
    drawing: &str,
    model: &str,
    mode: Mode,
) -> ExitCode {
    let color = std::io::stderr().is_terminal();
    eprint!("{}", render_human(&outcome.file, &outcome.diagnostics, color));
    let clean = outcome.is_clean();
    let rounds = repairs_text(outcome.repairs);
    if clean || force {
        let text = written_text(outcome, drawing, model, mode.form());
        if let Err(failure) = inputs::write_output(output, text.as_bytes()) {
            return ExitCode::from(failure.code());
        }
        let target = output.map_or_else(|| "standard output".to_string(), |p| p.display().to_string());
        if clean {
            eprintln!("{drawing}: rules written to {target}, clean after {rounds}");
            return ExitCode::SUCCESS;
        }
        eprintln!("{drawing}: rules written to {target} with the errors above (--force), after {rounds}");
    } else {
        eprintln!(
            "{drawing}: the model's rules still have errors after {rounds}; nothing written\n  \
             hint: raise --rounds, try --mode json-schema, or --force to write the file and fix it by hand"
        );
    }
    ExitCode::from(1)
}

/// SVG drawings are sent rasterised at this size: models take PNG and JPEG, not SVG.
const SVG_LONG_SIDE: u32 = 2048;

/// The drawing as the model is sent it: PNG and JPEG as they are, SVG rasterised to PNG.
fn read_drawing(path: &Path) -> Result<Drawing, ExitCode> {
    let bytes = crate::files::read_bytes(path, crate::files::Kind::Drawing).map_err(|e| {
        eprintln!("error: cannot read {}: {e}", path.display());
        ExitCode::from(2)
    })?;
    let image_data_url = match image_data_url(&bytes) {
        Some(url) => url,
        None if looks_like_svg(&bytes) => {
            let svg = String::from_utf8_lossy(&bytes);
            let png = svg_to_png(&svg, PngSize::LongSide(SVG_LONG_SIDE)).map_err(|e| {
                eprintln!("error: {}: {e}", path.display());
                ExitCode::from(1)
            })?;
            image_data_url(&png).expect("the rasteriser writes PNG")
        }
        None => {
            eprintln!(
                "error: {}: not a PNG, JPEG or SVG image\n  hint: export the drawing as PNG",
                path.display()
            );
            return Err(ExitCode::from(1));
        }
    };
    let name = path.file_name().map_or_else(
        || path.display().to_string(),
        |n| n.to_string_lossy().into_owned(),
    );
    Ok(Drawing { name, image_data_url })
}

/// An SVG file starts, after white space and perhaps an XML declaration, a doctype or comments,
/// with `<svg`; the first kilobyte tells.
fn looks_like_svg(bytes: &[u8]) -> bool {
    let head = String::from_utf8_lossy(&bytes[..bytes.len().min(1024)]);
    head.trim_start().starts_with('<') && head.contains("<svg")
}

/// The conversation as JSON, with each image replaced by its size: the base64 text would drown
/// the rest.
fn transcript_json(messages: &[Message]) -> String {
    let entries: Vec<serde_json::Value> = messages
        .iter()
        .map(|m| {
            let parts: Vec<serde_json::Value> = m
                .parts
                .iter()
                .map(|p| match p {
                    Part::Text(text) => serde_json::json!({"text": text}),
                    Part::Image(url) => {
                        serde_json::json!({"image": format!("<data URL, {} bytes>", url.len())})
                    }
                })
                .collect();
            serde_json::json!({"role": format!("{:?}", m.role).to_lowercase(), "content": parts})
        })
        .collect();
    serde_json::to_string_pretty(&entries).expect("plain JSON") + "\n"
}
