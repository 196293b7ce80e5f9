asmrep 1

use std::formats::NF

block {
    unit = NF
}

pattern {
    bond = custom
    course {
        lay = stretcher
    }
    course {
        lay   = header
        shift = 1
    }
}

layout {
    align  = wall_center
    anchor = unit_center
}
