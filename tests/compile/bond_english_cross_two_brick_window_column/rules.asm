asmrep 1

# English cross bond on a wall of 2 bricks (490 mm, NF) with a window, laid from the face of a column
# at its end, 10 mm away from it: stretcher courses a leaf on each face with a row of headers
# between them, header courses a header from each face to the middle. The wall and the window
# are in brick dimensions: piers of n x 125 mm - 10 mm, the window n x 125 mm + 10 mm wide.

use std::formats::NF

block {
    unit     = NF
    material = "clay brick"
}

pattern = std::bonds::english_cross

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
