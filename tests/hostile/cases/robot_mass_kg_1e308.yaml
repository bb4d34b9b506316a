# Once accepted: the run ended 0 with NaN or infinite poses.
# run: run {case} --duration 1 --out {out}
# exit: 2
# message: {case}:7:
# message: robot.body.mass_kg: expected a number in 0.5..500 kg, got 1e308
robot:
  body: {mass_kg: 1e308}
