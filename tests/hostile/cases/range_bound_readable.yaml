# A range error printed a 309-digit bound; bounds are printed as declared.
# run: config {case}
# exit: 2
# message: dca.thresholds[0]: expected a number in 0..1e9 (0 excluded), got -1e308
dca: {cells: 1, thresholds: [-1e308]}
