asmrep 1

use std::formats::NF

block {
    unit = NF
}

pattern {
    bond = custom
    course {
        lay = headers
    }
}

layout {
    align  = wall_center
    anchor = unit_center
}
