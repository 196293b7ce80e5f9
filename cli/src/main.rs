//! `asmc`: the command line. Argument parsing, files, terminals and exit codes; the work is in
//! the core (`asmrep`) and, for drawings, in `asmrep-formalize`.
//!
//! Exit codes: 0 no error (warnings allowed), 1 the input has errors, 2 usage or I/O errors.

mod build;
mod check;
mod compile;
mod draw;
mod elem;
mod eval;
mod explain;
mod export;
mod files;
mod fmt;
mod formalize;
mod grammar;
mod inputs;
#[cfg(test)]
mod legibility;
mod output;
mod progress;
mod raster;
mod render;
mod replan;
mod spec_writer;
mod verify;
mod view;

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
    /// Check rule files: every problem, with its location and a fix where one is clear.
    Check(check::Args),
    /// Rewrite rule files in the canonical layout (comments kept).
    Fmt(fmt::Args),
    /// Explain a diagnostic code (`asmc explain E0201`), or list them all.
    Explain(explain::Args),
    /// The ElemRep (wall frame, size, openings, reference structure) of each wall of an IFC model.
    Elem(elem::Args),
    /// Print the JSON Schema of an exchange format.
    Schema {
        /// Which format: `asmrep`, `ros` or `as-built`.
        #[arg(value_enum)]
        format: SchemaFormat,
    },
    /// Compile rules and walls into task specifications (one per wall).
    Compile(compile::Args),
    /// Lay a whole building: every wall of the project's model with the rules its
    /// `asmrep.toml` gives it, corners and tees bonded, one order for all (building.json).
    Build(build::Args),
    /// Re-check a task spec on its own: overlaps, openings, joints, cuts, supports, sequence.
    Verify(verify::Args),
    /// Re-plan a task spec from what was built (an as-built measurement file).
    Replan(replan::Args),
    /// Export a task spec for a simulator, a robot pipeline or the site: USD, ROS, CSV.
    Export(export::Args),
    /// Draw a wall's elevation as SVG: units to scale, cuts in red, the laying order (rules on a
    /// model, or a task spec given alone: a re-planned one with its built units apart).
    Render(render::Args),
    /// Show a task spec (or rules compiled on a wall) in 3D: one self-contained HTML page with
    /// the laying order, a course filter and each unit's record.
    View(view::Args),
    /// Read a shop drawing with a vision-language model and write its rule file, checked and
    /// repaired until clean.
    Formalize(formalize::Args),
    /// The extraction benchmark (the paper's Table 1): formalize generated drawings of known
    /// rules N times per model and count the fields read right.
    Eval(eval::Args),
    /// Print the grammar of the rule language (Lark or GBNF), for servers that constrain decoding.
    Grammar(grammar::Args),
    /// Draw the rules on a wall as a shop drawing (SVG or PNG) for a model to read back.
    Draw(draw::Args),
}

#[derive(Clone, Copy, clap::ValueEnum)]
enum SchemaFormat {
    /// The AsmRep JSON form of the rules.
    Asmrep,
    /// The ROS hand-off document (`asmc export --format ros`).
    Ros,
    /// The as-built measurements `asmc replan` reads.
    AsBuilt,
}

fn main() -> ExitCode {
    restore_default_sigpipe();
    output::remove_temporaries_on_signals();
    let cli = Cli::parse();
    match cli.command {
        Command::Check(args) => check::run(args),
        Command::Fmt(args) => fmt::run(args),
        Command::Explain(args) => explain::run(args),
        Command::Elem(args) => elem::run(args),
        Command::Schema { format } => {
            let text = match format {
                SchemaFormat::Asmrep => {
                    serde_json::to_string_pretty(&asmrep::asmrep::json_schema()).expect("JSON") + "\n"
                }
                SchemaFormat::Ros => asmrep::export::ros::ROS_SCHEMA.to_string(),
                SchemaFormat::AsBuilt => {
                    serde_json::to_string_pretty(&asmrep::replan::asbuilt::json_schema()).expect("JSON")
                        + "\n"
                }
            };
            match inputs::print(text.as_bytes()) {
                Ok(()) => ExitCode::SUCCESS,
                Err(failure) => ExitCode::from(failure.code()),
            }
        }
        Command::Compile(args) => compile::run(args),
        Command::Build(args) => build::run(args),
        Command::Verify(args) => verify::run(args),
        Command::Replan(args) => replan::run(args),
        Command::Render(args) => render::run(args),
        Command::View(args) => view::run(args),
        Command::Draw(args) => draw::run(args),
        Command::Export(args) => export::run(args),
        Command::Formalize(args) => formalize::run(args),
        Command::Grammar(args) => grammar::run(args),
        Command::Eval(args) => eval::run(args),
    }
}

/// `asmc … | head` should stop quietly when `head` has read enough, as other Unix tools do,
/// instead of panicking on the closed pipe: Rust ignores SIGPIPE by default; restore it.
fn restore_default_sigpipe() {
    #[cfg(unix)]
    // SAFETY: setting a signal's disposition to its default has no preconditions.
    unsafe {
        libc::signal(libc::SIGPIPE, libc::SIG_DFL);
    }
}
