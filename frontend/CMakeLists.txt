# frontend: names, values with units, loops, submodels, mirrors, imports, lowering to IR.
