# The same bound for every command's --duration.
# run: slurm {root}/experiments.yaml --duration inf --out {out}
# exit: 2
# message: --duration: expected a number in 0.01..86400 s, got inf
