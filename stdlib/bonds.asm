asmrep 1

# Bond presets: the bond type and its course-to-course offset α, or its courses. The joints
# are left to their defaults (head 10 mm, bed 12 mm); override them with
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

# Stretcher bond: running bond by its other name, each course shifted by half a module.
pattern stretcher {
    bond   = running
    offset = 1/2
}

# The bonds with headers, written as their courses: course 0 at the base, repeating up the
# wall. A course shows stretchers or headers on the face; its shift is a share of the module
# l_u + j_h against the layout line; a queen closer goes after the quoin header.

# Header bond: headers only, every second course shifted by a quarter brick.
pattern header {
    bond = header
    course {
        lay = header
    }
    course {
        lay   = header
        shift = 1/4
    }
}

# English bond: a course of stretchers, then a course of headers shifted by a quarter brick
# with a queen closer after the quoin header.
pattern english {
    bond = english
    course {
        lay = stretcher
    }
    course {
        lay    = header
        shift  = 1/4
        closer = queen_closer
    }
}

# English cross bond (St Andrew's): English bond whose stretcher courses alternate by half a
# brick, so that the joints draw crosses over four courses.
pattern english_cross {
    bond = english_cross
    course {
        lay = stretcher
    }
    course {
        lay    = header
        shift  = 1/4
        closer = queen_closer
    }
    course {
        lay   = stretcher
        shift = 1/2
    }
    course {
        lay    = header
        shift  = 1/4
        closer = queen_closer
    }
}

# Dutch bond: English cross bond without queen closers, its stretcher courses starting with a
# three-quarter bat at a stopped end (a shift of 3/4, then of 1/4 in the next).
pattern dutch {
    bond = dutch
    course {
        lay = header
    }
    course {
        lay   = stretcher
        shift = 3/4
    }
    course {
        lay = header
    }
    course {
        lay   = stretcher
        shift = 1/4
    }
}

# Flemish bond: a stretcher and a header alternating in every course, each header centred over
# the stretcher below (the next course shifted by half a pair, three quarters of a brick); at a
# stopped end a queen closer after the quoin header, or a three-quarter bat.
pattern flemish {
    bond = flemish
    course {
        lay    = flemish
        closer = queen_closer
    }
    course {
        lay    = flemish
        shift  = 3/4
        closer = queen_closer
    }
}
