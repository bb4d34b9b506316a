%YAML:1.0
---
format: dcabot-normal-1
description: hand-made
training_seeds: [ "7" ]
features:
   beams: 1
   fov_half_deg: 24.
   range_max_m: 8.
   area_full_px: 5000.
neighbours: 2
heading_weight_m: 0.3
samples: 4
poses: [ 0., 0., 0., 1., 0., 0., 0., 1., 0., 1., 1., 90. ]
readings: [ 0.1, 0., 0.3, 0.5, 0.5, 0., 0.7, 1. ]
