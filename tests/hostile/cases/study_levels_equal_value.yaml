# Medians 30 and 30.0 are one level (they shared the folder M030).
# run: sweep {case} --out {out}
# exit: 2
# message: {case}:10:32: study.factors.dca.migration.median[1]: 30.0 is the same value as 30 (level 0): a level is listed twice
experiment:
  runs_per_median: 1
  duration_s: 1
study:
  factors:
    dca.migration.median: [30, 30.0]
