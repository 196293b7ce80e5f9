asmrep 1

# A bond of the rule file's own: English garden wall bond, three courses of stretchers to one
# of headers, on a one-brick wall 1490 mm long (six bricks less a joint). The stretcher
# courses alternate by half a brick; the header course closes with a queen closer after each
# quoin header.

use std::formats::NF

block {
    unit = NF
}

pattern garden_wall {
    bond         = custom
    collar_joint = 10 mm
    course {
        lay = stretcher
    }
    course {
        lay   = stretcher
        shift = 1/2
    }
    course {
        lay = stretcher
    }
    course {
        lay    = header
        shift  = 1/4
        closer = queen_closer
    }
}

pattern = garden_wall

layout {
    align  = wall_center
    anchor = joint_center
}
