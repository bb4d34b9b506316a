# Once did not finish in 60 s.
# run: run {case} --duration 1 --out {out}
# exit: 2
# message: analysis.truth_grid_mm: expected a number in 10..10000 mm, got 0.0001
analysis: {truth_grid_mm: 0.0001}
