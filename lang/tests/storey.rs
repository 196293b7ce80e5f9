//! A wall's storey as the IFC reader finds it, on the `corner_walls` fixture changed three
//! ways: the walls held by a space that is part of the storey, by a storey without a name, and
//! by the building (no storey at all).

use asmrep::elem::{self, ExtractOptions};

const FIXTURE: &str = include_str!("../../tests/fixtures/ifc/corner_walls.ifc");
const CONTAINMENT: &str = "#252=IFCRELCONTAINEDINSPATIALSTRUCTURE('1vs4r76vz9nhmUhGronzMT',$,$,$,(#50,#74,#94,#118,#138,#162,#182,#206,#226,#250),";

/// The storey of each wall of the fixture with `edit` applied.
fn storeys(edit: impl Fn(&str) -> String) -> Vec<Option<String>> {
    assert!(
        FIXTURE.contains(&format!("{CONTAINMENT}#18);")),
        "the fixture as this test knows it"
    );
    let text = edit(FIXTURE);
    let loaded = elem::read("model.ifc", text.into_bytes(), &ExtractOptions::default()).expect("it reads");
    assert_eq!(loaded.elem.walls.len(), 5);
    loaded.elem.walls.into_iter().map(|w| w.wall.storey).collect()
}

#[test]
fn a_wall_in_a_space_is_on_the_space_s_storey() {
    let got = storeys(|text| {
        text.replace(&format!("{CONTAINMENT}#18);"), &format!("{CONTAINMENT}#9001);"))
            .replace(
                "ENDSEC;\nEND-ISO",
                "#9001=IFCSPACE('3nbyLkGCT0ZQqyPc2hcdDm',$,'Room 1',$,$,$,$,$,.ELEMENT.,.INTERNAL.,$);\n\
                 #9002=IFCRELAGGREGATES('1yGuoLwVX5$vGyLz$JYcIG',$,$,$,#18,(#9001));\nENDSEC;\nEND-ISO",
            )
    });
    assert_eq!(got, vec![Some("Level 0".to_string()); 5]);
}

#[test]
fn a_storey_without_a_name_is_known_by_its_global_id() {
    let got = storeys(|text| {
        text.replace(
            "#18=IFCBUILDINGSTOREY('1PQ7D_N7XDSwYwyUrh9JW6',$,'Level 0',",
            "#18=IFCBUILDINGSTOREY('1PQ7D_N7XDSwYwyUrh9JW6',$,$,",
        )
    });
    assert_eq!(got, vec![Some("1PQ7D_N7XDSwYwyUrh9JW6".to_string()); 5]);
}

#[test]
fn a_wall_held_by_the_building_is_on_no_storey() {
    // #17 is the building (#16 the site): contained there, the walls are on no storey.
    let got = storeys(|text| text.replace(&format!("{CONTAINMENT}#18);"), &format!("{CONTAINMENT}#17);")));
    assert_eq!(got, vec![None; 5]);
}
