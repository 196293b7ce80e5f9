asmrep 1

use std::formats::NF

block {
    unit = NF
}

pattern {
    bond      = running
    bed_joint = 20 mm
}

layout {
    align  = wall_center
    anchor = unit_center
    gauge {
        bed_joint_range = 8 mm .. 14 mm
    }
}
