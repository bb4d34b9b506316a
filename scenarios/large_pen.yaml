# A larger, non-square pen with three cylinders and a box, so nothing in
# dcabot is tied to one layout. Two short pink cylinders are anomalous.
name: large_pen
pen:
  width_m: 5.0
  depth_m: 4.0
  wall_height_m: 0.5
  wall_thickness_m: 0.05
  colour: [205, 200, 190]
floor_colour: [96, 96, 100]
light: {x_m: 2.5, y_m: 2.0, z_m: 3.5, ambient: 0.4, diffuse: 0.6}
start: {x_m: 0.6, y_m: 0.6, heading_deg: 45}
cylinders:
  - {name: A1, x_m: 1.2, y_m: 3.0, radius_m: 0.10, height_m: 0.25, colour: [255, 105, 180], anomalous: true}
  - {name: A2, x_m: 4.0, y_m: 1.0, radius_m: 0.12, height_m: 0.20, colour: [255, 105, 180], anomalous: true}
  - {name: B, x_m: 3.0, y_m: 2.8, radius_m: 0.10, height_m: 0.60, colour: [255, 105, 180], anomalous: false}
boxes:
  - {name: crate, x_m: 2.2, y_m: 1.5, size_x_m: 0.4, size_y_m: 0.3, height_m: 0.45, yaw_deg: 30, colour: [120, 90, 60]}
