# A rule naming a term its variable lacks was dropped by fuzzylite (only a
# "[syntax error]" on stderr) and the run went on; now the rule is named.
# make: sed 's/then anomaly is high/then anomaly is enormous/' {root}/classify/rules/default.fll > {input}
# run: run {root}/experiments.yaml --median 30 --run 0 --duration 1 --set classifier.kind=fuzzy --set classifier.fuzzy.rules={input} --out {out}
# exit: 2
# message: rule 'if pamp is high and safe is low then anomaly is enormous': fuzzylite cannot parse it
