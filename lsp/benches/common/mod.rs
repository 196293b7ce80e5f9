//! What the benchmarks share: the generated rule file.

/// About `lines` lines: groups of a block, a pattern and a layout definition, then the rules.
pub fn generated(lines: usize) -> String {
    let mut text = String::from("asmrep 1\nuse std::formats::NF\nuse std::bonds\n\n");
    let mut i = 0;
    while text.lines().count() + 10 < lines {
        text.push_str(&format!(
            "# Unit {i}, from the drawing's schedule.\nblock b{i} {{\n    size     = {l} mm x 115 mm x 71 mm\n    material = \"clay brick {i}\"\n}}\n\n\
             pattern p{i} {{\n    bond       = running\n    offset     = 1/{d}\n    head_joint = 10 mm\n    bed_joint  = 12 mm\n}}\n\n\
             layout l{i} {{\n    align  = wall_center\n    anchor = unit_center\n    shift  = {i} mm\n    edge {{\n        min_cut     = 60 mm\n        joint_range = 8 mm .. 14 mm\n        absorb      = 5 mm\n    }}\n}}\n\n",
            l = 200 + i % 50,
            d = 2 + i % 3,
        ));
        i += 1;
    }
    text.push_str(&format!(
        "block {{\n    unit     = NF\n    material = \"clay brick\"\n}}\n\npattern = p{last} with {{ head_joint = 11 mm }}\n\n\
         layout = l{last}\n",
        last = i - 1
    ));
    text
}
