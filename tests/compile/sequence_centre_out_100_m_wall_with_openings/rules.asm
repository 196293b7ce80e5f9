asmrep 1

# Configuration (b) on a 100 m wall with 24 openings (every fourth a door), laid centre_out.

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

sequence {
    strategy = centre_out
}
