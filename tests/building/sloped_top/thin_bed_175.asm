asmrep 1

# Calcium silicate blocks (KS-Plansteine, 248 x 175 x 123 mm) in thin-bed mortar: 2 mm joints,
# running bond 1/2, laid from the wall's centre; the edge and gauge joints stay thin-bed joints.

block {
    size     = 248 mm x 175 mm x 123 mm
    material = "calcium silicate"
}

pattern {
    bond       = running
    offset     = 1/2
    head_joint = 2 mm
    bed_joint  = 2 mm
}

layout {
    align  = wall_center
    anchor = unit_center
    edge {
        min_cut     = 60 mm
        joint_range = 1 mm .. 3 mm
        absorb      = 1 mm
    }
    gauge {
        bed_joint_range = 1 mm .. 3 mm
    }
}
