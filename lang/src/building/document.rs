//! `building.json`, what `asmc build` writes beside the walls' task specs: the storeys, the
//! walls and where their specs are, the junctions and how each is laid, what carries what
//! across walls, and one laying order for the whole building. Lengths in metres, like the
//! specs; the records of long lists one per line.

use super::assemble::{Across, Step};
use serde::{Deserialize, Serialize};
use std::io::{self, Write};

pub const FORMAT: &str = "asmrep.building/1";

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Building {
    pub format: String,
    pub length_unit: String,
    pub source: BuildingSource,
    pub storeys: Vec<Storey>,
    pub walls: Vec<BuildingWall>,
    /// Walls no `[[walls]]` entry of the project matched: not laid.
    pub unmatched: Vec<String>,
    pub junctions: Vec<BuildingJunction>,
    pub totals: Totals,
    /// Units carried by units of another wall, at bonded junctions.
    pub carried_across: Vec<Across>,
    pub sequence: Vec<Step>,
}

#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BuildingSource {
    pub project: String,
    pub model: String,
    pub model_sha256: String,
}

/// Walls standing on one level: by the storey that contains them in the model, else by the
/// height of their base.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Storey {
    pub name: String,
    /// The lowest base of its walls, m.
    pub base: f64,
    pub walls: Vec<String>,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BuildingWall {
    pub id: String,
    pub name: Option<String>,
    /// The rule file that lays it, as the project names it.
    pub rules: String,
    /// Its task spec, relative to `building.json`; `null` when errors stopped it.
    pub spec: Option<String>,
    pub units: usize,
    pub cuts: usize,
    pub ties: usize,
    pub warnings: usize,
    pub errors: usize,
}

#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BuildingJunction {
    /// `corner`, `tee` or `cross`.
    pub kind: String,
    /// `bonded` or `butt`.
    pub bond: String,
    pub walls: [String; 2],
    pub angle_deg: f64,
    /// Where the walls' centre lines cross, at the higher base, m.
    pub point: [f64; 3],
    /// Bonded: the wall that runs through (or enters, or passes) in even courses; the other
    /// does so in odd ones. Butt: the wall that runs on; the other stops against it, tied.
    pub first: String,
}

#[derive(Debug, Clone, PartialEq, Eq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Totals {
    pub walls: usize,
    pub laid: usize,
    pub units: usize,
    pub cuts: usize,
    pub junctions: usize,
    pub bonded: usize,
    pub butt: usize,
    pub ties: usize,
    pub warnings: usize,
    pub errors: usize,
}

impl Building {
    /// Writes it: its small parts pretty-printed, its long lists a record per line.
    pub fn write<W: Write + ?Sized>(&self, w: &mut W) -> io::Result<()> {
        let mut out = io::BufWriter::new(w);
        writeln!(out, "{{")?;
        writeln!(out, "  \"format\": {},", serde_json::to_string(&self.format)?)?;
        writeln!(
            out,
            "  \"length_unit\": {},",
            serde_json::to_string(&self.length_unit)?
        )?;
        writeln!(out, "  \"source\": {},", serde_json::to_string(&self.source)?)?;
        lines(&mut out, "storeys", &self.storeys, false)?;
        lines(&mut out, "walls", &self.walls, false)?;
        lines(&mut out, "unmatched", &self.unmatched, false)?;
        lines(&mut out, "junctions", &self.junctions, false)?;
        writeln!(out, "  \"totals\": {},", serde_json::to_string(&self.totals)?)?;
        lines(&mut out, "carried_across", &self.carried_across, false)?;
        lines(&mut out, "sequence", &self.sequence, true)?;
        writeln!(out, "}}")?;
        out.flush()
    }
}

fn lines<W: Write, T: Serialize>(out: &mut W, key: &str, items: &[T], last: bool) -> io::Result<()> {
    write!(out, "  \"{key}\": [")?;
    for (i, item) in items.iter().enumerate() {
        write!(
            out,
            "{}    {}",
            if i == 0 { "\n" } else { ",\n" },
            serde_json::to_string(item)?
        )?;
    }
    let close = if items.is_empty() { "]" } else { "\n  ]" };
    writeln!(out, "{close}{}", if last { "" } else { "," })
}
