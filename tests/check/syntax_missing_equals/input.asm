asmrep 1                          # version header; also tells editors this is not assembly code

use std::formats::NF              # DIN 105 Normalformat 240 × 115 × 71 mm

block {
    unit     = NF                 # or: size = 240 mm x 115 mm x 71 mm
    material = "clay brick"
}

pattern {
    bond       = running          # stack | running | … (see stdlib)
    offset     = 1/2              # row-wise offset ratio α, in [0, 1)
    head_joint 10 mm
    bed_joint  = 12 mm
}

layout {
    align  = opening_center       # wall_center | opening_center | finish_face
    anchor = joint_center         # unit_center | unit_edge | joint_center
    shift  = 0 mm                 # δ
    edge {
        min_cut     = 60 mm       # s_min
        joint_range = 8 mm .. 14 mm   # J_range
        absorb      = 5 mm        # ε_adj
    }
}
