# A rule file whose comments sit everywhere a person puts them.
asmrep 1   # header



use std::formats::NF
block {   # the unit
      # own line, badly indented
  unit = NF     # the format
        material = "clay brick"
   # a comment before the closing brace

}   # after the block
pattern {
bond = stack
}
layout {
  align = wall_center
  anchor = unit_center
  edge { # edge policy
    min_cut = 60 mm
  }
}
# the end
