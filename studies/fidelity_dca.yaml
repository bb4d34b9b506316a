# Fidelity study, the DCA's unknowns: the paper does not give the size of
# the cell population, nor how antigen copies are given to cells. Both are
# stream-level keys: one simulation per run index serves every cell.
experiment:
  name: fidelity_dca
  medians: [15, 30, 60, 120, 240]
  duration_s: 600
  seed: 2007
  output: results/fidelity/dca

sweep:
  pairing: auto

scenario: ../scenarios/oates2007.yaml

robot:
  vision:
    pamp_scale: 0.00326             # experiments.yaml's calibration (7-minute walk)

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

study:
  factors:
    dca.migration.median: [15, 30, 60, 120, 240]
    dca.cells: [20, 500]
    dca.assignment: [random, round_robin]
  runs: 30
