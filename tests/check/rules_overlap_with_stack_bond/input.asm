asmrep 1

use std::formats::NF

block {
    unit = NF
}

pattern {
    bond    = stack
    overlap = 45 mm
}

layout {
    align  = wall_center
    anchor = unit_center
}
