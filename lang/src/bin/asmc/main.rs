//! `asmc`: the command line. Argument parsing, files and exit codes; the work is in the library.
//!
//! Exit codes: 0 no error (warnings allowed), 1 the input has errors, 2 usage or I/O errors.

mod elem;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

#[derive(Parser)]
#[command(
    name = "asmc",
    version,
    about = "asmrep: bricklaying rules + IFC walls -> robot task specifications"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// The ElemRep (wall frame, size, openings, reference structure) of each wall of an IFC model.
    Elem(elem::Args),
    /// Print the JSON Schema of an exchange format.
    Schema {
        /// Which format: `asmrep`.
        #[arg(value_enum)]
        format: SchemaFormat,
    },
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum SchemaFormat {
    Asmrep,
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match cli.command {
        Command::Elem(args) => elem::run(args),
        Command::Schema {
            format: SchemaFormat::Asmrep,
        } => {
            println!(
                "{}",
                serde_json::to_string_pretty(&asmrep::asmrep::json_schema()).expect("JSON")
            );
            ExitCode::SUCCESS
        }
    }
}
