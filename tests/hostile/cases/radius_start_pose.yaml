# The start-pose check ignored robot.body.radius_m (it used 0.25 m).
# run: run {case} --duration 1 --out {out}
# exit: 2
# message: oates2007.yaml:14:8: scenario.start: start pose (1.5, 0.4) puts the robot (radius 0.45 m) outside the arena
robot:
  body: {radius_m: 0.45}
