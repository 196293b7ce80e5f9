asmrep 1

use std::formats::NF
use "shared.asm"

block {
    unit     = NF
    material = "clay brick"
}

pattern = company_bond

layout {
    align  = wall_center
    anchor = unit_center
    edge {
        min_cut     = 60 mm
        joint_range = 8 mm .. 14 mm
        absorb      = 5 mm
    }
}
