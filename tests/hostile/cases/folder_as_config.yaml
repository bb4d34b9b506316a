# A folder given as a config was reported as "file not found".
# run: run {root}/scenarios --duration 1 --out {out}
# exit: 2
# message: scenarios: is a folder, not a file
