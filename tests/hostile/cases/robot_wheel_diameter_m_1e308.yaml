# Once accepted: the run ended 0 with NaN or infinite poses.
# run: run {case} --duration 1 --out {out}
# exit: 2
# message: {case}:7:
# message: robot.body.wheel_diameter_m: expected a number in 0.01..1 m, got 1e308
robot:
  body: {wheel_diameter_m: 1e308}
