asmrep 1

# The company's usual bond.
pattern company_bond {
    bond       = running
    head_joint = 10
}
