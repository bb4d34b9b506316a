# The same for every command's --out.
# run: truth --scenario {root}/scenarios/oates2007.yaml --out ''
# exit: 2
# message: --out: must not be empty
