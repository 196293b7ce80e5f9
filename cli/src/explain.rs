//! `asmc explain [CODE]`

use asmrep::codes::{explain, STAGES};
use std::fmt::Write as _;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// A diagnostic code such as `E0201`; without one, every code is listed by stage.
    code: Option<String>,
}

pub fn run(args: Args) -> ExitCode {
    let text = match args.code {
        None => {
            let mut text = String::new();
            for (i, stage) in STAGES.iter().enumerate() {
                if i > 0 {
                    text.push('\n');
                }
                let _ = writeln!(text, "{}", stage.heading());
                for code in stage.codes {
                    let _ = writeln!(text, "  {code}  {}", code.title());
                }
            }
            text
        }
        Some(code) => match explain(&code) {
            Some((stage, code)) => format!("{code}: {}\nstage: {}\n", code.title(), stage.heading()),
            None => {
                eprintln!("error: `{code}` is not a diagnostic code of asmc (see `asmc explain`)");
                return ExitCode::from(2);
            }
        },
    };
    match crate::inputs::print(text.as_bytes()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => ExitCode::from(failure.code()),
    }
}
