# The same in a scenario file, through `sense`.
# run: sense --scenario {case} --pose 1,1,0 --out {out}
# exit: 2
# message: {case}:6:
# message: an alias inside the node it refers to (a cycle)
name: &n [*n]
