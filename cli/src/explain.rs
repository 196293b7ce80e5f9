//! `asmc explain [CODE]`

use asmrep::codes::{explain, STAGES};
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// A diagnostic code such as `E0201`; without one, every code is listed by stage.
    code: Option<String>,
}

pub fn run(args: Args) -> ExitCode {
    match args.code {
        None => {
            for (i, stage) in STAGES.iter().enumerate() {
                if i > 0 {
                    println!();
                }
                println!("{}", stage.heading());
                for code in stage.codes {
                    println!("  {code}  {}", code.title());
                }
            }
            ExitCode::SUCCESS
        }
        Some(code) => match explain(&code) {
            Some((stage, code)) => {
                println!("{code}: {}", code.title());
                println!("stage: {}", stage.heading());
                ExitCode::SUCCESS
            }
            None => {
                eprintln!("error: `{code}` is not a diagnostic code of asmc (see `asmc explain`)");
                ExitCode::from(2)
            }
        },
    }
}
