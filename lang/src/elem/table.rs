//! `asmc elem --format table`: a summary to read, not to parse.

use super::rep::ElemFile;
use crate::format_length::{decimals, in_table};
use std::fmt::Write as _;

pub fn to_table(file: &ElemFile) -> String {
    let mut out = String::new();
    let _ = writeln!(
        out,
        "{} model, length unit {} m, {} wall(s) (lengths in mm)",
        file.schema,
        file.length_unit_m,
        file.walls.len()
    );
    let vector = |v: &[f64; 3]| {
        format!(
            "({}, {}, {})",
            decimals(v[0], 6),
            decimals(v[1], 6),
            decimals(v[2], 6)
        )
    };
    let point = |v: &[f64; 3]| format!("({}, {}, {})", in_table(v[0]), in_table(v[1]), in_table(v[2]));
    for rep in &file.walls {
        let w = &rep.wall;
        let _ = writeln!(
            out,
            "\n{} {}  {}",
            w.ifc_class,
            w.id,
            w.name.as_deref().unwrap_or("(no name)")
        );
        let _ = writeln!(
            out,
            "  size       {} long x {} high x {} thick",
            in_table(w.length),
            in_table(w.height),
            in_table(w.thickness)
        );
        if let Some(storey) = &w.storey {
            let _ = writeln!(out, "  storey     {storey}");
        }
        let _ = writeln!(out, "  origin     {}", point(&w.origin));
        let _ = writeln!(
            out,
            "  axes       x {}  y {}  z {}",
            vector(&w.x_axis),
            vector(&w.y_axis),
            vector(&w.z_axis)
        );
        if rep.openings.is_empty() {
            let _ = writeln!(out, "  openings   none");
        }
        for (i, o) in rep.openings.iter().enumerate() {
            let _ = writeln!(
                out,
                "  {} x {}..{}  z {}..{}  ({} x {})  {} {}{}",
                if i == 0 { "openings  " } else { "          " },
                in_table(o.x_min),
                in_table(o.x_max),
                in_table(o.z_min),
                in_table(o.z_max),
                in_table(o.x_max - o.x_min),
                in_table(o.z_max - o.z_min),
                o.id,
                o.name.as_deref().unwrap_or(""),
                o.filling
                    .as_ref()
                    .map_or(String::new(), |f| format!(", filled by {f}"))
            );
        }
        for (i, c) in rep.clips.iter().enumerate() {
            let _ = writeln!(
                out,
                "  {} the plane through {}, normal {} (what lies below it is kept)",
                if i == 0 {
                    "top        cut by"
                } else {
                    "           and by"
                },
                point(&c.point),
                vector(&c.normal)
            );
        }
        match &rep.reference {
            None => {
                let _ = writeln!(out, "  reference  none");
            }
            Some(r) => {
                let _ = writeln!(
                    out,
                    "  reference  {} {}: face at x = {}, offset {} from the wall end; centroid {}, axis {}",
                    r.ifc_class,
                    r.id,
                    in_table(r.face_x),
                    in_table(r.offset),
                    point(&r.centroid),
                    vector(&r.axis)
                );
            }
        }
    }
    if !file.warnings.is_empty() {
        let _ = writeln!(out, "\n{} warning(s):", file.warnings.len());
        for w in &file.warnings {
            let at = w.line.map_or(String::new(), |l| format!(" (line {l})"));
            let _ = writeln!(out, "  {}{at}: {}", w.code, w.message);
        }
    }
    out
}
