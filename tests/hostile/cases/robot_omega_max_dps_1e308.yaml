# Once accepted: the run ended 0 with NaN or infinite poses.
# run: run {case} --duration 1 --out {out}
# exit: 2
# message: {case}:7:
# message: robot.controller.omega_max_dps: expected a number in 1..500 deg/s, got 1e308
robot:
  controller: {omega_max_dps: 1e308}
