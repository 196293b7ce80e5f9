asmrep 1
use "common.asm"

block {
    size = 240 mm x 115 mm x 71 mm
}

pattern = half with { head_joint = 12 mm }

layout {
    align  = wall_center
    anchor = unit_center
}
