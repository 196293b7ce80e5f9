asmrep 1

use std::formats::NF

block {
    unit = NF
}

# The first `course` of the override replaces both of English bond's courses.
pattern = std::bonds::english with {
    bond = custom
    course {
        lay   = header
        shift = 1/4
    }
    course {
        lay   = header
        shift = 3/4
    }
}

layout {
    align  = wall_center
    anchor = unit_center
}
