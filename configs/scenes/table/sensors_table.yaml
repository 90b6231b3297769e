# Where the simulated depth camera looks at the table (the original's sensors format; the
# sensing stage reads it): points to look at, each in an object's frame, camera positions
# relative to them, and the OctoMap resolution (m).
camera_config: package://mbm/configs/sensors/camera.yaml
look_objects:
  # the top's centre and two points 0.3 m to either side of it
  - name: "table_top"
    position: [0, 0.0, 0.0]
  - name: "table_top"
    position: [0, -0.3, 0.0]
  - name: "table_top"
    position: [0, 0.3, 0.0]
cam_points:  # straight above, 0.6 to 2 m
  - [0.0, 0.0, 0.6]
  - [0.0, 0.0, 0.8]
  - [0.0, 0.0, 1.0]
  - [0.0, 0.0, 1.2]
  - [0.0, 0.0, 1.4]
  - [0.0, 0.0, 1.6]
  - [0.0, 0.0, 1.8]
  - [0.0, 0.0, 2.0]
resolution: 0.02
