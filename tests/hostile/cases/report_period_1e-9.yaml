# Once ended in std::bad_alloc.
# run: run {case} --duration 1 --out {out}
# exit: 2
# message: {case}:6:20: analysis.report_period_s: expected a number in 0.01..3600 s, got 1e-9
analysis:
  report_period_s: 1e-9
