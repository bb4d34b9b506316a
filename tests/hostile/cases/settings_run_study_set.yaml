# run makes one run: a study setting was ignored but written into config.yaml.
# run: run {root}/experiments.yaml --set study.factors.dca.cells=[5,6] --duration 1 --out {out}
# exit: 2
# message: `dcabot run` does not use study.factors.dca.cells (a study is run by `dcabot sweep`)
