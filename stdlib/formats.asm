asmrep 1

# Unit formats. `size` is the actual (work) size, length along the wall x width across it x
# height; the nominal (coordinating) size, which includes the joints, is in each comment.
# Use one with `use std::formats::NF` and `unit = NF`.

# DIN 105-100 Dünnformat (DF); nominal 250 x 125 x 62.5 mm.
block DF {
    size = 240 mm x 115 mm x 52 mm
}

# DIN 105-100 Normalformat (NF); nominal 250 x 125 x 83 1/3 mm.
block NF {
    size = 240 mm x 115 mm x 71 mm
}

# DIN 105-100 2DF (double Dünnformat); nominal 250 x 125 x 125 mm.
block 2DF {
    size = 240 mm x 115 mm x 113 mm
}

# DIN 105-100 3DF; nominal 250 x 187.5 x 125 mm.
block 3DF {
    size = 240 mm x 175 mm x 113 mm
}

# UK standard brick, BS EN 771-1 with the UK National Annex (formerly BS 3921);
# coordinating size 225 x 112.5 x 75 mm.
block UK_standard {
    size = 215 mm x 102.5 mm x 65 mm
}

# US modular brick, ASTM C216 / C652 (specified dimensions); nominal 8 x 4 x 2-2/3 in.
block US_modular {
    size = 7-5/8 in x 3-5/8 in x 2-1/4 in
}

# Dutch Waalformaat (WF), EN 771-1 unit in the Dutch format series; nominal 220 x 110 x 62.5 mm.
block WF {
    size = 210 mm x 100 mm x 50 mm
}

# Concrete masonry unit, ASTM C90, nominal 8 x 8 x 16 in (width x height x length) for
# 3/8 in joints.
block CMU_8x8x16 {
    size = 15-5/8 in x 7-5/8 in x 7-5/8 in
}
