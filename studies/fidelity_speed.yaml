# Fidelity study, the cruise speed: 0.4 m/s, the ConstantVelocity of Aria's
# wander example, with equation 2's full speed raised with it (so that W
# stays in 2..102) and its own calibrated 0.00311scale
# (`dcabot calibrate studies/fidelity_speed.yaml`).
experiment:
  name: fidelity_speed
  medians: [15, 30, 60, 120, 240]
  duration_s: 600
  seed: 2007
  output: results/fidelity/speed

sweep:
  pairing: auto

scenario: ../scenarios/oates2007.yaml

robot:
  controller:
    cruise_speed_mps: 0.4
    v_max_mps: 0.4
  vision:
    pamp_scale: 0.00311            # `dcabot calibrate` of this file (7-minute walk)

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
    robot.vision.pamp_scale: [0.00311, 0.03]   # calibrated, and PAMP saturating as in fidelity.yaml
    analysis.truth_range_mm: [1200, 2400]
  runs: 30
