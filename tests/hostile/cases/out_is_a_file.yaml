# Once: exit 1 from mkdir ("File exists"), not a refusal.
# run: run {root}/experiments.yaml --duration 1 --out {case}
# exit: 2
# message: --out: {case} names a file, not a folder
