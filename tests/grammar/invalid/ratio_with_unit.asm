# Invalid: the offset is a ratio of a module, without a unit.
asmrep 1

use std::formats::NF

block {
    unit     = NF
    material = "clay brick"
}

pattern {
    bond       = running
    offset     = 1/2 mm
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
