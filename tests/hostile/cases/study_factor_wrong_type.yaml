# A study level of the wrong type fails where it is written, before any folder.
# run: sweep {case} --out {out} --no-figures
# exit: 2
# message: {case}:9:21: dca.cells: expected an integer in 1..100000, got many
experiment:
  duration_s: 1
study:
  factors:
    dca.cells: [50, many]
