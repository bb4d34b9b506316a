# --set meets the same ranges as the file.
# run: config {root}/experiments.yaml --set robot.body.wheel_diameter_m=5
# exit: 2
# message: --set: robot.body.wheel_diameter_m: expected a number in 0.01..1 m, got 5
