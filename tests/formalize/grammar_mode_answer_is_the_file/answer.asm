asmrep 1

use std::formats::NF

block {
    unit = NF
}

pattern {
    bond       = running
    head_joint = 10 mm
    bed_joint  = 12 mm
}

layout {
    align  = opening_center
    anchor = joint_center
    edge {
        min_cut     = 60 mm
        joint_range = 8 mm .. 14 mm
    }
}
