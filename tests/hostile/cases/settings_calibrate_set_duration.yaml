# The same through --set.
# run: calibrate {root}/experiments.yaml --set experiment.duration_s=5
# exit: 2
# message: --set experiment.duration_s=5: `dcabot calibrate` does not use experiment.duration_s
