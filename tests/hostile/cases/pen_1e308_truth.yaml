# A pen of 1e308 m put uninitialised bytes in truth.gp.
# run: truth --scenario {case} --out {out}
# exit: 2
# message: {case}:6:16: pen.width_m: expected a number in 0.5..100 m, got 1e308
name: huge
pen: {width_m: 1e308, depth_m: 3}
start: {x_m: 1.5, y_m: 1.5}
