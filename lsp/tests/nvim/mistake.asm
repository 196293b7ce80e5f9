asmrep 1

# Paper configuration (b) with a slip: the bond is misspelt.

block {
    size     = 240 mm x 115 mm x 71 mm
    material = "clay brick"
}

pattern {
    bond       = runing
    offset     = 1/2
    head_joint = 10 mm
    bed_joint  = 12 mm
}

layout {
    align  = wall_center
    anchor = unit_center
}
