asmrep 1
use std::formats::NF
use std::formats::DF
use std::bonds
block thin = DF with { material = "facing brick" }
pattern half {
bond = running
}
pattern third = bonds::third_running
block = thin
pattern = third
layout {
align = opening_center
opening = "2O2Fr$t4X7Zf8NOew3FLOH"
anchor = joint_center
}
pattern unused = half with { head_joint = 12 mm }
