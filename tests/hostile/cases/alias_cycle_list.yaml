# A self-referential alias: once crashed every loader with SIGSEGV.
# run: config {case}
# exit: 2
# message: {case}:5:8: an alias inside the node it refers to (a cycle)
a: &a [*a]
