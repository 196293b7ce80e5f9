asmrep 1

# A bond of the file's own whose courses are all stretchers, on a one-brick wall: its two
# leaves would not be bonded, so it is refused.

use std::formats::NF

block {
    unit = NF
}

pattern = std::bonds::english with {
    course {
        lay = stretcher
    }
    course {
        lay   = stretcher
        shift = 1/2
    }
}

layout {
    align  = wall_center
    anchor = unit_center
}
