asmrep 1

# Flemish bond on a wall of 1½ bricks (365 mm in NF): double Flemish bond is not laid yet, so an
# error that names the thicknesses that can be made.

use std::formats::NF

block {
    unit = NF
}

pattern = std::bonds::flemish

layout {
    align  = wall_center
    anchor = unit_center
}
