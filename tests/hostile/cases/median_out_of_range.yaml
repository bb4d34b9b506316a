# --median has the range of experiment.medians.
# run: run {root}/experiments.yaml --median 100000 --duration 1 --out {out}
# exit: 2
# message: --median: expected an integer in 1..99999, got 100000
