# Where the simulated depth camera looks at the tall bookshelf (the original's sensors format;
# the sensing stage reads it): points to look at, each in an object's frame, camera
# positions relative to them, and the OctoMap resolution (m).
camera_config: package://mbm/configs/sensors/camera.yaml
look_objects:
  # each of the three compartments, a quarter of the width to either side of the middle
  - name: "shelf_bottom"
    position: [0.0, -0.25, 0.2]
  - name: "shelf_middle_bottom"
    position: [0.0, -0.25, 0.2]
  - name: "shelf_middle_top"
    position: [0.0, -0.25, 0.2]
  - name: "shelf_bottom"
    position: [0.0, 0.25, 0.2]
  - name: "shelf_middle_bottom"
    position: [0.0, 0.25, 0.2]
  - name: "shelf_middle_top"
    position: [0.0, 0.25, 0.2]
cam_points:  # straight above, 0.2 to 1.4 m
  - [0.0, 0.0, 0.2]
  - [0.0, 0.0, 0.4]
  - [0.0, 0.0, 0.6]
  - [0.0, 0.0, 0.8]
  - [0.0, 0.0, 1.0]
  - [0.0, 0.0, 1.2]
  - [0.0, 0.0, 1.4]
resolution: 0.02
