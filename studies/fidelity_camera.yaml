# Fidelity study, the camera: 160 x 120 pixels at 5 frames a second (the
# paper's VC-C4 went through a frame grabber to an 850 MHz Pentium III that
# also ran the DCA; neither its resolution nor its rate is given), with its
# own calibrated 0.0130 scale (`dcabot calibrate studies/fidelity_camera.yaml`).
experiment:
  name: fidelity_camera
  medians: [15, 30, 60, 120, 240]
  duration_s: 600
  seed: 2007
  output: results/fidelity/camera

sweep:
  pairing: auto

scenario: ../scenarios/oates2007.yaml

robot:
  vision:
    pamp_scale: 0.0130             # `dcabot calibrate` of this file (7-minute walk)

sensors:
  camera:
    width_px: 160
    height_px: 120
    rate_hz: 5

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
