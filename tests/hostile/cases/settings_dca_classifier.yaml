# dca runs the DCA alone: a classifier setting ran the DCA anyway.
# run: dca --signals {root}/dca/examples/stream.csv --set classifier.kind=fuzzy --out {out}
# exit: 2
# message: --set classifier.kind=fuzzy: `dcabot dca` does not use classifier.kind
