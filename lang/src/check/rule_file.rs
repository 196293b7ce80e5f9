//! The AsmRep written back as the rule file it stands for, and checked by the same checker as
//! `asmc check`: rules that come as JSON (an AsmRep file, the rules inside a task spec) are held
//! to what a rule file could give (no negative head joint, no joint range upside down).

use super::{analyze, StdlibOnly};
use crate::asmrep::AsmRep;
use crate::diagnostic::{Diagnostic, Severity};
use crate::SourceFile;
use std::fmt::Write as _;

/// The errors the checker finds in `rules`, their spans in [`rule_file`]'s text.
pub fn recheck(rules: &AsmRep) -> Vec<Diagnostic> {
    let file = SourceFile::new("rules", rule_file(rules));
    analyze(&file, &StdlibOnly)
        .diagnostics
        .into_iter()
        .filter(|d| d.severity == Severity::Error)
        .collect()
}

/// `rules` as a rule file: every field written out, lengths in mm as the AsmRep holds them.
pub fn rule_file(rules: &AsmRep) -> String {
    let (b, p, l) = (&rules.block, &rules.pattern, &rules.layout);
    let (edge, gauge) = (&l.edge, &l.gauge);
    let mut t = String::from("asmrep 1\n\nblock {\n");
    let line = |t: &mut String, field: &str, value: String| {
        writeln!(t, "    {field} = {value}").unwrap();
    };
    line(
        &mut t,
        "size",
        format!("{} x {} x {}", mm(b.length), mm(b.width), mm(b.height)),
    );
    if let Some(material) = &b.material {
        line(&mut t, "material", quoted(material));
    }
    t.push_str("}\n\npattern {\n");
    line(&mut t, "bond", name(&p.bond));
    line(&mut t, "offset", p.offset.to_string());
    line(&mut t, "head_joint", mm(p.head_joint));
    line(&mut t, "bed_joint", mm(p.bed_joint));
    line(&mut t, "overlap", mm(p.overlap));
    if let Some(collar_joint) = p.collar_joint {
        line(&mut t, "collar_joint", mm(collar_joint));
    }
    for course in &p.courses {
        t.push_str(&crate::syntax::format::course_section(course, "    "));
    }
    t.push_str("}\n\nlayout {\n");
    line(&mut t, "align", name(&l.align));
    if let Some(opening) = &l.opening {
        line(&mut t, "opening", quoted(opening));
    }
    line(&mut t, "anchor", name(&l.anchor));
    line(&mut t, "mode", name(&l.mode));
    line(&mut t, "shift", mm(l.shift));
    line(&mut t, "junction", name(&l.junction));
    t.push_str("    edge {\n");
    line(&mut t, "    min_cut", mm(edge.min_cut));
    line(
        &mut t,
        "    joint_range",
        range(edge.joint_range.min, edge.joint_range.max),
    );
    line(&mut t, "    absorb", mm(edge.absorb));
    line(&mut t, "    narrow_pier", name(&edge.narrow_pier));
    t.push_str("    }\n    gauge {\n");
    line(
        &mut t,
        "    bed_joint_range",
        range(gauge.bed_joint_range.min, gauge.bed_joint_range.max),
    );
    line(&mut t, "    levelling", name(&gauge.levelling));
    line(&mut t, "    levelling_min", mm(gauge.levelling_min));
    line(&mut t, "    tolerance", mm(gauge.tolerance));
    line(&mut t, "    top", name(&gauge.top));
    line(&mut t, "    rake", name(&gauge.rake));
    t.push_str("    }\n}\n\nlintel {\n");
    line(&mut t, "courses", rules.lintel.courses.to_string());
    line(&mut t, "bearing", mm(rules.lintel.bearing));
    if let Some(material) = &rules.lintel.material {
        line(&mut t, "material", quoted(material));
    }
    let sequence = &rules.sequence;
    t.push_str("}\n\nsequence {\n");
    line(&mut t, "strategy", name(&sequence.strategy));
    line(&mut t, "reach", mm(sequence.reach));
    line(&mut t, "lead", sequence.lead.to_string());
    t.push_str("}\n");
    t
}

/// A length as the language writes it: the shortest decimal that reads back as the same f64.
fn mm(v: f64) -> String {
    format!("{v} mm")
}

fn range(min: f64, max: f64) -> String {
    format!("{} .. {}", mm(min), mm(max))
}

/// An enum value by its name in the AsmRep JSON, which is its name in the language.
fn name(value: &impl serde::Serialize) -> String {
    serde_json::to_value(value)
        .ok()
        .and_then(|v| v.as_str().map(String::from))
        .unwrap_or_default()
}

/// A string literal: the language's strings take JSON's escapes.
fn quoted(text: &str) -> String {
    serde_json::to_string(text).unwrap_or_default()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::asmrep::{Closer, Course, CourseLay};

    fn paper_rules() -> AsmRep {
        let file = SourceFile::new(
            "b.asm",
            include_str!("../../../examples/b_running_wall_center.asm"),
        );
        analyze(&file, &StdlibOnly).asmrep.expect("the example checks")
    }

    #[test]
    fn the_rule_file_of_checked_rules_checks_and_lowers_to_the_same_rules() {
        let rules = paper_rules();
        let text = rule_file(&rules);
        let again = analyze(&SourceFile::new("again.asm", text.clone()), &StdlibOnly);
        assert_eq!(again.asmrep.as_ref(), Some(&rules), "{text}");
    }

    #[test]
    fn the_rule_file_of_a_bond_with_courses_lowers_to_the_same_rules() {
        let mut rules = paper_rules();
        rules.pattern.bond = crate::asmrep::Bond::Custom;
        rules.pattern.offset = 0.0;
        rules.pattern.collar_joint = Some(12.5);
        rules.pattern.courses = vec![
            Course {
                lay: CourseLay::Header,
                shift: 0.1,
                closer: Closer::None,
            },
            Course {
                lay: CourseLay::Stretcher,
                shift: 0.75,
                closer: Closer::QueenCloser,
            },
        ];
        let text = rule_file(&rules);
        let again = analyze(&SourceFile::new("again.asm", text.clone()), &StdlibOnly);
        assert_eq!(again.asmrep.as_ref(), Some(&rules), "{text}");
    }

    #[test]
    fn a_negative_head_joint_does_not_check() {
        let mut rules = paper_rules();
        rules.pattern.head_joint = -10.0;
        let errors = recheck(&rules);
        assert!(
            errors.iter().any(|d| d.message.contains("head_joint")),
            "{errors:#?}"
        );
    }

    /// The laying order is held to the checker too: JSON rules cannot ask for no reach or
    /// leads of no courses.
    #[test]
    fn a_sequence_without_reach_or_lead_does_not_check() {
        let mut rules = paper_rules();
        rules.sequence.strategy = crate::asmrep::Strategy::ReachWindows;
        rules.sequence.reach = 1500.0;
        let text = rule_file(&rules);
        let again = analyze(&SourceFile::new("again.asm", text.clone()), &StdlibOnly);
        assert_eq!(again.asmrep.as_ref(), Some(&rules), "{text}");
        rules.sequence.reach = 0.0;
        rules.sequence.lead = 0;
        let errors = recheck(&rules);
        for field in ["`reach`", "`lead`"] {
            assert!(
                errors.iter().any(|d| d.message.contains(field)),
                "{field}: {errors:#?}"
            );
        }
    }
}
