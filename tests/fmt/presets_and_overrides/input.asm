asmrep 1

block = std::formats::US_modular with { material = "clay" }

pattern = std::bonds::running with {
    head_joint = 3/8 in
    bed_joint = 3/8 in
}

layout centred {
    align = wall_center
    anchor = unit_center
}

layout = centred with { edge = tight }

edge tight {
    min_cut = 2 in
    joint_range = 1/4 in .. 1/2 in
    absorb = 1/8 in
}
