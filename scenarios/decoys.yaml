# A harder problem than "the only short pink object" (issue 17): decoys that
# fool one signal at a time, two anomalous objects, and clutter that hides
# them from the camera. The task is the paper's: a pink object lower than the
# laser plane (0.33 m) is anomalous; everything else is normal.
# Pen frame: origin at the inner lower-left corner, x right, y up, metres.
name: decoys
pen:
  width_m: 4.0
  depth_m: 4.0
  wall_height_m: 0.5
  wall_thickness_m: 0.05
  colour: [205, 200, 190]
floor_colour: [96, 96, 100]
light: {x_m: 2.0, y_m: 2.0, z_m: 3.0, ambient: 0.4, diffuse: 0.6}
start: {x_m: 2.0, y_m: 0.45, heading_deg: 90}
cylinders:
  # A1: the paper's anomalous object, short and pink.
  - {name: A1, x_m: 0.9, y_m: 3.0, radius_m: 0.10, height_m: 0.25, colour: [255, 105, 180], anomalous: true}
  # A2: anomalous too, but small: fewer pink pixels, later to be seen.
  - {name: A2, x_m: 3.2, y_m: 3.2, radius_m: 0.06, height_m: 0.15, colour: [255, 105, 180], anomalous: true}
  # B: tall and pink: PAMP, but the laser sees it (safe).
  - {name: B, x_m: 3.1, y_m: 1.0, radius_m: 0.10, height_m: 0.60, colour: [255, 105, 180], anomalous: false}
  # S: short, of a salmon shade close to pink: sonar sees it, the laser does not.
  - {name: S, x_m: 2.0, y_m: 2.1, radius_m: 0.10, height_m: 0.25, colour: [250, 128, 114], anomalous: false}
boxes:
  # G: short and grey: sonar (danger) sees it, the laser does not, no PAMP.
  - {name: G, x_m: 1.0, y_m: 1.2, size_x_m: 0.30, size_y_m: 0.30, height_m: 0.20, yaw_deg: 0, colour: [128, 128, 128], anomalous: false}
  # C: a tall grey screen in front of A2: it hides A2 from the camera and
  # gives safe when the robot looks at A2 from the south.
  - {name: C, x_m: 3.1, y_m: 2.6, size_x_m: 0.60, size_y_m: 0.06, height_m: 0.50, yaw_deg: 0, colour: [150, 150, 150], anomalous: false}
