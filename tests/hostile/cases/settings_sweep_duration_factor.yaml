# sweep --duration was ignored when a factor sets experiment.duration_s.
# run: sweep {case} --duration 5 --out {out}
# exit: 2
# message: --duration 5: study.factors.experiment.duration_s varies experiment.duration_s, so its levels would win
experiment:
  medians: [30]
  runs_per_median: 1
study:
  factors:
    experiment.duration_s: [1, 2]
