# A duplicate median in the file was blamed on --set.
# run: run {case} --duration 1 --out {out}
# exit: 2
# message: {case}:6:21: experiment.medians[2]: 30 is listed twice
experiment:
  medians: [30, 60, 30]
