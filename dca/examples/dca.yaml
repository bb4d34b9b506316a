# The DCA alone, in its fully deterministic mode: `dcabot dca --config
# dca/examples/dca.yaml --signals dca/examples/stream.csv --out DIR`.
# Only the dca: section is given; every other section keeps its defaults.
dca:
  variant: classic            # classic | deterministic (the dDCA)
  cells: 10
  weights:                    # columns: PAMP, danger, safe (the paper's defaults)
    csm: [2, 1, 2]
    semi: [0, 0, 3]
    mature: [2, 1, -3]
  ddca:
    safe_weight: 2            # dDCA only: k = (pamp + danger) - safe_weight * safe
  migration:
    median: 30                # unused here: fixed thresholds below replace the draws
    spread: 0.5
  thresholds: [15, 18, 21, 25, 28, 32, 35, 38, 42, 45]  # one per cell, kept after reset
  assignment: round_robin     # random | round_robin
  flush_at_end: false
