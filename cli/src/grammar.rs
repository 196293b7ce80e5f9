//! `asmc grammar --format lark|gbnf [-o FILE]`: the grammar of the rule language, for servers
//! that constrain a model's decoding to it.

use std::path::PathBuf;
use std::process::ExitCode;

#[derive(Clone, Copy, clap::ValueEnum)]
pub enum Format {
    /// Lark (EBNF), for Earley parsers and the servers that take Lark grammars.
    Lark,
    /// GBNF, for llama.cpp's `grammar` field.
    Gbnf,
}

#[derive(clap::Args)]
pub struct Args {
    #[arg(long, value_enum)]
    format: Format,
    /// Write here (default: standard output).
    #[arg(short, long)]
    output: Option<PathBuf>,
}

pub fn run(args: Args) -> ExitCode {
    let grammar = asmrep::grammar::grammar();
    let text = match args.format {
        Format::Lark => grammar.to_lark(),
        Format::Gbnf => grammar.to_gbnf(),
    };
    match crate::inputs::write_output(args.output.as_deref(), text.as_bytes()) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => ExitCode::from(failure.code()),
    }
}
