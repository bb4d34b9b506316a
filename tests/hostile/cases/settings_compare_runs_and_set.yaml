# --runs is study.runs: both is a conflict.
# run: compare {root}/experiments.yaml --runs 2 --set study.runs=3 --out {out}
# exit: 2
# message: --runs 2 and --set study.runs=3 both set study.runs: give one
