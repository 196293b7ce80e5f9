# Invalid: a size is three lengths, length x width x height, not two.
asmrep 1

use std::formats::NF

block {
    size     = 240 mm x 115 mm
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
