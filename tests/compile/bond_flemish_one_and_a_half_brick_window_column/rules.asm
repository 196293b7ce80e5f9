asmrep 1

# Flemish bond on a wall of 1½ bricks (365 mm, NF; double Flemish) with an opening up to its top,
# laid from the face of a column at its end, 10 mm away from it. The wall and the opening are in
# brick dimensions where double Flemish closes: piers of 3n x 125 mm - 10 mm, the opening
# n x 125 mm + 10 mm wide (no lintel: its ends would lie on the back face's joints below).

use std::formats::NF

block {
    unit     = NF
    material = "clay brick"
}

pattern = std::bonds::flemish

layout {
    align  = finish_face
    anchor = unit_edge
    shift  = 10 mm
    edge {
        min_cut     = 60 mm
        joint_range = 8 mm .. 14 mm
        absorb      = 5 mm
    }
}
