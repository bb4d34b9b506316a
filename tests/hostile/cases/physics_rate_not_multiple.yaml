# A physics rate that is not a multiple of the control rate was located at 1:1.
# run: run {case} --duration 1 --out {out}
# exit: 2
# message: {case}:6:20: sim.physics_rate_hz: 95 Hz must be a whole multiple of robot.controller.rate_hz (10 Hz)
sim:
  physics_rate_hz: 95
