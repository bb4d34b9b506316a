# calibrate's walk is a duration too.
# run: calibrate {root}/experiments.yaml --walk nan
# exit: 2
# message: --walk: expected a number in 0.01..86400 s, got nan
