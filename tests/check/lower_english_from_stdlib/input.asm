asmrep 1

use std::formats::NF

block {
    unit = NF
}

pattern {
    bond       = english
    head_joint = 12 mm
}

layout {
    align  = wall_center
    anchor = unit_center
}
