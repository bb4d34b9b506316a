# Fidelity study, how far PAMP sees: the smallest pink region counted,
# robot.vision.min_region_px (default 12 px: any distance the camera sees).
# A cylinder 0.2 m wide and 0.25 m tall fills about 4500 px of the 320 x 240
# image at 1.2 m (the theoretical model's range) and about 1500 px at 2 m.
# A sensor-level key: every level drives the same paths, each simulated.
experiment:
  name: fidelity_pamp_range
  medians: [15, 30, 60, 120, 240]
  duration_s: 600
  seed: 2007
  output: results/fidelity/pamp_range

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
    robot.vision.min_region_px: [1500, 4500]
  runs: 30
