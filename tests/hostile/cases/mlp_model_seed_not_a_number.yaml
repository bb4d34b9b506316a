# training_seeds: ["abc"] gave "failed: stoull" (exit 1); now the field is named.
# make: printf '%%YAML:1.0\n---\nformat: dcabot-mlp-1\nhistory: 0\ntraining_seeds: ["abc"]\n' > {input}
# run: run {root}/experiments.yaml --median 30 --run 0 --duration 1 --set classifier.kind=mlp --set classifier.mlp.model={input} --out {out}
# exit: 2
# message: {input}: training_seeds[0]: expected an unsigned 64-bit integer (a world seed), got 'abc'
