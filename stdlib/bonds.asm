asmrep 1

# Bond presets: the bond type and its course-to-course offset α. The joints are left to
# their defaults (head 10 mm, bed 12 mm); override them with
# `pattern = std::bonds::running with { head_joint = 12 mm }`.

# Stack bond (stack bonding): every course in the same phase, continuous head joints.
pattern stack {
    bond   = stack
    offset = 0
}

# Running bond, half bond (stretcher bond): each course shifted by half a module.
pattern running {
    bond   = running
    offset = 1/2
}

# Third running bond: each course shifted by a third of a module.
pattern third_running {
    bond   = running
    offset = 1/3
}

# Quarter running bond (quarter bond): each course shifted by a quarter of a module.
pattern quarter_running {
    bond   = running
    offset = 1/4
}
