//! `asmc check [--format human|json] [--emit asmrep] FILE…`

use crate::files::DISK_LOADER;
use asmrep::check::{analyze, Analysis, StdlibOnly};
use asmrep::report::{render_human, to_json};
use asmrep::SourceFile;
use std::io::IsTerminal;
use std::process::ExitCode;

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    Human,
    Json,
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Emit {
    Asmrep,
}

#[derive(clap::Args)]
pub struct Args {
    /// Rule files to check; `-` reads standard input.
    #[arg(required = true)]
    files: Vec<String>,
    /// How to print the diagnostics.
    #[arg(long, value_enum, default_value = "human")]
    format: Format,
    /// Print the lowered rules as JSON on standard output (when there is no error).
    #[arg(long, value_enum)]
    emit: Option<Emit>,
}

/// Why a file could not be read: it is not text (an error in the input, exit 1), or it could
/// not be read at all (an I/O error, exit 2).
pub enum Unreadable {
    NotText(String),
    Io(String),
}

fn unreadable(name: &str, e: std::io::Error) -> Unreadable {
    if e.kind() == std::io::ErrorKind::InvalidData {
        Unreadable::NotText(format!("{name} is not UTF-8 text"))
    } else {
        Unreadable::Io(format!("{name}: {e}"))
    }
}

impl Unreadable {
    /// Reports it; the exit code it calls for.
    pub fn report(self) -> u8 {
        match self {
            Unreadable::NotText(message) => {
                eprintln!("error: {message}");
                1
            }
            Unreadable::Io(message) => {
                eprintln!("error: {message}");
                2
            }
        }
    }
}

/// The text of a rule file, or of standard input for `-`.
pub fn read_text(name: &str) -> Result<String, Unreadable> {
    let shown = if name == "-" { "<stdin>" } else { name };
    crate::files::read_text(std::path::Path::new(name), crate::files::Kind::Rules)
        .map_err(|e| unreadable(shown, e))
}

/// Reads and checks a rule file, with the loader its imports need (none for standard input).
fn read(name: &str) -> Result<(SourceFile, Analysis), Unreadable> {
    let text = read_text(name)?;
    if name == "-" {
        let file = SourceFile::new("<stdin>", text);
        let analysis = analyze(&file, &StdlibOnly);
        Ok((file, analysis))
    } else {
        let file = SourceFile::new(name, text);
        let analysis = analyze(&file, &DISK_LOADER);
        Ok((file, analysis))
    }
}

pub fn run(args: Args) -> ExitCode {
    if args.emit.is_some() && args.files.len() != 1 {
        eprintln!("error: --emit asmrep takes exactly one file (it prints one JSON document)");
        return ExitCode::from(2);
    }
    let mut reports = Vec::new();
    let mut errors = false;
    let mut io_error = false;
    let color = std::io::stderr().is_terminal();
    for name in &args.files {
        let (file, analysis) = match read(name) {
            Ok(read) => read,
            Err(unreadable) => {
                match unreadable.report() {
                    1 => errors = true,
                    _ => io_error = true,
                }
                continue;
            }
        };
        errors |= analysis.has_errors();
        match args.format {
            Format::Human => eprint!("{}", render_human(&file, &analysis.diagnostics, color)),
            Format::Json => reports.push(to_json(&file, &analysis.diagnostics)),
        }
        if args.emit == Some(Emit::Asmrep) {
            match &analysis.asmrep {
                Some(rep) => {
                    let json = serde_json::to_string_pretty(rep).expect("an AsmRep is plain JSON") + "\n";
                    if let Err(failure) = crate::inputs::print(json.as_bytes()) {
                        return ExitCode::from(failure.code());
                    }
                }
                None if !analysis.has_errors() => {
                    eprintln!("error: {name} defines presets only; it has no rules (block, pattern, layout) to emit");
                    errors = true;
                }
                None => {}
            }
        }
    }
    if args.format == Format::Json {
        let json = serde_json::json!({ "files": reports });
        let json = serde_json::to_string_pretty(&json).expect("diagnostics are plain JSON") + "\n";
        if let Err(failure) = crate::inputs::print(json.as_bytes()) {
            return ExitCode::from(failure.code());
        }
    }
    if io_error {
        ExitCode::from(2)
    } else if errors {
        ExitCode::from(1)
    } else {
        ExitCode::SUCCESS
    }
}
