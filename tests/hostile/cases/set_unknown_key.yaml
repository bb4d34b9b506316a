# An unknown key on the command line: did you mean.
# run: config {root}/experiments.yaml --set dca.migration.medain=45
# exit: 2
# message: --set: dca.migration.medain: unknown key (did you mean 'median'?)
