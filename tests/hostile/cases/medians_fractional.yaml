# A fractional median in the file was blamed on --set (because --duration adds one).
# run: run {case} --duration 1 --out {out}
# exit: 2
# message: {case}:6:17: experiment.medians[1]: expected an integer in 1..99999, got 30.5
experiment:
  medians: [15, 30.5]
