asmrep 1

use std::formats::NF

block {
    unit = NF
}

# A bond of our own: stretchers, headers a quarter on, stretchers half a module on.
pattern garden {
    bond         = custom
    collar_joint = 8 mm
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
}

pattern = garden

layout {
    align  = wall_center
    anchor = unit_center
}
