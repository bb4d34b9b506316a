# A Pioneer model the table does not know fails at its key before any link is
# opened or any run folder is made (the port below does not exist).
# run: run {case} --median 30 --run 0 --duration 1 --out {out}
# exit: 2
# message: {case}:10:10: p3dx.model: unknown robot model 'p3dx-xl' (known: auto, p3dx,
device: p3dx
p3dx:
  port: /dev/null/no-robot-here
  laser_port: ""
  model: p3dx-xl
