asmrep 1

# Paper configuration (a): stack bond, wall-centre layout. The drawing shows only the bond
# and the layout line; the joints and the edge policy are the defaults.

use std::formats::NF

block {
    unit = NF
}

pattern {
    bond   = stack
    offset = 0                    # every course in the same phase
}

layout {
    align  = wall_center
    anchor = unit_center
}

sequence {
    strategy = reach_windows
}
