# Once accepted: the run ended 0 with NaN or infinite poses.
# run: run {case} --duration 1 --out {out}
# exit: 2
# message: {case}:7:
# message: robot.controller.cruise_speed_mps: expected a number in 0.01..2.2 m/s, got 1e308
robot:
  controller: {cruise_speed_mps: 1e308}
