# slurm writes `sweep` jobs: the sweep's rules hold before any job is written.
# run: slurm {root}/experiments.yaml --set dca.migration.median=60 --out {out}
# exit: 2
# message: --set dca.migration.median=60: `dcabot sweep` does not use dca.migration.median
