# A 100 m pen is allowed, but the theoretical model's work is bounded.
# run: config {case}
# exit: 2
# message: analysis.truth_grid_mm: the theoretical model would sample 11155600 positions (at most 1000000)
scenario:
  name: big
  pen: {width_m: 100, depth_m: 100}
  start: {x_m: 50, y_m: 50}
