# Infinite headings too.
# run: sense --scenario {root}/scenarios/oates2007.yaml --pose 1,1,inf --out {out}
# exit: 2
# message: --pose heading: expected a number in -360..360 deg, got inf
