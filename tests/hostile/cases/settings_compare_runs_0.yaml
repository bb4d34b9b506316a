# compare --runs 0 was accepted (it meant "the default").
# run: compare {root}/experiments.yaml --runs 0 --out {out}
# exit: 2
# message: --runs: expected an integer in 1..1000, got 0
