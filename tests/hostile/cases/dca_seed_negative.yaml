# Once: --dca-seed -5 wrapped silently to 18446744073709551611.
# run: replay {root}/no-such-run --dca-seed=-5
# exit: 2
# message: --dca-seed: expected an integer in 0..18446744073709551615, got -5
