# Where the simulated depth camera looks at the thin bookshelf (the original's sensors format;
# the sensing stage reads it): points to look at, each in an object's frame, camera
# positions relative to them, and the OctoMap resolution (m).
camera_config: package://mbm/configs/sensors/camera.yaml
look_objects:
  # the middle of each of the five compartments, 0.2 m above its board
  - name: "shelf_bottom"
    position: [0.0, 0.0, 0.2]
  - name: "shelf_middle_bottom"
    position: [0.0, 0.0, 0.2]
  - name: "shelf_middle"
    position: [0.0, 0.0, 0.2]
  - name: "shelf_middle_top"
    position: [0.0, 0.0, 0.2]
  - name: "shelf_top"
    position: [0.0, 0.0, 0.2]
cam_points:  # straight above, 0.5 to 1.5 m
  - [0.0, 0.0, 0.5]
  - [0.0, 0.0, 0.7]
  - [0.0, 0.0, 0.9]
  - [0.0, 0.0, 1.1]
  - [0.0, 0.0, 1.3]
  - [0.0, 0.0, 1.5]
resolution: 0.02
