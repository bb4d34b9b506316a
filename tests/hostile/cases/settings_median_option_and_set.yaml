# run's --median is --set dca.migration.median under another name: both is a conflict.
# run: run {root}/experiments.yaml --median 60 --set dca.migration.median=30 --duration 1 --out {out}
# exit: 2
# message: --median 60 and --set dca.migration.median=30 both set dca.migration.median: give one
