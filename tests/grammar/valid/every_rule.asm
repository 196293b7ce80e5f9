# Every field of the language written out, the lintel included.

asmrep 1

use std::formats::NF

block {
    unit     = NF
    material = "clay brick"
}

pattern {
    bond       = running
    offset     = 1/2
    head_joint = 10 mm
    bed_joint  = 12 mm
    overlap    = 45 mm            # DIN EN 1996/NA: max(0.4 h_u, 45 mm)
}

layout {
    align    = opening_center
    opening  = "W1"
    anchor   = joint_center
    mode     = grid
    shift    = 0 mm
    junction = butt
    edge {
        min_cut     = 60 mm
        joint_range = 8 mm .. 14 mm
        absorb      = 5 mm
        narrow_pier = leave
    }
    gauge {
        bed_joint_range = 10 mm .. 15 mm
        levelling       = top
        levelling_min   = 30 mm
        tolerance       = 2 mm
        top             = open
        rake            = leave
    }
}

lintel {
    courses  = 2
    bearing  = 125 mm
    material = "precast concrete"
}

sequence {
    strategy = reach_windows
    reach    = 1.5 m
    lead     = 4
}
