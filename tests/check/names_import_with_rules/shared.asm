asmrep 1

# Shared rules of the site.
pattern {
    bond = stack
}

pattern site_bond {
    bond = running
}
