# The pen of Oates et al. (2007). The paper's Figure 3 is lost; these are
# dcabot's documented assumptions (DESIGN.md section 2), all editable.
# Pen frame: origin at the inner lower-left corner, x right, y up, metres;
# headings in degrees counter-clockwise from +x.
name: oates2007
pen:
  width_m: 3.0
  depth_m: 3.0
  wall_height_m: 0.5          # the laser plane (0.33 m) sees the walls
  wall_thickness_m: 0.05
  colour: [205, 200, 190]
floor_colour: [96, 96, 100]
light: {x_m: 1.5, y_m: 1.5, z_m: 3.0, ambient: 0.4, diffuse: 0.6}
start: {x_m: 1.5, y_m: 0.4, heading_deg: 90}
cylinders:
  # A: "dangerous", below the laser plane: seen by sonar and camera only.
  - {name: A, x_m: 0.9, y_m: 2.1, radius_m: 0.10, height_m: 0.25, colour: [255, 105, 180], anomalous: true}
  # B: "safe", above the laser plane: the laser's safe signal inhibits maturation.
  - {name: B, x_m: 2.1, y_m: 0.9, radius_m: 0.10, height_m: 0.60, colour: [255, 105, 180], anomalous: false}
