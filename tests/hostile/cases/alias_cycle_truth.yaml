# And through `truth`.
# run: truth --scenario {case} --out {out}
# exit: 2
# message: an alias inside the node it refers to (a cycle)
pen: &p {width_m: 3, depth_m: *p}
