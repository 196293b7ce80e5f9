asmrep 1

# A small wall for the IFC export's golden: a wall of the model turned 53° in plan, a material
# name outside ASCII (written as \X2\…\X0\).

block {
    unit     = std::formats::NF
    material = "Klinker größer"
}

pattern = std::bonds::running with { head_joint = 10 mm }

layout {
    align  = wall_center
    anchor = unit_center
}
