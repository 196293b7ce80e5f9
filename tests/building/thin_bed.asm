asmrep 1

# Thin-bed mortar for calcium silicate blocks (KS-Plansteine): 2 mm joints, running bond 1/2;
# the edge and gauge joints stay thin-bed joints. A library: the cases' rule files name the
# block and use these.

pattern thin_bed {
    bond       = running
    offset     = 1/2
    head_joint = 2 mm
    bed_joint  = 2 mm
}

edge thin_bed_edge {
    min_cut     = 60 mm
    joint_range = 1 mm .. 3 mm
    absorb      = 1 mm
}

gauge thin_bed_gauge {
    bed_joint_range = 1 mm .. 3 mm
}
