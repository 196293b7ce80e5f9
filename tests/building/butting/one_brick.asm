asmrep 1

# Flemish bond on a one-brick wall (240 mm, NF), laid from its centre; the rules of
# tests/compile/bond_flemish_one_brick_wall_not_in_brick_dimensions.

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
