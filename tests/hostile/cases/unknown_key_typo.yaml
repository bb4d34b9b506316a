# Unknown keys with did you mean (these held before; kept).
# run: config {case}
# exit: 2
# message: {case}:6:3: robot.vison: unknown key (did you mean 'vision'?)
robot:
  vison: {pamp_scale: 0.1}
