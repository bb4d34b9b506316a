# A defuzzifier resolution of 1e9 made a 2 s run hang; it is refused at once.
# make: sed 's/Centroid 200/Centroid 1000000000/' {root}/classify/rules/default.fll > {input}
# run: run {root}/experiments.yaml --median 30 --run 0 --duration 1 --set classifier.kind=fuzzy --set classifier.fuzzy.rules={input} --out {out}
# exit: 2
# message: {input}: OutputVariable anomaly, defuzzifier: resolution 1000000000: expected 10..10000
