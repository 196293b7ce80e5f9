asmrep 1

# Stretcher bond (`std::bonds::stretcher`, half bond) on the shipped half-brick wall (115 mm,
# NF) with a window, laid from the face of a column at its end, 10 mm away from it: the same
# layout as `std::bonds::running` (paper configuration d).

use std::formats::NF

block {
    unit     = NF
    material = "clay brick"
}

pattern = std::bonds::stretcher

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
