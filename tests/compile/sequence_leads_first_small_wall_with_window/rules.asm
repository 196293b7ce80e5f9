asmrep 1

# Leads first on a small wall with a window: leads two courses ahead at both ends and both
# jambs, racked back, then the infill.

use std::formats::NF

block {
    unit = NF
}

pattern = std::bonds::running

layout {
    align  = wall_center
    anchor = joint_center
}

sequence {
    strategy = leads_first
    lead     = 2
}
