//! Property tests of the project file: random `[[walls]]` tables written as TOML, read back,
//! give every wall the first rule an independent reading of the match says (thickness within
//! 0.5 mm, whatever the unit it is written in; name by prefix glob; class with `IfcWall`'s
//! cases); and no text makes the reader or the assignment panic.

use asmrep::elem::{ElemRep, Wall};
use asmrep::project::{self, Project};
use asmrep::SourceFile;
use proptest::prelude::*;

const CLASSES: [&str; 3] = ["IfcWall", "IfcWallStandardCase", "IfcWallElementedCase"];
const PREFIXES: [&str; 3] = ["Ext-", "Int-", "E"];

/// One `[[walls]]` table: a thickness in whole mm, written in `unit`; a name prefix (the glob
/// `prefix*`); a class in some case.
#[derive(Debug, Clone)]
struct Rule {
    thickness: Option<(u32, &'static str)>,
    prefix: Option<&'static str>,
    class: Option<(&'static str, bool)>,
}

fn rule() -> impl Strategy<Value = Rule> {
    let thickness = prop::option::of((
        prop::sample::select(vec![115u32, 240, 300]),
        prop::sample::select(vec!["mm", "cm", "m"]),
    ));
    let prefix = prop::option::of(prop::sample::select(PREFIXES.to_vec()));
    let class = prop::option::of((prop::sample::select(CLASSES.to_vec()), any::<bool>()));
    (thickness, prefix, class).prop_map(|(thickness, prefix, class)| Rule {
        thickness,
        prefix,
        class,
    })
}

/// A wall: thickness near one of the rules' (off by up to ±0.9 mm), a name, a class.
fn wall() -> impl Strategy<Value = (f64, String, &'static str)> {
    (
        prop::sample::select(vec![115.0, 240.0, 300.0]),
        -0.9f64..0.9,
        prop::sample::select(vec!["Ext-1", "Int-2", "E", "X-3", "ext-1"]),
        prop::sample::select(CLASSES.to_vec()),
    )
        .prop_map(|(t, off, name, class)| (t + off, name.to_string(), class))
}

fn toml(rules: &[Rule]) -> String {
    let mut text = String::from("model = \"model.json\"\n");
    for (i, r) in rules.iter().enumerate() {
        let mut keys = Vec::new();
        if let Some((mm, unit)) = r.thickness {
            let value = match unit {
                "cm" => format!("{}", f64::from(mm) / 10.0),
                "m" => format!("{}", f64::from(mm) / 1000.0),
                _ => mm.to_string(),
            };
            keys.push(format!("thickness = \"{value} {unit}\""));
        }
        if let Some(prefix) = r.prefix {
            keys.push(format!("name = \"{prefix}*\""));
        }
        if let Some((class, upper)) = r.class {
            let class = if upper {
                class.to_uppercase()
            } else {
                class.to_lowercase()
            };
            keys.push(format!("class = \"{class}\""));
        }
        text.push_str(&format!(
            "\n[[walls]]\nmatch = {{ {} }}\nrules = \"r{i}.asm\"\n",
            keys.join(", ")
        ));
    }
    text
}

/// The match read independently of the reader.
fn expected(r: &Rule, (thickness, name, class): &(f64, String, &str)) -> bool {
    r.thickness
        .is_none_or(|(mm, _)| (thickness - f64::from(mm)).abs() <= 0.5)
        && r.prefix.is_none_or(|p| name.starts_with(p))
        && r.class.is_none_or(|(c, _)| c == *class || c == "IfcWall")
}

fn rep(i: usize, (thickness, name, class): &(f64, String, &'static str)) -> ElemRep {
    ElemRep {
        wall: Wall {
            id: format!("w{i}"),
            name: Some(name.clone()),
            ifc_class: class.to_string(),
            storey: None,
            origin: [0.0; 3],
            x_axis: [1.0, 0.0, 0.0],
            y_axis: [0.0, 1.0, 0.0],
            z_axis: [0.0, 0.0, 1.0],
            length: 1000.0,
            height: 1000.0,
            thickness: *thickness,
        },
        openings: Vec::new(),
        reference: None,
        clips: Vec::new(),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(256))]

    #[test]
    fn each_wall_gets_the_first_rule_that_matches(
        rules in prop::collection::vec(rule(), 0..6),
        walls in prop::collection::vec(wall(), 0..12),
    ) {
        let text = toml(&rules);
        let (project, diagnostics) = project::parse(&SourceFile::new("asmrep.toml", text.clone()));
        let project = project.unwrap_or_else(|| panic!("{diagnostics:#?}\n{text}"));
        prop_assert_eq!(project.walls.len(), rules.len());
        let reps: Vec<ElemRep> = walls.iter().enumerate().map(|(i, w)| rep(i, w)).collect();
        let assigned = project.assign(&reps);
        prop_assert_eq!(assigned.len(), walls.len());
        for (w, got) in walls.iter().zip(&assigned) {
            let want = rules.iter().position(|r| expected(r, w));
            prop_assert_eq!(*got, want, "{:?}\n{}", w, text);
        }
        let unmatched = Project::unmatched(&assigned, &reps);
        let want: Vec<String> = assigned
            .iter()
            .enumerate()
            .filter(|(_, a)| a.is_none())
            .map(|(i, _)| format!("w{i}"))
            .collect();
        prop_assert_eq!(unmatched, want);
    }

    /// Any text, TOML or not: diagnostics, never a panic; spans inside the text.
    #[test]
    fn no_text_makes_the_reader_panic(text in "(model|walls|\\[\\[walls\\]\\]|match|rules|thickness|name|class|=|\\{|\\}|\"|'| |\n|,|[a-z0-9 .*?/-]{0,6}){0,40}") {
        let (project, diagnostics) = project::parse(&SourceFile::new("asmrep.toml", text.clone()));
        for d in &diagnostics {
            if let Some(span) = d.span {
                prop_assert!(span.start <= span.end && span.end <= text.len(), "{:?}", d);
            }
        }
        if let Some(project) = project {
            let walls = [rep(0, &(300.0, "x".into(), "IfcWall"))];
            prop_assert_eq!(project.assign(&walls).len(), 1);
        }
    }
}
