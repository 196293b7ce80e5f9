# SYNTAX TEST "source.asmrep" "every token class"
asmrep 1
# <------ keyword.other.header.asmrep
#      ^ constant.numeric.version.asmrep
use std::formats::NF   # DIN 105
# <--- keyword.control.import.asmrep
#   ^^^^^^^^^^^^^^^^ entity.name.namespace.asmrep
#                      ^^^^^^^^^ comment.line.number-sign.asmrep
block {
# <----- storage.type.section.asmrep
#     ^ punctuation.section.braces.asmrep
    size = 240 mm x 115 mm x 71 mm
#   ^^^^ variable.other.property.asmrep
#        ^ keyword.operator.assignment.asmrep
#          ^^^ constant.numeric.asmrep
#              ^^ keyword.other.unit.asmrep
#                 ^ keyword.operator.asmrep
    material = "clay brick"
#              ^^^^^^^^^^^^ string.quoted.double.asmrep
}
pattern half_running {
#       ^^^^^^^^^^^^ entity.name.type.definition.asmrep
    bond = running
#          ^^^^^^^ constant.language.enum.asmrep
    offset = 1/2
#            ^^^ constant.numeric.asmrep
}
pattern garden_wall {
    bond = custom
#          ^^^^^^ constant.language.enum.asmrep
    course { lay = stretcher }
#   ^^^^^^ storage.type.section.asmrep
#                  ^^^^^^^^^ constant.language.enum.asmrep
    course {
        lay    = header
#                ^^^^^^ constant.language.enum.asmrep
        shift  = 1/4
        closer = queen_closer
#                ^^^^^^^^^^^^ constant.language.enum.asmrep
    }
}
layout {
    edge {
        joint_range = 8 mm .. 14 mm
#                          ^^ keyword.operator.asmrep
    }
    gauge {
#   ^^^^^ storage.type.section.asmrep
        top = open
#             ^^^^ constant.language.enum.asmrep
    }
    unit = NF
#          ^^ variable.other.constant.asmrep
}
lintel {
# <------ storage.type.section.asmrep
    courses = 2
#             ^ constant.numeric.asmrep
}
sequence {
# <-------- storage.type.section.asmrep
    strategy = leads_first
#              ^^^^^^^^^^^ constant.language.enum.asmrep
}
pattern = std::bonds::running with { head_joint = 12 mm }
#                             ^^^^ keyword.other.asmrep
