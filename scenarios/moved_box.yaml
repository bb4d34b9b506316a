# The pen of Oates et al. (2007) with a grey box that somebody moves: at 300 s
# box K (0.4 m square, as tall as the walls, so the laser and the sonar see it;
# grey, so the camera's PAMP does not) goes from the north-east corner to the
# south-west part of the pen, and from then on it is anomalous: for a security
# robot the change is the anomaly. Vision PAMP cannot see it; PAMP from a model
# of normal (robot.pamp.source: normal_model) can, wherever the laser reads
# other ranges than the unchanged pen's.
name: moved_box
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
boxes:
  - {name: K, x_m: 2.35, y_m: 2.35, size_x_m: 0.40, size_y_m: 0.40, height_m: 0.50, yaw_deg: 0, colour: [120, 120, 125], anomalous: false}
events:
  - {t_s: 300, object: K, action: move, at: [0.7, 0.9]}
  - {t_s: 300, object: K, action: anomalous, anomalous: true}
