# The experiment of Oates et al. (2007), section 4: the robot wanders the pen
# for ten minutes; the DCA's migration-threshold median is swept over
# M15..M240, three runs each. Every key not given here takes the default
# documented in the README ("Configuration reference"); `dcabot run` and
# `dcabot sweep` write the fully resolved file as config.yaml in each folder.
experiment:
  name: oates2007
  medians: [15, 30, 60, 120, 240]   # migration threshold medians (CSM units)
  runs_per_median: 3
  duration_s: 600                   # ten minutes of simulated time per run
  seed: 2007                        # every run's seeds derive from this
  output: results/oates2007         # the sweep folder (relative to the working directory)

sweep:
  pairing: independent              # the paper's design: each run its own world

scenario: scenarios/oates2007.yaml  # relative to this file
device: sim                         # sim | p3dx (the real robot; see README)

robot:
  vision:
    pamp_scale: 0.00326             # from `dcabot calibrate experiments.yaml` (7-minute walk)

dca:
  cells: 100
  migration:
    spread: 0.5                     # thresholds uniform in median * (1 -+ 0.5)
  weights:                          # columns: PAMP, danger, safe
    csm: [2, 1, 2]
    semi: [0, 0, 3]
    mature: [2, 1, -3]

analysis:
  mcav_threshold: 0.6               # MCAV above this is anomalous (0.6 itself is normal)
