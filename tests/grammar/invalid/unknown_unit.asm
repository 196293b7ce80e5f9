# Invalid: `mms` is not a unit of length (mm, cm, m, in, ft).
asmrep 1

use std::formats::NF

block {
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
        absorb      = 5 mms
    }
}
