%YAML:1.0
---
format: dcabot-mlp-1
history: 0
description: "hand-madehistory"
training_seeds: [ "42", "18446744073709551615" ]
network:
   format: 3
   layer_sizes: !!opencv-matrix
      rows: 1
      cols: 3
      dt: i
      data: [ 3, 2, 1 ]
   activation_function: SIGMOID_SYM
   f_param1: 6.6666666666666663e-01
   f_param2: 1.7159000000000000e+00
   min_val: -9.4999999999999996e-01
   max_val: 9.4999999999999996e-01
   min_val1: -9.7999999999999998e-01
   max_val1: 9.79999999999998e-01
   input_scale: [ 1., 0., 1., 0., 1., 0. ]
   output_scale: [ 18888888888888888888888888888888888888888888888888888888888888888888888888888888888888888888888888888888888888888888., 0. ]
   inv_output_scale: [ 1., 0. ]
   weights:
      - [ 1., 0., 0., 0., -1., 0., 5., 0. ]
      - [ 2., 0., 0. ]
