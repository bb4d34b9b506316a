# Why our Figure 4 differs from the paper's (README): the fidelity study.
# This file is its first part: the paper's medians crossed with the unknowns
# that a stream replay may vary, so that its 1200 runs need 30 simulations
# (sweep.pairing auto shares one simulation per run index across its cells):
# the PAMP scale (the paper calibrated it on its own walk; we do not know
# its value) and the theoretical model's range (the paper's Java model is
# not described beyond "the properties of the test pen"). The unknowns that
# change the simulation itself (the pen, the cruise speed, how far PAMP sees,
# the camera) are the other files studies/fidelity_*.yaml, each crossed with
# the medians; scripts/run-fidelity.sh runs them all.
experiment:
  name: fidelity
  medians: [15, 30, 60, 120, 240]
  duration_s: 600
  seed: 2007
  output: results/fidelity/base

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
    robot.vision.pamp_scale: [0.001, 0.00326, 0.01, 0.03]
    analysis.truth_range_mm: [1200, 2400]
  runs: 30
