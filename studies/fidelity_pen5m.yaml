# Fidelity study, the pen: a 5 m pen (scenarios/oates2007_5m.yaml, the
# cylinders placed proportionally) with its own calibrated 0.00672scale
# (`dcabot calibrate studies/fidelity_pen5m.yaml`, seven minutes).
experiment:
  name: fidelity_pen5m
  medians: [15, 30, 60, 120, 240]
  duration_s: 600
  seed: 2007
  output: results/fidelity/pen5m

sweep:
  pairing: auto

scenario: ../scenarios/oates2007_5m.yaml

robot:
  vision:
    pamp_scale: 0.00672            # `dcabot calibrate` of this file (7-minute walk)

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
    robot.vision.pamp_scale: [0.00672, 0.03]   # calibrated, and PAMP saturating as in fidelity.yaml
    analysis.truth_range_mm: [1200, 2400]
  runs: 30
