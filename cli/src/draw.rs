//! `asmc draw`: compile one wall and draw the rules as a shop drawing (the paper's Figure 2),
//! SVG or PNG by the output's extension, with the facts chosen to be written or only drawn.

use crate::inputs::{self, Failure};
use crate::raster::{svg_to_png, PngSize};
use asmrep::draw::{self, Degradation, Difficulty, DrawOptions, Language, Look, Note, UnitSystem};
use clap::builder::{PossibleValuesParser, TypedValueParser};
use std::path::PathBuf;
use std::process::ExitCode;

/// PNG resolution unless `--dpi` says otherwise: an A3 sheet 1984 px wide.
const DEFAULT_DPI: f32 = 120.0;

#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    inputs: inputs::RulesAndModel,
    /// Where to write the drawing: `.svg`, or `.png` (rasterised with the embedded font).
    #[arg(short, long)]
    output: PathBuf,
    /// Which facts the notes state in words: easy (all), medium (all but the bond and its
    /// offset), hard (only the edge policy, which no picture shows).
    #[arg(long, default_value = "medium", value_parser = parser::<Difficulty>(&Difficulty::ALL.map(Difficulty::name)))]
    difficulty: Difficulty,
    /// Facts to leave to the picture, after the difficulty's choice (comma-separated).
    #[arg(long, value_delimiter = ',', value_parser = parser::<Note>(&Note::ALL.map(Note::name)))]
    hide_note: Vec<Note>,
    /// Facts to state in words, after the difficulty's choice and --hide-note (comma-separated).
    #[arg(long, value_delimiter = ',', value_parser = parser::<Note>(&Note::ALL.map(Note::name)))]
    show_note: Vec<Note>,
    /// The project named in the title block.
    #[arg(long, default_value = "asmrep")]
    project: String,
    /// The drawing number in the title block.
    #[arg(long, default_value = "A-101")]
    drawing_no: String,
    /// What the lengths are written in: auto (the rule file's own units: feet and inches for rules
    /// written in `in`/`ft`, else millimetres), metric (mm) or imperial (feet and inches, to
    /// 1/16 in).
    #[arg(long, default_value = "auto", value_parser = PossibleValuesParser::new(["auto", "metric", "imperial"]))]
    units: String,
    /// The language of every word on the sheet: en (English), de (German), nl (Dutch).
    #[arg(long, default_value = "en", value_parser = parser::<Language>(&Language::ALL.map(Language::name)))]
    language: Language,
    /// Make the sheet harder to read (comma-separated): scanned (turned, blurred, grainy,
    /// unevenly lit), hand (wobbly strokes, a handwriting-like font), clipped (the bottom-right
    /// corner lost along a cut through detail A).
    #[arg(long, value_delimiter = ',', value_parser = parser::<Degradation>(&Degradation::ALL.map(Degradation::name)))]
    look: Vec<Degradation>,
    /// The seed of the look's randomness: the same seed gives the same bytes.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// PNG resolution in pixels per inch of the A3 sheet [default: 120, 1984 × 1403 px].
    #[arg(long)]
    dpi: Option<f32>,
}

/// A parser that accepts exactly `names` (listed in `--help`) and parses them with `FromStr`.
fn parser<T>(names: &[&'static str]) -> impl TypedValueParser<Value = T>
where
    T: std::str::FromStr + Clone + Send + Sync + 'static,
    T::Err: std::fmt::Debug,
{
    PossibleValuesParser::new(names.to_vec()).map(|s| s.parse::<T>().expect("a listed name"))
}

#[derive(Clone, Copy, PartialEq)]
enum Format {
    Svg,
    Png,
}

pub fn run(args: Args) -> ExitCode {
    match draw_wall(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => ExitCode::from(failure.code()),
    }
}

fn draw_wall(args: &Args) -> Result<(), Failure> {
    let format = match args.output.extension().and_then(|e| e.to_str()) {
        Some(e) if e.eq_ignore_ascii_case("svg") => Format::Svg,
        Some(e) if e.eq_ignore_ascii_case("png") => Format::Png,
        _ => {
            eprintln!(
                "error: cannot tell the format of {}: name the output `.svg` or `.png`",
                args.output.display()
            );
            return Err(Failure::Usage);
        }
    };
    if format == Format::Svg && args.dpi.is_some() {
        eprintln!(
            "error: --dpi sets the resolution of a PNG; {} is an SVG",
            args.output.display()
        );
        return Err(Failure::Usage);
    }
    let (rules, model) = args.inputs.read()?;
    let job = rules.with(&model);
    let wall = inputs::compile_one(&job, &model, inputs::Shown::All)?;
    let mut options = DrawOptions::new(args.difficulty);
    options.notes = args
        .hide_note
        .iter()
        .fold(options.notes, |n, &note| n.without(note));
    options.notes = args.show_note.iter().fold(options.notes, |n, &note| n.with(note));
    options.project.clone_from(&args.project);
    options.drawing_number.clone_from(&args.drawing_no);
    options.units = UnitSystem::choose(&args.units, rules.units).expect("clap checked the name");
    options.language = args.language;
    options.look = Look::new(args.look.iter().copied(), args.seed);
    let svg = draw::drawing_svg(
        &rules.rules,
        wall.elem,
        wall.layout.as_ref().expect("compile_one lays the wall"),
        &options,
    );
    let bytes = match format {
        Format::Svg => svg.into_bytes(),
        Format::Png => {
            let dpi = args.dpi.unwrap_or(DEFAULT_DPI);
            svg_to_png(&svg, PngSize::Dpi(dpi)).map_err(|e| {
                eprintln!("error: --dpi {dpi}: {e}");
                Failure::Usage
            })?
        }
    };
    inputs::write_file(&args.output, &bytes)
}
