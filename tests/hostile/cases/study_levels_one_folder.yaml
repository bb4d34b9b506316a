# Two levels that become one folder name: one cell was empty (-j1) or both wrote at once (-j2).
# run: sweep {case} --out {out}
# exit: 2
# message: {case}:11:28: study.factors.experiment.name[1]: levels a/b and a_b would share the folder experiment.name=a_b
experiment:
  medians: [30]
  runs_per_median: 1
  duration_s: 1
study:
  factors:
    experiment.name: [a/b, a_b]
