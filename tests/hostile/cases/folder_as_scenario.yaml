# The same for the scenario key.
# run: config {case}
# exit: 2
# message: {case}:6:11: scenario:
# message: is a folder, not a file
scenario: .
