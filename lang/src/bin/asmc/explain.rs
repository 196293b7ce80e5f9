//! `asmc explain [CODE]`

use asmrep::check::codes::{explain, CODES};
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// A diagnostic code such as `E0201`; without one, every code is listed.
    code: Option<String>,
}

pub fn run(args: Args) -> ExitCode {
    match args.code {
        None => {
            for info in CODES {
                println!("{}  {}", info.code, info.title);
            }
            ExitCode::SUCCESS
        }
        Some(code) => match explain(&code) {
            Some(info) => {
                println!("{}: {}", info.code, info.title);
                ExitCode::SUCCESS
            }
            None => {
                eprintln!("error: `{code}` is not a diagnostic code of asmc (see `asmc explain`)");
                ExitCode::from(2)
            }
        },
    }
}
