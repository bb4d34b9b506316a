# Once: "LaserMap: the grid must have 1 to 1e8 cells", exit 1, naming no key.
# run: run {case} --duration 1 --out {out}
# exit: 2
# message: {case}:8:49: robot.localisation.map_resolution_m: 0.001 m gives the MCL map of this pen
# message: more than the 1e8 allowed
analysis: {truth_grid_mm: 500, truth_heading_step_deg: 30}
robot:
  localisation: {method: mcl, map_resolution_m: 0.001}
scenario:
  name: big
  pen: {width_m: 10, depth_m: 10}
  start: {x_m: 5, y_m: 5}
