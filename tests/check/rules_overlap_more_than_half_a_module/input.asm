asmrep 1

use std::formats::NF

block {
    unit = NF
}

pattern {
    bond    = running
    overlap = 130 mm
}

layout {
    align  = wall_center
    anchor = unit_center
}
