# An unterminated quote swallowed the keys after it (the scenario was lost).
# run: run {case} --duration 1 --out {out}
# exit: 2
# message: {case}:6:9: a quoted value runs across lines (is its closing quote missing?)
experiment:
  name: "abc
  duration_s: 5
scenario: "scenarios/oates2007.yaml"
