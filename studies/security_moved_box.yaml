# The security robot (README "A world that changes"): how fast, and at what
# false-positive cost, does the DCA notice a moved box? The paper's pen and
# robot with scenarios/moved_box.yaml (a grey box moved at 300 s, anomalous
# from then on), the paper's medians crossed with the two
# windows of the analysis (the paper's cumulative MCAV, and 30 s segments)
# and the two sources of PAMP (the camera's pink area, the paper's, and the
# prediction error of a model of the unchanged pen, `dcabot train --normal`).
# The median and the window are stream-level keys: with sweep.pairing auto
# the cells of a run index and PAMP source replay one simulation. Run it with
# scripts/run-security.sh, which trains the model first.
experiment:
  name: security_moved_box
  medians: [15, 30, 60, 120, 240]
  duration_s: 600
  seed: 2007
  output: results/security/moved_box

sweep:
  pairing: auto

scenario: ../scenarios/moved_box.yaml

robot:
  vision:
    pamp_scale: 0.00326             # experiments.yaml's calibration
  pamp:                             # for the normal_model cells: scripts/run-security.sh trains it
    model: ../results/security/normal_moved_box.yml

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
  segment_s: 30

study:
  factors:
    dca.migration.median: [15, 30, 60, 120, 240]
    analysis.window: [cumulative, segment]
    robot.pamp.source: [vision, normal_model]
  runs: 10
