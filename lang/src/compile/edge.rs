//! Step 4, the edge policy `C_edge = (s_min, J_range, ε_adj)` at both ends of a course's run.
//!
//! For the remainder ρ between the last whole unit and the end of the run (design step 4):
//! * ρ ≤ ε_adj: absorb it in the k head joints nearest that end, each widened by ρ/k, with k the
//!   smallest count keeping every joint ≤ J_range.max; the end unit then finishes flush;
//! * ρ ≥ j_h + s_min: append a cut unit of ρ − j_h, flush with the end;
//! * otherwise: re-divide the last k whole units and the remainder into k + 1 equal cut units,
//!   k the smallest count giving pieces ≥ s_min.
//!
//! Run ends carry no joint: every treatment leaves the end unit flush with the end. The two ends
//! of a run are planned start first; each may only use whole units the other left alone. If an
//! end has no feasible treatment (too few whole units: a short wall), the whole run is divided
//! into the fewest equal units no longer than the nominal one — still flush, still within
//! J_range — and the caller reports it.

use super::pattern::{Run, WholeUnits};
use super::EPS;
use crate::asmrep::AsmRep;

/// The parameters of the policy, in mm.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct EdgeRules {
    pub unit: f64,
    pub joint: f64,
    pub min_cut: f64,
    pub joint_max: f64,
    pub absorb: f64,
}

impl EdgeRules {
    pub fn new(rules: &AsmRep) -> EdgeRules {
        EdgeRules {
            unit: rules.block.length,
            joint: rules.pattern.head_joint,
            min_cut: rules.layout.edge.min_cut,
            joint_max: rules.layout.edge.joint_range.max,
            absorb: rules.layout.edge.absorb,
        }
    }
}

/// What was done at one end of a run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum EndTreatment {
    Flush,
    /// ρ spread over `joints` head joints.
    Absorbed {
        joints: usize,
    },
    /// A cut unit of `length` appended.
    CutAppended {
        length: f64,
    },
    /// `units` whole units and ρ re-divided into `units + 1` pieces of `piece`.
    Redivided {
        units: usize,
        piece: f64,
    },
}

impl EndTreatment {
    /// Whole units this treatment moves or replaces.
    fn claims(&self) -> usize {
        match *self {
            EndTreatment::Absorbed { joints } => joints,
            EndTreatment::Redivided { units, .. } => units,
            EndTreatment::Flush | EndTreatment::CutAppended { .. } => 0,
        }
    }
}

/// The result for one run.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Outcome {
    Ends {
        start: EndTreatment,
        end: EndTreatment,
    },
    /// No per-end treatment was feasible: the run was divided into `pieces` equal units.
    /// `had_whole_units` tells a policy failure from a run shorter than two units.
    Divided {
        pieces: usize,
        had_whole_units: bool,
    },
    /// The run is shorter than s_min: no unit fits, it stays empty.
    TooShort {
        length: f64,
    },
}

/// The fewest joints that absorb `rho` at one end, each widened by at most `widening`.
fn absorb_joints(rho: f64, r: &EdgeRules) -> Option<usize> {
    let widening = r.joint_max - r.joint;
    (rho <= r.absorb + EPS && widening > EPS).then(|| ((rho - EPS) / widening).ceil().max(1.0) as usize)
}

/// Plans one end with `rho` to resolve. `max_absorb` and `max_redivide` are the whole units this
/// end may move or replace.
fn plan_end(rho: f64, max_absorb: usize, max_redivide: usize, r: &EdgeRules) -> Option<EndTreatment> {
    if rho <= EPS {
        return Some(EndTreatment::Flush);
    }
    if let Some(k) = absorb_joints(rho, r).filter(|&k| k <= max_absorb) {
        return Some(EndTreatment::Absorbed { joints: k });
    }
    if rho >= r.joint + r.min_cut - EPS {
        return Some(EndTreatment::CutAppended {
            length: rho - r.joint,
        });
    }
    (1..=max_redivide).find_map(|k| {
        let piece = (k as f64 * r.unit - r.joint + rho) / (k as f64 + 1.0);
        (piece >= r.min_cut - EPS).then_some(EndTreatment::Redivided { units: k, piece })
    })
}

/// Both ends absorbing: the pair `(k_start, k_end)` with the smallest sum (then the smaller
/// k_start) such that every joint, counting the widening from both ends where their joints
/// overlap, stays ≤ J_range.max. (The design's worked example widens the two joints nearest
/// each end of a 4-unit course by 2.5 mm, which puts the shared middle joint at 15 mm, outside
/// 8..14; this rule instead spreads the 10 mm over all three joints, 13.33 mm each.)
fn absorb_both(rho_start: f64, rho_end: f64, n: usize, r: &EdgeRules) -> Option<(usize, usize)> {
    let (min_s, min_e) = (absorb_joints(rho_start, r)?, absorb_joints(rho_end, r)?);
    let joints = n.checked_sub(1)?;
    let widening = r.joint_max - r.joint + EPS;
    let feasible = |ks: usize, ke: usize| {
        let (a, b) = (rho_start / ks as f64, rho_end / ke as f64);
        if ks + ke <= joints {
            a.max(b) <= widening
        } else {
            a + b <= widening
        }
    };
    (min_s + min_e..=2 * joints).find_map(|sum| {
        let lowest = min_s.max(sum.saturating_sub(joints));
        let highest = joints.min(sum.saturating_sub(min_e));
        (lowest..=highest)
            .map(|ks| (ks, sum - ks))
            .find(|&(ks, ke)| feasible(ks, ke))
    })
}

/// Applies the policy to the whole units of `run`, appending the resulting pieces `(u0, u1)` in
/// increasing u to `out`.
pub fn apply(run: &Run, whole: &WholeUnits, r: &EdgeRules, out: &mut Vec<(f64, f64)>) -> Outcome {
    let n = whole.count;
    if n > 0 {
        let rho_start = whole.start_remainder(run);
        let rho_end = whole.end_remainder(run);
        let planned = match absorb_both(rho_start, rho_end, n, r) {
            Some((ks, ke)) => Some((
                EndTreatment::Absorbed { joints: ks },
                EndTreatment::Absorbed { joints: ke },
            )),
            None => plan_end(rho_start, n - 1, n, r).and_then(|start| {
                let taken = start.claims();
                let max_absorb = match start {
                    // The pair search found no shared split: the end may only use free joints.
                    EndTreatment::Absorbed { .. } => (n - 1).saturating_sub(taken),
                    _ => (n - 1).min(n - taken),
                };
                plan_end(rho_end, max_absorb, n - taken, r).map(|end| (start, end))
            }),
        };
        if let Some((start, end)) = planned {
            lay_ends(run, whole, r, start, end, rho_start, rho_end, out);
            return Outcome::Ends { start, end };
        }
    }
    divide_evenly(run, r, n > 0, out)
}

#[allow(clippy::too_many_arguments)]
fn lay_ends(
    run: &Run,
    whole: &WholeUnits,
    r: &EdgeRules,
    start: EndTreatment,
    end: EndTreatment,
    rho_start: f64,
    rho_end: f64,
    out: &mut Vec<(f64, f64)>,
) {
    let n = whole.count;
    let mut first_kept = 0;
    let mut last_kept = n;
    match start {
        EndTreatment::CutAppended { length } => out.push((run.start, run.start + length)),
        EndTreatment::Redivided { units, .. } => {
            equal_pieces(
                run.start,
                whole.start(units - 1) + r.unit,
                units + 1,
                r.joint,
                out,
            );
            first_kept = units;
        }
        EndTreatment::Flush | EndTreatment::Absorbed { .. } => {}
    }
    if let EndTreatment::Redivided { units, .. } = end {
        last_kept = n - units;
    }
    for i in first_kept..last_kept {
        let mut shift = 0.0;
        if let EndTreatment::Absorbed { joints } = start {
            if i < joints {
                shift -= rho_start * (joints - i) as f64 / joints as f64;
            }
        }
        if let EndTreatment::Absorbed { joints } = end {
            if i + joints >= n {
                shift += rho_end * (i + joints + 1 - n) as f64 / joints as f64;
            }
        }
        let u0 = whole.start(i) + shift;
        out.push((u0, u0 + r.unit));
    }
    match end {
        EndTreatment::CutAppended { length } => out.push((run.end - length, run.end)),
        EndTreatment::Redivided { units, .. } => {
            equal_pieces(whole.start(n - units), run.end, units + 1, r.joint, out);
        }
        EndTreatment::Flush | EndTreatment::Absorbed { .. } => {}
    }
}

/// The fewest pieces no longer than the unit that fill `length` with head joints between them.
pub fn fewest_pieces(length: f64, r: &EdgeRules) -> usize {
    ((length + r.joint) / (r.unit + r.joint) - EPS).ceil().max(1.0) as usize
}

/// `count` equal pieces filling `[from, to]` with head joints `joint` between them.
pub fn equal_pieces(from: f64, to: f64, count: usize, joint: f64, out: &mut Vec<(f64, f64)>) {
    let piece = (to - from - (count - 1) as f64 * joint) / count as f64;
    for i in 0..count {
        let u0 = from + i as f64 * (piece + joint);
        // The last piece ends exactly at `to`: no rounding sliver at the run's end.
        let u1 = if i + 1 == count { to } else { u0 + piece };
        out.push((u0, u1));
    }
}

fn divide_evenly(run: &Run, r: &EdgeRules, had_whole_units: bool, out: &mut Vec<(f64, f64)>) -> Outcome {
    let length = run.end - run.start;
    let pieces = fewest_pieces(length, r);
    let piece = (length - (pieces - 1) as f64 * r.joint) / pieces as f64;
    if piece < r.min_cut - EPS {
        return Outcome::TooShort { length };
    }
    equal_pieces(run.start, run.end, pieces, r.joint, out);
    Outcome::Divided {
        pieces,
        had_whole_units,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const NF: EdgeRules = EdgeRules {
        unit: 240.0,
        joint: 10.0,
        min_cut: 60.0,
        joint_max: 14.0,
        absorb: 5.0,
    };

    fn lay(start: f64, end: f64, phase: f64) -> (Vec<(f64, f64)>, Outcome) {
        let run = Run {
            origin: 0.0,
            dir: 1.0,
            start,
            end,
        };
        let whole = WholeUnits::new(&run, phase, 240.0, 250.0);
        let mut out = Vec::new();
        let outcome = apply(&run, &whole, &NF, &mut out);
        (out, outcome)
    }

    #[test]
    fn a_long_course_widens_only_the_two_joints_nearest_each_end() {
        let (units, _) = lay(0.0, 2000.0, 5.0);
        let joints: Vec<f64> = units.windows(2).map(|w| w[1].0 - w[0].1).collect();
        assert_eq!(joints, vec![12.5, 12.5, 10.0, 10.0, 10.0, 12.5, 12.5]);
        assert_eq!((units[0].0, units[7].1), (0.0, 2000.0));
    }

    #[test]
    fn worked_example_wall_center_unit_center_course_0_cuts_120_at_both_ends() {
        let (units, outcome) = lay(0.0, 1000.0, 380.0);
        assert_eq!(
            units,
            vec![
                (0.0, 120.0),
                (130.0, 370.0),
                (380.0, 620.0),
                (630.0, 870.0),
                (880.0, 1000.0)
            ]
        );
        let cut = EndTreatment::CutAppended { length: 120.0 };
        assert_eq!(outcome, Outcome::Ends { start: cut, end: cut });
    }

    #[test]
    fn worked_example_course_1_absorbs_both_5_mm_remainders_within_joint_range() {
        let (units, outcome) = lay(0.0, 1000.0, 505.0);
        let absorbed = EndTreatment::Absorbed { joints: 3 };
        assert_eq!(
            outcome,
            Outcome::Ends {
                start: absorbed,
                end: absorbed
            }
        );
        assert_eq!((units[0].0, units[3].1), (0.0, 1000.0));
        for w in units.windows(2) {
            assert!((w[1].0 - w[0].1 - 40.0 / 3.0).abs() < 1e-9, "{units:?}");
        }
        assert!(units.iter().all(|u| (u.1 - u.0 - 240.0).abs() < 1e-9));
    }

    #[test]
    fn worked_example_finish_face_1040_redivides_the_last_unit_into_two_of_135() {
        let (units, outcome) = lay(0.0, 1030.0, 0.0);
        assert_eq!(
            units,
            vec![
                (0.0, 240.0),
                (250.0, 490.0),
                (500.0, 740.0),
                (750.0, 885.0),
                (895.0, 1030.0)
            ]
        );
        assert_eq!(
            outcome,
            Outcome::Ends {
                start: EndTreatment::Flush,
                end: EndTreatment::Redivided {
                    units: 1,
                    piece: 135.0
                }
            }
        );
    }

    #[test]
    fn a_run_too_short_for_its_ends_is_divided_evenly_and_one_under_min_cut_stays_empty() {
        let (units, outcome) = lay(0.0, 300.0, 25.0);
        assert_eq!(units, vec![(0.0, 145.0), (155.0, 300.0)]);
        assert_eq!(
            outcome,
            Outcome::Divided {
                pieces: 2,
                had_whole_units: true
            }
        );
        assert_eq!(lay(0.0, 50.0, 0.0).1, Outcome::TooShort { length: 50.0 });
    }
}
