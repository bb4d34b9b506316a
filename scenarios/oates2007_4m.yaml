# The pen of Oates et al. (2007) at 4 m: the paper does not give the pen's
# size (Figure 3 is lost), so dcabot ships alternatives of plausible size
# for the fidelity study (README "Why our Figure 4 differs from the paper's").
# Assumption: the layout of scenarios/oates2007.yaml scaled with the pen:
# the cylinders at the same fractions of the width and depth (A at 0.3, 0.7;
# B at 0.7, 0.3), their sizes unchanged (they are objects, not the pen),
# the robot starting centred, 0.4 m from the lower wall, facing up, and the
# light centred 3 m above the floor.
name: oates2007_4m
pen:
  width_m: 4.00
  depth_m: 4.00
  wall_height_m: 0.5          # the laser plane (0.33 m) sees the walls
  wall_thickness_m: 0.05
  colour: [205, 200, 190]
floor_colour: [96, 96, 100]
light: {x_m: 2.00, y_m: 2.00, z_m: 3.0, ambient: 0.4, diffuse: 0.6}
start: {x_m: 2.00, y_m: 0.4, heading_deg: 90}
cylinders:
  # A: "dangerous", below the laser plane: seen by sonar and camera only.
  - {name: A, x_m: 1.20, y_m: 2.80, radius_m: 0.10, height_m: 0.25, colour: [255, 105, 180], anomalous: true}
  # B: "safe", above the laser plane: the laser's safe signal inhibits maturation.
  - {name: B, x_m: 2.80, y_m: 1.20, radius_m: 0.10, height_m: 0.60, colour: [255, 105, 180], anomalous: false}
