# A sweep's medians are experiment.medians: a --set of the median was ignored.
# run: sweep {root}/experiments.yaml --set dca.migration.median=60 --duration 1 --out {out}
# exit: 2
# message: --set dca.migration.median=60: `dcabot sweep` does not use dca.migration.median
