# Fidelity study, the DCA's cycle rate: the paper's DCA ran as a behaviour
# of the Aria action loop, whose cycle it does not give (Aria's default is
# 100 ms, dcabot's robot.controller.rate_hz 10 Hz); an 850 MHz Pentium III
# also doing the image processing may have run slower. At 5 Hz a cell's
# CSM reaches the same median in twice the time, over twice the path.
experiment:
  name: fidelity_rate
  medians: [15, 30, 60, 120, 240]
  duration_s: 600
  seed: 2007
  output: results/fidelity/rate

sweep:
  pairing: auto

scenario: ../scenarios/oates2007.yaml

robot:
  controller:
    rate_hz: 5                      # sim.physics_rate_hz (100) is a whole multiple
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
  runs: 30
