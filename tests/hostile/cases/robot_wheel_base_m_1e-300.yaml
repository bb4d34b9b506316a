# Once accepted: the run ended 0 with NaN or infinite poses.
# run: run {case} --duration 1 --out {out}
# exit: 2
# message: {case}:7:
# message: robot.body.wheel_base_m: expected a number in 0.05..2 m, got 1e-300
robot:
  body: {wheel_base_m: 1e-300}
