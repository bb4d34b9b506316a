# A patrol of two robots in the pen of Oates et al. (2007), the paper's own
# future work: "a multi-robot system, with dynamically changing routes and
# shared anomaly information". Both robots wander the default pen, each with
# its own controller and DCA; every second each sends its MCAV table to the
# other over the radio. `dcabot run patrol.yaml` writes one run folder with
# robot0/ and robot1/ (each a one-robot run's files: its own score in
# fpfn.csv, its merged view's in fpfn_merged.csv), and beside them the fleet's
# fleet_fpfn.csv, fleet_coverage.csv and radio.csv. `dcabot sweep patrol.yaml`
# runs the median sweep; its Figure 4 is the fleet's. Every key not given is
# experiments.yaml's default (README "Configuration reference").
experiment:
  name: patrol
  medians: [15, 30, 60, 120, 240]
  runs_per_median: 3
  duration_s: 600
  seed: 2007
  output: results/patrol

sweep:
  pairing: independent

scenario: scenarios/oates2007.yaml
device: sim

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
  sharing: mcav                     # none | presentations | mcav
  mcav_period_s: 1.0
  radio: {range_m: 10, loss: 0.05, latency_s: 0.2}
  route: wander                     # wander | coverage

robots:                             # robot0 starts where the one robot does
  - {name: scout, start: {x_m: 1.5, y_m: 0.4, heading_deg: 90}}
  - {name: guard, start: {x_m: 1.5, y_m: 2.6, heading_deg: 270}}
