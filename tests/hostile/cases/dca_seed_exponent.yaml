# Once: --dca-seed 1e26 accepted as a wrapped integer.
# run: replay {root}/no-such-run --dca-seed 1e26
# exit: 2
# message: --dca-seed: expected an integer in 0..18446744073709551615, got 1e26
