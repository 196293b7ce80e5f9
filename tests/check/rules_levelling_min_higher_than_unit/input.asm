asmrep 1

use std::formats::NF

block {
    unit = NF
}

pattern {
    bond = running
}

layout {
    align  = wall_center
    anchor = unit_center
    gauge {
        levelling_min = 80 mm
    }
}
