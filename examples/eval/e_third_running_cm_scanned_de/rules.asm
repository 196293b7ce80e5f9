asmrep 1

# A third running bond written in centimetres, as masons in Germany and the Netherlands often
# write sizes: the drawing is dimensioned in millimetres all the same, with a decimal comma.

block {
    size     = 24 cm x 11.5 cm x 7.1 cm
    material = "Klinker"          # the same word in German and Dutch
}

pattern {
    bond       = running
    offset     = 1/3
    head_joint = 1 cm
    bed_joint  = 1.25 cm
}

layout {
    align  = opening_center
    anchor = joint_center
    edge {
        min_cut     = 6 cm
        joint_range = 0.8 cm .. 1.4 cm
        absorb      = 0.5 cm
    }
}
