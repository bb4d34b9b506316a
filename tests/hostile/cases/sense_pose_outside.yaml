# A pose outside the arena.
# run: sense --scenario {root}/scenarios/oates2007.yaml --pose 5,5,0 --out {out}
# exit: 2
# message: is outside the arena
