asmrep 1

# A wall small enough to pin every exporter's output in full: running bond around one window,
# laid from its centre, so that every course ends in cut units.

use std::formats::NF

block {
    unit     = NF
    material = "clay brick"
}

pattern = std::bonds::running with { head_joint = 10 mm }

layout {
    align  = opening_center
    anchor = joint_center
    edge {
        min_cut     = 60 mm
        joint_range = 8 mm .. 14 mm
        absorb      = 5 mm
    }
}
