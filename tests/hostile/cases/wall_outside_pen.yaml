# A wall from (1, 1) to (10, 1) in a 3 m pen was accepted.
# run: sense --scenario {case} --pose 1.5,2,0 --out {out}
# exit: 2
# message: {case}:8:5: walls[0]: wall 'long' ends at (10, 1), outside the pen [0, 3] x [0, 3] m
name: walled
pen: {width_m: 3, depth_m: 3}
walls:
  - {name: long, x0_m: 1, y0_m: 1, x1_m: 10, y1_m: 1}
start: {x_m: 1.5, y_m: 2, heading_deg: 0}
