//! The rules the benchmarks compile: NF in running bond.

use asmrep::asmrep::AsmRep;

pub fn rules() -> AsmRep {
    serde_json::from_str(
        r#"{"format": "asmrep/1", "length_unit": "mm",
            "block": {"format": "NF", "length": 240, "width": 115, "height": 71, "material": "clay brick"},
            "pattern": {"bond": "running", "offset": 0.5, "head_joint": 10, "bed_joint": 12, "overlap": 40},
            "layout": {"align": "wall_center", "opening": null, "anchor": "unit_center", "mode": "grid",
                       "shift": 0, "edge": {"min_cut": 60, "joint_range": {"min": 8, "max": 14}, "absorb": 5, "narrow_pier": "fill"},
                       "gauge": {"bed_joint_range": {"min": 10, "max": 16}, "levelling": "base",
                                 "levelling_min": 23.666666666666668, "tolerance": 3, "top": "closed"}},
            "lintel": {"courses": 1, "bearing": 100, "material": null}}"#,
    )
    .unwrap()
}
