# Once: "...: cannot read training image", naming no key or line.
# run: run {case} --duration 1 --out {out}
# exit: 2
# message: {case}:8:21: robot.vision.training_image: /nonexistent/pink.png: cannot read training image
scenario: ../../../scenarios/oates2007.yaml
robot:
  vision:
    training_image: /nonexistent/pink.png
