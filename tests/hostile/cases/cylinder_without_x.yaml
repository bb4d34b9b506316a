# A missing x_m was called "outside the arena".
# run: truth --scenario {case} --out {out}
# exit: 2
# message: {case}:8:5: cylinders[0]: missing key x_m
name: no_x
pen: {width_m: 3, depth_m: 3}
cylinders:
  - {name: A, y_m: 2.1, radius_m: 0.1}
start: {x_m: 1.5, y_m: 0.4, heading_deg: 90}
