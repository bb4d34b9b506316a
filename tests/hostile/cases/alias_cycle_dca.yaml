# An alias of a section inside itself, through `run`.
# run: run {case} --duration 1 --out {out}
# exit: 2
# message: {case}:5:32: an alias inside the node it refers to (a cycle)
dca: &d {cells: 10, migration: *d}
