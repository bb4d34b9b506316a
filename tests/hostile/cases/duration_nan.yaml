# `--duration nan` ran the file's duration.
# run: run {root}/experiments.yaml --duration nan --out {out}
# exit: 2
# message: --duration: expected a number in 0.01..86400 s, got nan
