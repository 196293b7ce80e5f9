asmrep 1

# written on Windows
block {
    unit = NF   # not imported: the formatter does not resolve names
}
