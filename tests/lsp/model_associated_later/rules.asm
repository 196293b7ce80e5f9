asmrep 1

use std::formats::NF

block {
    unit = NF
}

pattern = std::bonds::stack

layout {
    align  = opening_center
    anchor = unit_center
}
