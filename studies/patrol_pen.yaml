# The patrol's worked study (README "Several robots: a patrol that shares
# what it learns"), in the paper's 3 m pen: 1, 2 and 4 robots (the first N of the
# robots: list) x sharing none / presentations / mcav x route wander /
# coverage, at M30, 3 runs of 600 s each. patrol.sharing is a stream-level
# key: with sweep.pairing auto the wander cells of a run index and fleet size
# replay one simulation; a coverage route steers by what was shared, so its
# cells are simulated each. Run with scripts/run-patrol.sh; the tables come
# from scripts/patrol-summary.py.
experiment:
  name: patrol_pen
  medians: [30]
  duration_s: 600
  seed: 2007
  output: results/patrol_study/pen

sweep:
  pairing: auto

scenario: ../scenarios/oates2007.yaml

robot:
  vision:
    pamp_scale: 0.00326             # experiments.yaml's calibration

dca:
  cells: 100
  migration:
    spread: 0.5
  weights:
    csm: [2, 1, 2]
    semi: [0, 0, 3]
    mature: [2, 1, -3]

analysis:
  mcav_threshold: 0.6

patrol:
  mcav_period_s: 1.0
  radio: {range_m: 10, loss: 0.05, latency_s: 0.2}

robots:
  - {name: r0, start: {x_m: 1.5, y_m: 0.4, heading_deg: 90}}
  - {name: r1, start: {x_m: 1.5, y_m: 2.6, heading_deg: 270}}
  - {name: r2, start: {x_m: 0.4, y_m: 1.5, heading_deg: 0}}
  - {name: r3, start: {x_m: 2.6, y_m: 1.5, heading_deg: 180}}

study:
  runs: 3
  factors:
    patrol.robots: [1, 2, 4]
    patrol.sharing: [none, presentations, mcav]
    patrol.route: [wander, coverage]
