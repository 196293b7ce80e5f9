asmrep 1

use std::formats::NF

block {
    unit = NF
}

pattern {
    bond   = running
    offset = 1/2
    course {
        lay = header
    }
}

layout {
    align  = wall_center
    anchor = unit_center
}
