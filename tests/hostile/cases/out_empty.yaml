# `--out ''` wrote into the working directory.
# run: run {root}/experiments.yaml --duration 1 --out ''
# exit: 2
# message: --out: must not be empty
