# Once: --dca-seed 2^64 (and 1e26) wrapped silently.
# run: replay {root}/no-such-run --dca-seed 18446744073709551616
# exit: 2
# message: --dca-seed: expected an integer in 0..18446744073709551615, got 18446744073709551616
