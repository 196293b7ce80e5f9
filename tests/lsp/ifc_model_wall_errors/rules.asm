asmrep 1

block {
    size = 240 mm x 115 mm x 3100 mm
}

pattern = std::bonds::running with { overlap = 40 mm }   # a unit this tall would ask more than any offset gives

layout {
    align  = finish_face
    anchor = unit_edge
    shift  = 10 mm
}
