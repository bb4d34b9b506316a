# `--duration 1e7` grew 55 KB per simulated second.
# run: run {root}/experiments.yaml --duration 1e7 --out {out}
# exit: 2
# message: --duration: expected a number in 0.01..86400 s, got 1e7
