asmrep 1

# Paper configuration (b): running bond, wall-centre layout, with the joints and the unit
# size read from the drawing.

block {
    size     = 240 mm x 115 mm x 71 mm
    material = "clay brick"
}

pattern {
    bond       = running
    offset     = 1/2              # half bond
    head_joint = 10 mm
    bed_joint  = 12 mm
}

layout {
    align  = wall_center
    anchor = unit_center
}
