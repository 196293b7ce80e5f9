asmrep 1

# Flemish bond on a one-brick wall (240 mm, NF) 3,053 mm long, not in brick dimensions, laid
# from its centre: no single cut of a pair closes the courses at the ends, so each end is closed
# with the stretchers, bats and headers a mason would lay there, in turn, their joints keeping
# the overlap.

use std::formats::NF

block {
    unit     = NF
    material = "clay brick"
}

pattern = std::bonds::flemish

layout {
    align  = wall_center
    anchor = unit_edge
    edge {
        min_cut     = 60 mm
        joint_range = 8 mm .. 14 mm
        absorb      = 5 mm
    }
}
