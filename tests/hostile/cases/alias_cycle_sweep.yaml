# The alias cycle through `sweep` (every loader once crashed on it).
# run: sweep {case} --out {out} --no-figures
# exit: 2
# message: {case}:5:11: an alias inside the node it refers to (a cycle)
a: &a {b: *a}
