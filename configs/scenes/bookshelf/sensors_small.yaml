# Where the simulated depth camera looks at the small bookshelf (the original's sensors format;
# the sensing stage reads it): points to look at, each in an object's frame, camera
# positions relative to them, and the OctoMap resolution (m).
camera_config: package://mbm/configs/sensors/camera.yaml
look_objects:
  # the compartment's middle, 0.2 m above the bottom board, and the front of each side wall
  - name: "shelf_bottom"
    position: [0.0, 0.0, 0.2]
  - name: "side_left"
    position: [-0.6, 0.0, 0.0]
  - name: "side_right"
    position: [-0.6, 0.0, 0.0]
cam_points:  # straight above, 0.6 to 1.4 m
  - [0.0, 0.0, 0.6]
  - [0.0, 0.0, 0.7]
  - [0.0, 0.0, 0.8]
  - [0.0, 0.0, 0.9]
  - [0.0, 0.0, 1.0]
  - [0.0, 0.0, 1.1]
  - [0.0, 0.0, 1.2]
  - [0.0, 0.0, 1.3]
  - [0.0, 0.0, 1.4]
resolution: 0.02
