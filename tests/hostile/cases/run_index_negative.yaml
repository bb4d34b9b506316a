# --run is a run index.
# run: run {root}/experiments.yaml --run -1 --duration 1 --out {out}
# exit: 2
# message: --run: expected a run index in 0..999, got -1
