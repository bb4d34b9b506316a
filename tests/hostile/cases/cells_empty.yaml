# An empty value silently took the default.
# run: config {case}
# exit: 2
# message: dca.cells: expected an integer in 1..100000, got nothing
dca:
  cells:
