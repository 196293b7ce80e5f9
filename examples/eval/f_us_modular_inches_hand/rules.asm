asmrep 1

# A US modular brick wall in running bond, every length in inches as a US mason writes it
# (ASTM C216 units, TMS 402 lap): its drawing is dimensioned in feet and inches.

use std::formats::US_modular

block {
    unit     = US_modular         # 7-5/8 in x 3-5/8 in x 2-1/4 in
    material = "clay brick"
}

pattern {
    bond       = running
    offset     = 1/2
    head_joint = 3/8 in
    bed_joint  = 3/8 in
    overlap    = 2 in             # TMS 402: a quarter of the unit length
}

layout {
    align  = wall_center
    anchor = unit_center
    edge {
        min_cut     = 4 in
        joint_range = 1/4 in .. 1/2 in
        absorb      = 1/4 in
    }
    gauge {
        bed_joint_range = 1/4 in .. 1/2 in
        levelling_min   = 1-1/2 in
        tolerance       = 1/8 in
    }
}

lintel {
    bearing = 8 in
}
