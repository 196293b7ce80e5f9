asmrep 1

# Paper configuration (d): running bond with an opening, laid from the finish face of the
# adjacent structure, 10 mm away from it.

use std::formats::NF

block {
    unit     = NF
    material = "clay brick"
}

pattern {
    bond       = running
    offset     = 1/2
    head_joint = 10 mm
    bed_joint  = 12 mm
}

layout {
    align  = finish_face
    anchor = unit_edge
    shift  = 10 mm                # δ: the offset distance from the face
    edge {
        min_cut     = 60 mm
        joint_range = 8 mm .. 14 mm
        absorb      = 5 mm
    }
}

sequence {
    strategy = leads_first
}
