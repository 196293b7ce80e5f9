//! A task spec on a page a person can review: the golden tests pin a large wall (a paper wall
//! has thousands of units) by this summary plus the SHA-256 of every full output, instead of
//! 200 KB snapshots nobody reads. Lengths are the spec's own numbers (metres, as written).

use asmrep::spec::{SpecKind, TaskSpec};
use std::collections::BTreeMap;
use std::fmt::Write as _;

/// Outputs up to this size are snapshotted in full; larger ones are summarised (and the
/// repository's snapshot limit, `tests/snapshot_sizes`, holds each snapshot to it).
pub const FULL_SNAPSHOT_MAX: usize = 64 * 1024;

/// The wall, counts per kind and per course (equal courses in one row), the cuts by name and
/// length along the wall, the
/// first and the last unit laid, and every diagnostic.
pub fn summary(spec: &TaskSpec) -> String {
    let mut out = String::new();
    let w = &spec.wall;
    let _ = writeln!(
        out,
        "wall {}: length {} m, height {} m, thickness {} m, {} opening(s)",
        w.id,
        w.length,
        w.height,
        w.thickness,
        w.openings.len()
    );
    for o in &w.openings {
        let _ = writeln!(
            out,
            "  opening {}: x {} .. {} m, z {} .. {} m",
            o.id, o.x_min, o.x_max, o.z_min, o.z_max
        );
    }
    let count = |kind| spec.units.iter().filter(|u| u.kind == kind).count();
    let (cut, lintels) = (count(SpecKind::Cut), count(SpecKind::Lintel));
    let courses = spec.units.iter().map(|u| u.course + 1).max().unwrap_or(0);
    let _ = writeln!(
        out,
        "units: {} ({} whole, {cut} cut{}) in {courses} courses; {} gaps",
        spec.units.len(),
        count(SpecKind::Whole),
        if lintels > 0 {
            format!(", {lintels} lintels")
        } else {
            String::new()
        },
        spec.gaps.len()
    );

    // Per course: (whole, cut, gaps), rows of equal counts merged.
    let mut per_course = vec![(0usize, 0usize, 0usize); courses as usize];
    for u in &spec.units {
        let row = &mut per_course[u.course as usize];
        match u.kind {
            SpecKind::Whole => row.0 += 1,
            SpecKind::Cut => row.1 += 1,
            // Counted on the units line; a lintel spans courses, so it has no row.
            SpecKind::Lintel => {}
        }
    }
    for g in &spec.gaps {
        if let Some(row) = per_course.get_mut(g.course as usize) {
            row.2 += 1;
        }
    }
    out.push_str("courses (whole, cut, gaps):\n");
    let mut start = 0;
    while start < per_course.len() {
        let end = (start..per_course.len())
            .find(|&c| per_course[c] != per_course[start])
            .unwrap_or(per_course.len());
        let (whole, cut, gaps) = per_course[start];
        let courses = if end - start == 1 {
            format!("{start}")
        } else {
            format!("{start}–{}", end - 1)
        };
        let _ = writeln!(out, "  {courses}: {whole}, {cut}, {gaps}");
        start = end;
    }

    // Keyed by the cut's name and the written text of its length along the wall (a closer's
    // is its width), which is the spec's number exactly.
    let mut cut_lengths: BTreeMap<(&str, String), (f64, usize)> = BTreeMap::new();
    for u in spec.units.iter().filter(|u| u.kind == SpecKind::Cut) {
        let along = if u.cut.is_some_and(|c| c.is_closer()) {
            u.size[1]
        } else {
            u.size[0]
        };
        let name = u.cut.map_or("cut", |c| c.name());
        cut_lengths
            .entry((name, along.to_string()))
            .or_insert((along, 0))
            .1 += 1;
    }
    let mut cut_lengths: Vec<(&str, f64, usize)> = cut_lengths
        .into_iter()
        .map(|((name, _), (along, count))| (name, along, count))
        .collect();
    cut_lengths.sort_by(|a, b| a.0.cmp(b.0).then(a.1.total_cmp(&b.1)));
    out.push_str("cuts (name length m × count):");
    for (name, length, count) in &cut_lengths {
        let _ = write!(out, " {name} {length} ×{count}");
    }
    out.push('\n');

    if let Some(l) = &spec.laying {
        let _ = writeln!(
            out,
            "laying: {} over {} m, {} stations, {} moves, {} courses ahead",
            l.strategy.name(),
            l.travel,
            l.stations,
            l.moves,
            l.lead_ahead
        );
    }
    let unit = |id: &str| spec.units.iter().find(|u| u.id == id);
    for (which, id) in [("first", spec.sequence.first()), ("last", spec.sequence.last())] {
        if let Some(u) = id.and_then(|id| unit(id)) {
            let _ = writeln!(
                out,
                "{which} laid: {}",
                serde_json::to_string(u).expect("a unit serialises")
            );
        }
    }
    for d in &spec.diagnostics {
        let _ = writeln!(
            out,
            "diagnostic: {}",
            serde_json::to_string(d).expect("a diagnostic serialises")
        );
    }
    out
}

/// `sha256 NAME HEX`, one line per output: pins the bytes of what the summary leaves out.
pub fn digests(outputs: &[(&str, &[u8])]) -> String {
    outputs
        .iter()
        .map(|(name, bytes)| format!("sha256 {name} {}\n", asmrep::spec::sha256_hex(bytes)))
        .collect()
}
