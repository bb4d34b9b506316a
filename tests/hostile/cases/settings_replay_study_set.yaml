# replay refuses a study setting before it reads the run folder.
# run: replay {root} --set study.runs=2 --out {out}
# exit: 2
# message: --set study.runs=2: `dcabot replay` does not use study.runs
