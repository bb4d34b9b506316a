# One row with 2e9 copies took 5.3 s; copies per row are bounded.
# make: printf 't_s,pamp,danger,safe,antigen,copies\n0.1,0,0,0,7,5\n0.2,0,0,0,7,2000000000\n' > {input}
# run: dca --signals {input} --out {out}
# exit: 2
# message: {input}:3: copies: at most 100000 copies in one cycle, got 2000000000
