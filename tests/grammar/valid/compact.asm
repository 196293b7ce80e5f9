# Facts before a `}` on their line, sizes with `×` and without blanks, units against their
# numbers, a negative shift, a text with escaped quotes, comments everywhere, and no newline at
# the end of the file.

asmrep 1 # the header

block { size = 7-5/8in×3-5/8in×2-1/4in }
block clay = block_base with { material = "facing brick \"class B\"" }   # a preset of a preset
block block_base { size = 240 mm x 115 mm x 71 mm }

pattern = std::bonds::running with { head_joint = 3/8 in
    bed_joint = 0.5 in }

layout {   # from the wall's centre
    align = wall_center # the layout line
    anchor = unit_center
    mode = linear
    shift = -12.5mm
    edge { min_cut = 2 in
        joint_range = 1/4in..1/2in } }