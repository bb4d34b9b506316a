# A pen of 1e6 m: accepted, then did not finish in 60 s.
# run: run {case} --duration 1 --out {out}
# exit: 2
# message: {case}:8:14: scenario.pen.width_m: expected a number in 0.5..100 m, got 1e6
scenario:
  name: huge
  pen:
    width_m: 1e6
    depth_m: 3
  start: {x_m: 1.5, y_m: 1.5}
