asmrep 1

use std::formats::NF

block {
    unit     = NF
    material = "clay brick"
}

pattern {
    bond       = running
    offset     = 1/2
    head_joint = 1e308 mm
    bed_joint  = 12 mm
}

layout {
    align  = wall_center
    anchor = unit_center
    edge {
        min_cut     = 60 mm
        joint_range = 8 mm .. 14 mm
        absorb      = 5 mm
    }
}
