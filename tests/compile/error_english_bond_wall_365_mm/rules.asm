asmrep 1

# English bond on a wall of one and a half bricks (365 mm in NF): not laid yet, so an error
# that names the thicknesses that can be made.

use std::formats::NF

block {
    unit = NF
}

pattern = std::bonds::english

layout {
    align  = wall_center
    anchor = unit_center
}
