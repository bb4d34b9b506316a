# Once did not finish in 60 s.
# run: run {case} --duration 1 --out {out}
# exit: 2
# message: robot.antigen.square_mm: expected a number in 10..10000 mm, got 1
robot: {antigen: {square_mm: 1}}
