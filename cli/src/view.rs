//! `asmc view`: a task spec as one self-contained HTML page, the wall in 3D (three.js, embedded)
//! with its laying order, its courses and each unit's record.
//!
//! The page needs no network: three.js (`assets/viewer/three.min.js`, see `update-three.sh`
//! there), the viewer (`assets/viewer/viewer.js`) and the spec's data are all inline. The data
//! is what the viewer draws, not the whole spec: the units in laying order, each with its
//! colour group, so that step k of the sequence is the first k units.

use crate::inputs::{self, Failure, RulesAndModel};
use asmrep::compile::Cut;
use asmrep::render::elevation::{BUILT_STROKE, CUT_FILL, LEVELLING_FILL, LINTEL_FILL, WHOLE_FILL};
use asmrep::spec::{SpecCourseKind, SpecKind, SpecOpening, SpecUnit, TaskSpec, UnitStatus};
use serde::Serialize;
use std::collections::HashMap;
use std::path::PathBuf;
use std::process::ExitCode;

const TEMPLATE: &str = include_str!("../assets/viewer/viewer.html");
const THREE: &str = include_str!("../assets/viewer/three.min.js");
const VIEWER: &str = include_str!("../assets/viewer/viewer.js");
const THREE_LICENSE: &str = include_str!("../assets/viewer/three.LICENSE");

/// Closers and bats have no colour of their own in the elevation (they are cuts there); in 3D
/// they are told apart from cuts to length.
const CLOSER_FILL: &str = "#d9822b";

#[derive(clap::Args)]
pub struct Args {
    /// The task spec (what `asmc compile` wrote); with `--ifc` or `--elem`, the rules to compile
    /// first (a `.asm` file or its AsmRep JSON).
    input: PathBuf,
    /// The geometry as ElemRep or ElemFile JSON: compile INPUT against it.
    #[arg(long)]
    elem: Option<PathBuf>,
    /// The geometry as an IFC model: compile INPUT against it.
    #[arg(long)]
    ifc: Option<PathBuf>,
    /// The wall, by IFC GlobalId, name or `#id` (needed when the model has several).
    #[arg(long)]
    wall: Option<String>,
    /// Where to write the HTML page (`-`: standard output).
    #[arg(short, long)]
    output: PathBuf,
}

pub fn run(args: Args) -> ExitCode {
    match view(args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(failure) => ExitCode::from(failure.code()),
    }
}

fn view(args: Args) -> Result<(), Failure> {
    let spec = RulesAndModel {
        rules: args.input.clone(),
        elem: args.elem,
        ifc: args.ifc,
        wall: args.wall,
    }
    .spec()?;
    let html = page(&spec).map_err(|why| {
        eprintln!("error: {}: {why}", args.input.display());
        Failure::Input
    })?;
    inputs::write_output(Some(&args.output), html.as_bytes())
}

/// The colour groups, in the order the page lists them.
const GROUPS: [Group; 6] = [
    Group {
        name: "whole",
        label: "whole",
        colour: WHOLE_FILL,
    },
    Group {
        name: "cut",
        label: "cut to length",
        colour: CUT_FILL,
    },
    Group {
        name: "closer",
        label: "closer or bat",
        colour: CLOSER_FILL,
    },
    Group {
        name: "levelling",
        label: "cut to height (levelling)",
        colour: LEVELLING_FILL,
    },
    Group {
        name: "lintel",
        label: "lintel",
        colour: LINTEL_FILL,
    },
    Group {
        name: "built",
        label: "built (measured)",
        colour: BUILT_STROKE,
    },
];

#[derive(Serialize)]
struct Group {
    name: &'static str,
    label: &'static str,
    colour: &'static str,
}

/// The colour groups by their place in [`GROUPS`].
#[derive(Clone, Copy)]
enum Colour {
    Whole,
    Cut,
    Closer,
    Levelling,
    Lintel,
    Built,
}

/// The index in [`GROUPS`] of a unit's colour: as in the elevation, a cut unit of a levelling
/// course is a levelling unit, whatever else was cut; a unit measured as built (a re-planned
/// spec) is shown apart from what is still planned.
fn group(unit: &SpecUnit, levelling: bool) -> usize {
    let colour = match (unit.status, unit.kind, unit.cut) {
        (Some(UnitStatus::Built), ..) => Colour::Built,
        (None, SpecKind::Whole, _) => Colour::Whole,
        (None, SpecKind::Lintel, _) => Colour::Lintel,
        (None, SpecKind::Cut, _) if levelling => Colour::Levelling,
        (None, SpecKind::Cut, Some(Cut::Length) | None) => Colour::Cut,
        (None, SpecKind::Cut, Some(_)) => Colour::Closer,
    };
    colour as usize
}

/// What the page draws.
#[derive(Serialize)]
struct Data<'a> {
    title: String,
    wall: WallData<'a>,
    courses: usize,
    groups: &'a [Group],
    /// In laying order.
    units: Vec<UnitData<'a>>,
}

#[derive(Serialize)]
struct WallData<'a> {
    id: &'a str,
    origin: [f64; 3],
    x_axis: [f64; 3],
    y_axis: [f64; 3],
    z_axis: [f64; 3],
    length: f64,
    height: f64,
    thickness: f64,
    openings: &'a [SpecOpening],
}

#[derive(Serialize)]
struct UnitData<'a> {
    id: &'a str,
    group: usize,
    kind: &'static str,
    #[serde(skip_serializing_if = "Option::is_none")]
    cut: Option<&'static str>,
    course: u32,
    size: [f64; 3],
    position: [f64; 3],
    orientation: [f64; 4],
    supports: &'a [String],
}

/// The page of `spec`, or why its units cannot be stepped through: the sequence must lay each
/// unit exactly once.
pub fn page(spec: &TaskSpec) -> Result<String, String> {
    let mut by_id: HashMap<&str, (usize, bool)> = HashMap::with_capacity(spec.units.len());
    for (i, unit) in spec.units.iter().enumerate() {
        if by_id.insert(&unit.id, (i, false)).is_some() {
            return Err(format!("two units have the id `{}`", unit.id));
        }
    }
    let levelling: Vec<u32> = spec
        .courses
        .iter()
        .filter(|c| c.kind == SpecCourseKind::Levelling)
        .map(|c| c.index)
        .collect();
    let mut units = Vec::with_capacity(spec.sequence.len());
    for id in &spec.sequence {
        let Some((index, laid)) = by_id.get_mut(id.as_str()) else {
            return Err(format!(
                "the sequence lays `{id}`, which is not a unit of the spec"
            ));
        };
        if *laid {
            return Err(format!("the sequence lays `{id}` twice"));
        }
        *laid = true;
        let unit = &spec.units[*index];
        units.push(UnitData {
            id: &unit.id,
            group: group(unit, levelling.contains(&unit.course)),
            kind: unit.kind.name(),
            cut: unit.cut.map(Cut::name),
            course: unit.course,
            size: unit.size,
            position: unit.position,
            orientation: unit.orientation,
            supports: &unit.supports,
        });
    }
    if let Some(missing) = spec.units.iter().find(|u| !by_id[u.id.as_str()].1) {
        return Err(format!("the sequence never lays `{}`", missing.id));
    }
    let wall = &spec.wall;
    let data = Data {
        title: format!("wall {}: {} units", wall.id, spec.units.len()),
        wall: WallData {
            id: &wall.id,
            origin: wall.origin,
            x_axis: wall.x_axis,
            y_axis: wall.y_axis,
            z_axis: wall.z_axis,
            length: wall.length,
            height: wall.height,
            thickness: wall.thickness,
            openings: &wall.openings,
        },
        courses: spec.courses.len(),
        groups: &GROUPS,
        units,
    };
    let json = serde_json::to_string(&data).map_err(|e| format!("cannot be written as JSON: {e}"))?;
    // `<` occurs in JSON only inside strings, where `\u003c` means the same: no id can end the
    // script element (`</script>`) or open a comment in it.
    let json = json.replace('<', "\\u003c");
    // Nothing is fetched (`default-src 'none'`) and only these two scripts run, whoever opens
    // the page: a browser, or the editor's webview.
    let csp = format!("'{}' '{}'", script_hash(THREE), script_hash(VIEWER));
    Ok(fill([&csp, THREE_LICENSE, THREE, &json, VIEWER]))
}

/// The markers of `viewer.html`, in their order there.
const MARKERS: [&str; 5] = [
    "{{CSP}}",
    "{{THREE_LICENSE}}",
    "{{THREE}}",
    "{{DATA}}",
    "{{VIEWER}}",
];

/// A script's source in a Content-Security-Policy: its SHA-256, in base64.
fn script_hash(script: &str) -> String {
    use base64::Engine as _;
    use sha2::Digest as _;
    let digest = sha2::Sha256::digest(script.as_bytes());
    format!(
        "sha256-{}",
        base64::engine::general_purpose::STANDARD.encode(digest)
    )
}

/// The template with each of [`MARKERS`] replaced by its value; the values are not searched
/// (three.js could contain anything).
fn fill(values: [&str; 5]) -> String {
    let mut out = String::with_capacity(TEMPLATE.len() + values.iter().map(|v| v.len()).sum::<usize>());
    let mut rest = TEMPLATE;
    for (marker, value) in MARKERS.iter().zip(values) {
        let (before, after) = rest
            .split_once(marker)
            .expect("viewer.html has every marker once, in order (tested)");
        out.push_str(before);
        out.push_str(value);
        rest = after;
    }
    out.push_str(rest);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_colour_is_the_group_of_its_name() {
        let colours = [
            (Colour::Whole, "whole"),
            (Colour::Cut, "cut"),
            (Colour::Closer, "closer"),
            (Colour::Levelling, "levelling"),
            (Colour::Lintel, "lintel"),
            (Colour::Built, "built"),
        ];
        assert_eq!(colours.len(), GROUPS.len());
        for (colour, name) in colours {
            assert_eq!(GROUPS[colour as usize].name, name);
        }
    }

    #[test]
    fn the_template_has_every_marker_once_in_order() {
        let mut at = 0;
        for marker in MARKERS {
            assert_eq!(TEMPLATE.matches(marker).count(), 1, "{marker}");
            let found = TEMPLATE.find(marker).unwrap();
            assert!(found >= at, "{marker} out of order");
            at = found;
        }
    }

    #[test]
    fn no_embedded_script_can_end_its_element() {
        for (name, text) in [
            ("three.min.js", THREE),
            ("viewer.js", VIEWER),
            ("LICENSE", THREE_LICENSE),
        ] {
            let lower = text.to_ascii_lowercase();
            // The licence stands in an HTML comment, the scripts in script elements.
            for end in ["</script", "<!--", "-->"] {
                assert!(!lower.contains(end), "{name} contains {end}");
            }
        }
    }
}
