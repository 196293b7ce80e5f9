asmrep 1

use std::formats::NF

block {
    unit = NF
}

pattern {
    bond       = custom
    head_joint = 10 mm
}

layout {
    align  = wall_center
    anchor = unit_center
}
