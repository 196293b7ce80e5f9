asmrep 1

# Thin-bed mortar for calcium silicate blocks (KS-Plansteine): 2 mm joints, running bond 1/2,
# laid from the wall's centre; the edge and gauge joints stay thin-bed joints. A library: the
# cases' rule files name the block and use these.

pattern thin_bed {
    bond       = running
    offset     = 1/2
    head_joint = 2 mm
    bed_joint  = 2 mm
}

layout thin_bed_centre {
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
