//! `asmc eval CASES_DIR`: the extraction benchmark (the paper's Table 1) for any model. Each case
//! folder names a ground-truth rule file and a wall; its drawing is made from them with
//! `asmc draw`'s code, formalized N times per model, and scored field by field.

use crate::formalize::EndpointArgs;
use crate::inputs;
use crate::raster::{svg_to_png, PngSize};
use asmrep::draw::{self, Degradation, Difficulty, DrawOptions, Language, Look, Note, UnitSystem};
use asmrep_formalize::client::{image_data_url, ChatModel, HttpChatModel};
use asmrep_formalize::eval::{self, evaluate, Case, FIELDS};
use asmrep_formalize::repair::{repairs_text, Drawing};
use serde::Deserialize;
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// The drawings are sent at this resolution: an A3 sheet 1984 px wide, as `asmc draw` makes it.
const DRAWING_DPI: f32 = 120.0;

#[derive(clap::Args)]
pub struct Args {
    /// A folder of case folders, each with a `case.json` (see examples/eval/README.md).
    cases: PathBuf,
    /// Formalization runs per drawing and model.
    #[arg(long, default_value_t = 10, value_parser = clap::value_parser!(u32).range(1..=1000))]
    runs: u32,
    /// The models to compare, each a column per drawing (repeat the flag, or separate by commas).
    #[arg(long = "model", env = "ASMREP_MODEL", value_delimiter = ',')]
    models: Vec<String>,
    #[command(flatten)]
    endpoint: EndpointArgs,
    /// Where to write the table, the per-run CSV, the drawings and every run's rules.
    #[arg(long, default_value = "eval-out")]
    out: PathBuf,
}

/// `case.json`: paths are relative to the case folder.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct CaseFile {
    /// The column heading, like `(a) stack`.
    label: String,
    /// The ground truth: a `.asm` rule file.
    rules: PathBuf,
    /// The wall, as IFC or as ElemRep JSON.
    #[serde(default)]
    ifc: Option<PathBuf>,
    #[serde(default)]
    elem: Option<PathBuf>,
    #[serde(default)]
    wall: Option<String>,
    /// Which facts the drawing writes out (`asmc draw --difficulty`).
    difficulty: String,
    #[serde(default)]
    hide_notes: Vec<String>,
    #[serde(default)]
    show_notes: Vec<String>,
    /// The drawing's units: `auto` (the rule file's own), `metric` or `imperial`.
    #[serde(default = "auto")]
    units: String,
    /// The language of the drawing's words: `en`, `de` or `nl`.
    #[serde(default = "english")]
    language: String,
    /// How the sheet looks (`asmc draw --look`): `scanned`, `hand`, `clipped`.
    #[serde(default)]
    look: Vec<String>,
    /// The look's seed (`asmc draw --seed`).
    #[serde(default)]
    seed: u64,
    /// The Table-1 rows this drawing is scored on.
    scored: Vec<String>,
}

fn auto() -> String {
    "auto".into()
}

fn english() -> String {
    Language::En.name().into()
}

pub fn run(args: Args) -> ExitCode {
    evaluate_cases(&args).unwrap_or_else(|code| code)
}

fn evaluate_cases(args: &Args) -> Result<ExitCode, ExitCode> {
    if args.models.is_empty() {
        return Err(args.endpoint.config(None).err().unwrap_or(ExitCode::from(2)));
    }
    let configs = args
        .models
        .iter()
        .map(|m| args.endpoint.config(Some(m)))
        .collect::<Result<Vec<_>, _>>()?;
    let cases = read_cases(&args.cases)?;
    create_dir(&args.out.join("drawings"))?;
    for case in &cases {
        write(
            &args.out.join("drawings").join(format!("{}.png", case.0.name)),
            &case.1,
        )?;
    }
    let cases: Vec<Case> = cases.into_iter().map(|(case, _)| case).collect();
    let clients: Vec<HttpChatModel> = configs.into_iter().map(HttpChatModel::new).collect();
    let models: Vec<(String, &dyn ChatModel)> = args
        .models
        .iter()
        .cloned()
        .zip(clients.iter().map(|c| c as &dyn ChatModel))
        .collect();
    let request = args.endpoint.request();
    let total = cases.len() * models.len() * args.runs as usize;
    let mut finished = 0;
    let results = evaluate(&cases, &models, args.runs, &request, &mut |case, model, run| {
        finished += 1;
        let state = match (&run.rules, &run.error) {
            (_, Some(error)) => format!("endpoint failed: {}", error.lines().next().unwrap_or("")),
            (Some(_), None) => format!("valid after {}", repairs_text(run.repairs)),
            (None, None) => format!("not valid after {}", repairs_text(run.repairs)),
        };
        eprintln!(
            "[{finished}/{total}] {} · {model} · run {}: {state}",
            case.label, run.index
        );
    })
    .map_err(|e| {
        eprintln!(
            "error: {e}\n  the benchmark stopped: the endpoint failed {} times in a row",
            eval::MAX_FAILURES_IN_A_ROW
        );
        ExitCode::from(2)
    })?;
    for run in &results.runs {
        let dir = args
            .out
            .join("runs")
            .join(&cases[run.case].name)
            .join(path_safe(&results.models[run.model]));
        create_dir(&dir)?;
        write(&dir.join(format!("run-{}.asm", run.index)), run.text.as_bytes())?;
    }
    let table = format!(
        "Field-wise extraction accuracy (k correct / n valid runs): {} run(s) per drawing and model, \
         {} mode, at most {}.\n\n{}",
        args.runs,
        request.form.name(),
        repairs_text(request.max_repairs),
        results.markdown(&cases)
    );
    write(&args.out.join("table.md"), table.as_bytes())?;
    write(&args.out.join("results.csv"), results.csv(&cases).as_bytes())?;
    inputs::print(table.as_bytes()).map_err(|failure| ExitCode::from(failure.code()))?;
    Ok(ExitCode::SUCCESS)
}

/// Every case folder of `dir`, by name, with its drawing as PNG.
fn read_cases(dir: &Path) -> Result<Vec<(Case, Vec<u8>)>, ExitCode> {
    let entries = std::fs::read_dir(dir).map_err(|e| {
        eprintln!("error: cannot read the cases folder {}: {e}", dir.display());
        ExitCode::from(2)
    })?;
    let mut folders: Vec<PathBuf> = entries
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.join("case.json").is_file())
        .collect();
    folders.sort();
    if folders.is_empty() {
        eprintln!(
            "error: {} holds no case folder (a folder with a case.json)\n  hint: see examples/eval",
            dir.display()
        );
        return Err(ExitCode::from(2));
    }
    folders.iter().map(|folder| read_case(folder)).collect()
}

fn read_case(folder: &Path) -> Result<(Case, Vec<u8>), ExitCode> {
    let Sheet { file, rules, svg } = read_sheet(folder)?;
    let path = folder.join("case.json");
    let bad = |what: String| {
        eprintln!("error: {}: {what}", path.display());
        ExitCode::from(2)
    };
    let mut scored = file
        .scored
        .iter()
        .map(|name| {
            eval::field(name).ok_or_else(|| {
                let names: Vec<&str> = FIELDS.iter().map(|f| f.name).collect();
                bad(format!(
                    "`{name}` is not a scored field; the fields are {}",
                    names.join(", ")
                ))
            })
        })
        .collect::<Result<Vec<_>, _>>()?;
    let png = svg_to_png(&svg, PngSize::Dpi(DRAWING_DPI)).map_err(|e| bad(e.to_string()))?;
    let name = folder
        .file_name()
        .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
    let drawing = Drawing {
        name: format!("{name}.png"),
        image_data_url: image_data_url(&png).expect("the rasteriser writes PNG"),
    };
    scored.sort_by_key(|f| FIELDS.iter().position(|g| std::ptr::eq(g, *f)));
    Ok((
        Case {
            name,
            label: file.label,
            truth: rules.rules,
            drawing,
            scored,
        },
        png,
    ))
}

/// A case's drawing, made from its rules and wall as `asmc draw` makes it.
pub(crate) struct Sheet {
    file: CaseFile,
    rules: inputs::Rules,
    pub svg: String,
}

pub(crate) fn read_sheet(folder: &Path) -> Result<Sheet, ExitCode> {
    let path = folder.join("case.json");
    let bad = |what: String| {
        eprintln!("error: {}: {what}", path.display());
        ExitCode::from(2)
    };
    let text = crate::files::read_text(&path, crate::files::Kind::Drawing).map_err(|e| bad(e.to_string()))?;
    let file: CaseFile = serde_json::from_str(&text).map_err(|e| bad(e.to_string()))?;
    let mut options = DrawOptions::new(file.difficulty.parse::<Difficulty>().map_err(bad)?);
    for name in &file.hide_notes {
        options.notes = options.notes.without(name.parse::<Note>().map_err(bad)?);
    }
    for name in &file.show_notes {
        options.notes = options.notes.with(name.parse::<Note>().map_err(bad)?);
    }
    let looks = file
        .look
        .iter()
        .map(|name| name.parse::<Degradation>().map_err(bad))
        .collect::<Result<Vec<_>, _>>()?;
    options.look = Look::new(looks, file.seed);
    let code = |failure: inputs::Failure| ExitCode::from(failure.code());
    let rules = inputs::read_rules(&folder.join(&file.rules)).map_err(code)?;
    let model = inputs::read_model(
        file.elem.as_ref().map(|p| folder.join(p)).as_ref(),
        file.ifc.as_ref().map(|p| folder.join(p)).as_ref(),
        file.wall.as_deref(),
    )
    .map_err(code)?;
    options.units = UnitSystem::choose(&file.units, rules.units).map_err(bad)?;
    options.language = file.language.parse::<Language>().map_err(bad)?;
    let job = rules.with(&model);
    let wall = inputs::compile_one(&job, &model, inputs::Shown::Errors).map_err(code)?;
    let svg = draw::drawing_svg(
        &rules.rules,
        wall.elem,
        wall.layout.as_ref().expect("compile_one lays the wall"),
        &options,
    );
    Ok(Sheet { file, rules, svg })
}

/// A model name as a folder name (`qwen2.5vl:7b` → `qwen2.5vl_7b`).
fn path_safe(name: &str) -> String {
    name.chars()
        .map(|c| {
            if c.is_ascii_alphanumeric() || "._-".contains(c) {
                c
            } else {
                '_'
            }
        })
        .collect()
}

fn create_dir(dir: &Path) -> Result<(), ExitCode> {
    std::fs::create_dir_all(dir).map_err(|e| {
        eprintln!("error: cannot create {}: {e}", dir.display());
        ExitCode::from(2)
    })
}

fn write(path: &Path, bytes: &[u8]) -> Result<(), ExitCode> {
    inputs::write_file(path, bytes).map_err(|failure| ExitCode::from(failure.code()))
}
