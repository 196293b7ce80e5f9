asmrep 1

# A robot with a 1 m reach on a small wall with a window: lifts of two courses, swept in
# racked windows, back and forth.

use std::formats::NF

block {
    unit = NF
}

pattern = std::bonds::running

layout {
    align  = wall_center
    anchor = joint_center
}

sequence {
    strategy = reach_windows
    reach    = 1 m
    lead     = 1
}
