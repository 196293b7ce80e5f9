asmrep 1
use std::formats::NF

block {
    unit = NF
}

pattern = std::bonds::running

layout {
    align  = wall_center
    anchor = unit_center
}
