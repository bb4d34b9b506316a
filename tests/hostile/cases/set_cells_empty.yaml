# `--set dca.cells=` silently took the default.
# run: run {root}/experiments.yaml --duration 1 --set dca.cells= --out {out}
# exit: 2
# message: --set: dca.cells: expected an integer in 1..100000, got nothing
