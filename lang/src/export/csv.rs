//! The cut list and material take-off, as a mason reads it: one row per unit in laying order,
//! then the totals per kind and size. Lengths in millimetres (what the saw and the tape
//! measure say), rounded to 0.1 mm; the header comment names the wall and the rules.

use super::{cut_length, in_sequence, predecessors};
use crate::compile::Cut;
use crate::format_length::in_cut_list;
use crate::spec::{SpecKind, TaskSpec};
use std::collections::BTreeMap;
use std::fmt::Write as _;

pub fn to_csv(spec: &TaskSpec) -> String {
    let mut out = String::new();
    let units = in_sequence(spec);
    let _ = writeln!(
        out,
        "# asmrep cut list: wall {}, rules {}; lengths in mm",
        spec.wall.id, spec.source.rules
    );
    // `after`: the ids that must be laid first (the precedence graph), space-separated.
    out.push_str("sequence,id,course,kind,cut,length_mm,width_mm,height_mm,cut_length_mm,after\n");
    // (kind, l, w, h in 0.1 mm) → count; BTreeMap for a stable order: whole before cut, small to large.
    let mut totals: BTreeMap<(u8, i64, i64, i64), usize> = BTreeMap::new();
    for (index, unit) in units.iter().enumerate() {
        let [l, w, h] = unit.size.map(tenths_of_mm);
        let cut = cut_length(unit)
            .map(|c| in_cut_list(tenths_of_mm(c)))
            .unwrap_or_default();
        let after = predecessors(spec, unit).join(" ");
        let _ = writeln!(
            out,
            "{index},{},{},{},{},{},{},{},{cut},{after}",
            unit.id,
            unit.course,
            unit.kind.name(),
            unit.cut.map_or("", Cut::name),
            in_cut_list(l),
            in_cut_list(w),
            in_cut_list(h)
        );
        *totals.entry((kind_rank(unit.kind), l, w, h)).or_default() += 1;
    }
    out.push('\n');
    out.push_str("# totals per kind and size\n");
    out.push_str("kind,length_mm,width_mm,height_mm,count\n");
    for ((rank, l, w, h), count) in &totals {
        let kind = KINDS[usize::from(*rank)].name();
        let _ = writeln!(
            out,
            "{kind},{},{},{},{count}",
            in_cut_list(*l),
            in_cut_list(*w),
            in_cut_list(*h)
        );
    }
    let count_of = |kind: SpecKind| units.iter().filter(|u| u.kind == kind).count();
    let _ = writeln!(out, "all whole,,,,{}", count_of(SpecKind::Whole));
    let _ = writeln!(out, "all cut,,,,{}", count_of(SpecKind::Cut));
    // The closers and bats by name, as the mason orders them cut.
    for cut in Cut::ALL {
        let count = units.iter().filter(|u| u.cut == Some(cut)).count();
        if count > 0 {
            let _ = writeln!(out, "all {},,,,{count}", cut.name());
        }
    }
    // Only walls with openings have lintels: the row is left out where it would say 0.
    let lintels = count_of(SpecKind::Lintel);
    if lintels > 0 {
        let _ = writeln!(out, "all lintel,,,,{lintels}");
    }
    let _ = writeln!(out, "all units,,,,{}", units.len());
    out
}

/// The kinds in the order the totals list them.
const KINDS: [SpecKind; 3] = [SpecKind::Whole, SpecKind::Cut, SpecKind::Lintel];

fn kind_rank(kind: SpecKind) -> u8 {
    KINDS
        .iter()
        .position(|&k| k == kind)
        .expect("every kind is listed") as u8
}

/// Metres to a whole number of tenths of a millimetre.
fn tenths_of_mm(metres: f64) -> i64 {
    (metres * 10_000.0).round() as i64
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lengths_print_in_mm_to_a_tenth() {
        assert_eq!(in_cut_list(tenths_of_mm(0.24)), "240");
        assert_eq!(in_cut_list(tenths_of_mm(0.1352)), "135.2");
        assert_eq!(in_cut_list(tenths_of_mm(0.00004)), "0");
    }
}
