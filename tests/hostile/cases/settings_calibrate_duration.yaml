# calibrate's walk is --walk: --duration walked 420 s.
# run: calibrate {root}/experiments.yaml --duration 5
# exit: 2
# message: --duration 5: `dcabot calibrate` does not use experiment.duration_s (the walk's length is --walk)
