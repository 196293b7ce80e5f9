asmrep 1

# Paper configuration (c): running bond around an opening, opening-centre layout, with the
# minimum cut and the joint adjustment of the edge policy.

use std::formats::NF

block {
    unit     = NF
    material = "clay brick"
}

pattern = std::bonds::running with { head_joint = 10 mm }

layout {
    align  = opening_center       # the centre line of the (first) opening
    anchor = joint_center
    edge {
        min_cut     = 60 mm       # s_min
        joint_range = 8 mm .. 14 mm   # J_range
        absorb      = 5 mm        # ε_adj
    }
}

sequence {
    strategy = leads_first
}
