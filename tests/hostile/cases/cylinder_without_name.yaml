# A cylinder without a name was accepted.
# run: truth --scenario {case} --out {out}
# exit: 2
# message: {case}:8:5: cylinders[0]: missing key name
name: unnamed
pen: {width_m: 3, depth_m: 3}
cylinders:
  - {x_m: 0.9, y_m: 2.1, radius_m: 0.1}
start: {x_m: 1.5, y_m: 0.4, heading_deg: 90}
