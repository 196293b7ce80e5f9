asmrep 1
# <- keyword
#      ^ number

use std::formats::NF
# <- keyword.import
#   ^ module
#      ^ punctuation.delimiter
#                 ^ constant

block {
# <- type
#     ^ punctuation.bracket
    size     = 240 mm x 115 mm x 71 mm
#   ^ property
#            ^ operator
#              ^ number
#                  ^ type.builtin
#                     ^ operator
    material = "clay # brick"
#              ^ string
#                     ^ string
}

pattern half {
# <- type
#       ^ constant
    bond   = running            # an enum value
#            ^ constant
#                               ^ comment
    offset = 7-5/8
#            ^ number
}

pattern = std::bonds::running with { head_joint = 12mm }
# <- property
#         ^ module
#                     ^ constant
#                             ^ keyword
#                                    ^ property
#                                                 ^ number
#                                                   ^ type.builtin

layout {
    edge {
        joint_range = 10 mm .. 16 mm
#                           ^ operator
    }
}
