asmrep 1

# Half bond with a wider bed joint, as on the drawings.
pattern half {
    bond      = running
    bed_joint = 15 mm
}
