asmrep 1

block {
    size = 7-5/8 in × 3-5/8 in × 2-1/4 in # US modular, written with the multiplication sign
    material = "engineering brick \"class B\"" # quotes inside the text
}

pattern {
    bond = running # short
    offset = 1/3 # a third
}

layout {
    align = finish_face
    anchor = unit_edge
    shift = 12.5 mm # finish thickness
    edge {
        joint_range = 8 mm .. 14 mm # the joint tolerance, which is a long comment
    }
}
