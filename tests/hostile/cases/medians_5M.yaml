# A 5,000,000-element medians list once peaked at 2.4 GB.
# make: awk 'BEGIN { printf "experiment:\n  medians: ["; for (i = 0; i < 5000000; i++) printf "1,"; print "1]" }' > {input}
# run: run {input} --duration 1 --out {out}
# exit: 2
# message: more than 200000 values
