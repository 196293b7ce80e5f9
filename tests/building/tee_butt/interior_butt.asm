asmrep 1

# An interior wall butt-jointed to the walls it meets, with wall ties, rather than bonded into
# them, as many masons build interior walls today.

use std::formats::NF

block {
    unit = NF
}

pattern = std::bonds::running

layout {
    align    = wall_center
    anchor   = unit_center
    junction = butt
}
