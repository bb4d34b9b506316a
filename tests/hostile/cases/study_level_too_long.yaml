# A level too long for a folder name failed at mkdir after other cells had run.
# run: sweep {case} --out {out}
# exit: 2
# message: study.factors.p3dx.port[1]: the level's folder name would be 315 bytes (at most 255)
experiment:
  medians: [30]
  runs_per_median: 1
  duration_s: 1
study:
  factors:
    p3dx.port: [/dev/ttyS0, /dev/xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx]
