# An MLP model holding only its format line (it crashed in MlpModel::load) is
# refused at classifier.mlp.model, naming the file and the missing field.
# make: printf '%%YAML:1.0\n---\nformat: dcabot-mlp-1\n' > {input}
# run: run {root}/experiments.yaml --median 30 --run 0 --duration 1 --set classifier.kind=mlp --set classifier.mlp.model={input} --out {out}
# exit: 2
# message: classifier.mlp.model: {input}: history: missing
