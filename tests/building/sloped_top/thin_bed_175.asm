asmrep 1

# Calcium silicate blocks (KS-Plansteine, 248 x 175 x 123 mm) in thin-bed mortar, laid from the
# wall's centre (../thin_bed.asm).

use "../thin_bed.asm"

block {
    size     = 248 mm x 175 mm x 123 mm
    material = "calcium silicate"
}

pattern = thin_bed
layout  = thin_bed_centre
