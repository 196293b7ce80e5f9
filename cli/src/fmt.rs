//! `asmc fmt [--check] FILE…` and `asmc fmt --from-json FILE.json`.

use crate::check::read_text;
use crate::inputs::print;
use crate::output::rewrite_in_place;
use asmrep::check::{analyze, StdlibOnly};
use asmrep::report::render_human;
use asmrep::syntax::{format, format_asmrep};
use asmrep::{AsmRep, SourceFile};
use std::io::IsTerminal;
use std::process::ExitCode;

#[derive(clap::Args)]
pub struct Args {
    /// Rule files to format in place; `-` reads standard input and writes standard output.
    #[arg(required_unless_present = "from_json")]
    files: Vec<String>,
    /// Change nothing; name the files that would change and exit 1 if there are any.
    #[arg(long)]
    check: bool,
    /// Print the `.asm` form of an AsmRep JSON file (as `asmc check --emit asmrep` writes it).
    #[arg(long, value_name = "FILE.json", conflicts_with_all = ["files", "check"])]
    from_json: Option<String>,
}

pub fn run(args: Args) -> ExitCode {
    if let Some(json) = &args.from_json {
        return from_json(json);
    }
    let color = std::io::stderr().is_terminal();
    let mut status = 0u8;
    for name in &args.files {
        let text = match read_text(name) {
            Ok(text) => text,
            Err(unreadable) => {
                status = status.max(unreadable.report());
                continue;
            }
        };
        let formatted = match format(&text) {
            Ok(formatted) => formatted,
            Err(diagnostics) => {
                let shown = if name == "-" { "<stdin>" } else { name };
                eprint!(
                    "{}",
                    render_human(&SourceFile::new(shown, text), &diagnostics, color)
                );
                status = status.max(1);
                continue;
            }
        };
        let printed = if name == "-" {
            if !args.check {
                print(formatted.as_bytes())
            } else if formatted != text {
                status = status.max(1);
                print(b"<stdin>\n")
            } else {
                Ok(())
            }
        } else if formatted == text {
            Ok(())
        } else if args.check {
            status = status.max(1);
            print(format!("{name}\n").as_bytes())
        } else {
            if let Err(e) = rewrite_in_place(std::path::Path::new(name), formatted.as_bytes()) {
                eprintln!("error: {name}: {e}");
                status = 2;
            }
            Ok(())
        };
        if let Err(failure) = printed {
            return ExitCode::from(failure.code());
        }
    }
    ExitCode::from(status)
}

fn from_json(name: &str) -> ExitCode {
    let text = match read_text(name) {
        Ok(text) => text,
        Err(unreadable) => return ExitCode::from(unreadable.report()),
    };
    let rep: AsmRep = match serde_json::from_str(&text) {
        Ok(rep) => rep,
        Err(e) => {
            eprintln!("error: {name}: not an AsmRep: {e} (see `asmc schema asmrep`)");
            return ExitCode::from(1);
        }
    };
    let asm = format_asmrep(&rep);
    // The JSON may hold rules that are not valid (an offset of 2): say so rather than print
    // a file that would not check.
    let file = SourceFile::new(format!("{name} (as .asm)"), asm);
    let analysis = analyze(&file, &StdlibOnly);
    if analysis.has_errors() {
        eprint!(
            "{}",
            render_human(&file, &analysis.diagnostics, std::io::stderr().is_terminal())
        );
        return ExitCode::from(1);
    }
    match print(file.text.as_bytes()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => ExitCode::from(failure.code()),
    }
}
