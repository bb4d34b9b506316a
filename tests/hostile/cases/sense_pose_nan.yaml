# `sense --pose nan,nan,nan` exited 0 with every range at maximum.
# run: sense --scenario {root}/scenarios/oates2007.yaml --pose nan,nan,nan --out {out}
# exit: 2
# message: --pose x: expected a number in -100..100 m, got nan
