asmrep 1

block {
    size = 240 mm x 115 mm x 3100 mm
}

pattern = std::bonds::running

layout {
    align  = finish_face
    anchor = unit_edge
    shift  = 10 mm
}
