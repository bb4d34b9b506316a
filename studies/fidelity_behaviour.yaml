# Fidelity study, the behaviour: the paper's controller is "an extension of
# the Aria library's 'wander' architecture": robot.controller.behaviour
# aria_wander (issue 22 item 2), with equation 2's full speed at its 400 mm/s
# and its own calibrated PAMP scale (`dcabot calibrate
# studies/fidelity_behaviour.yaml`, seven minutes).
experiment:
  name: fidelity_behaviour
  medians: [15, 30, 60, 120, 240]
  duration_s: 600
  seed: 2007
  output: results/fidelity/behaviour

sweep:
  pairing: auto

scenario: ../scenarios/oates2007.yaml

robot:
  controller:
    behaviour: aria_wander          # Aria's wander example (README "Driving")
    v_max_mps: 0.4                  # its ConstantVelocity: equation 2's full speed
  vision:
    pamp_scale: 0.00416            # `dcabot calibrate` of this file (7-minute walk)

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
    robot.vision.pamp_scale: [0.00416, 0.03]   # calibrated, and PAMP saturating as in fidelity.yaml
    analysis.truth_range_mm: [1200, 2400]
  runs: 30
