asmrep 1

# English bond on a wall 300 mm thick: neither one brick (240 mm in NF) nor 1½ bricks (365 mm),
# so an error that names the thicknesses that can be made.

use std::formats::NF

block {
    unit = NF
}

pattern = std::bonds::english

layout {
    align  = wall_center
    anchor = unit_center
}
