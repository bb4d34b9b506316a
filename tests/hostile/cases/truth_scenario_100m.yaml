# truth --scenario skipped the bound run enforces (a 100 m pen: 61 s, 1.2 GB, 344 MB written).
# run: truth --scenario {case} --out {out}
# exit: 2
# message: {case}: analysis.truth_grid_mm: the theoretical model would sample 11155600 positions (at most 1000000)
name: big
pen: {width_m: 100, depth_m: 100}
start: {x_m: 50, y_m: 50}
