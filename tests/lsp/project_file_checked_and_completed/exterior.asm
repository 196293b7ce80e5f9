asmrep 1
use std::formats::NF

block {
  unit = NF
}

pattern {
    bond = running
    head_joint   = 10 mm
}

layout {
    align = opening_center
    anchor = joint_center
}
