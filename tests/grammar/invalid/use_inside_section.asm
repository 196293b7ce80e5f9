# Invalid: `use` goes at the top of the file, not inside a section.
asmrep 1

block {
    use std::formats::NF
    unit     = NF
    material = "clay brick"
}

pattern {
    bond       = running
    offset     = 1/2
    head_joint = 10 mm
    bed_joint  = 12 mm
}

layout {
    align  = opening_center
    anchor = joint_center
    edge {
        min_cut     = 60 mm
        joint_range = 8 mm .. 14 mm
        absorb      = 5 mm
    }
}
