asmrep 1

# A library: a named definition of every kind, built from each other and from the stdlib.

use std::formats
use std::bonds

block thin = formats::2DF with { material = "clay" }
block own = thin

pattern half = bonds::running with {
    head_joint = 12 mm
}

edge tight {
    min_cut     = 60 mm
    joint_range = 9 mm .. 13 mm
    absorb      = 2 mm
}

layout from_face {
    align  = finish_face
    anchor = unit_edge
    shift  = 10 mm
    edge   = tight
}

layout centred = from_face with { align = opening_center
    opening = "2O2Fr$t4X7Zf8NOew3FLOH"
    edge = tight with { absorb = 1 mm }
}
