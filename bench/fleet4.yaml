# The four-robot side of the fleet benchmark (bench/fleet_ratio.sh): patrol.yaml's
# settings with four robots, one at each wall's middle facing in.
experiment:
  name: patrol
  medians: [15, 30, 60, 120, 240]
  runs_per_median: 3
  duration_s: 600
  seed: 2007
  output: results/fleet_bench

sweep:
  pairing: independent

scenario: ../scenarios/oates2007.yaml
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

robots:
  - {name: r0, start: {x_m: 1.5, y_m: 0.4, heading_deg: 90}}
  - {name: r1, start: {x_m: 1.5, y_m: 2.6, heading_deg: 270}}
  - {name: r2, start: {x_m: 0.4, y_m: 1.5, heading_deg: 0}}
  - {name: r3, start: {x_m: 2.6, y_m: 1.5, heading_deg: 180}}
