# The pen of Oates et al. (2007) with an intruder: a short pink cylinder
# (below the laser plane, like A) that enters by the west wall at 300 s,
# crosses the pen at 0.05 m/s along y = 1.5 and leaves by the east wall
# (disappears) at 348 s. It is anomalous while it is in the pen.
name: intruder
pen:
  width_m: 3.0
  depth_m: 3.0
  wall_height_m: 0.5
  wall_thickness_m: 0.05
  colour: [205, 200, 190]
floor_colour: [96, 96, 100]
light: {x_m: 1.5, y_m: 1.5, z_m: 3.0, ambient: 0.4, diffuse: 0.6}
start: {x_m: 1.5, y_m: 0.4, heading_deg: 90}
cylinders:
  - {name: A, x_m: 0.9, y_m: 2.1, radius_m: 0.10, height_m: 0.25, colour: [255, 105, 180], anomalous: true}
  - {name: B, x_m: 2.1, y_m: 0.9, radius_m: 0.10, height_m: 0.60, colour: [255, 105, 180], anomalous: false}
  - {name: I, x_m: 0.15, y_m: 1.5, radius_m: 0.10, height_m: 0.25, colour: [255, 105, 180], anomalous: true, present: false}
events:
  - {t_s: 300, object: I, action: appear}
  - {t_s: 300, object: I, action: follow, waypoints: [[2.85, 1.5]], speed_mps: 0.05}
  - {t_s: 354, object: I, action: disappear}
