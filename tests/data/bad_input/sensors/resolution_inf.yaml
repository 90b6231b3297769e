# Where a simulated depth camera looks at mbm's built-in box scene (the original's sensors
# format; the sensing stage reads it): objects to look at, camera positions relative to them,
# and the OctoMap resolution (m).
camera_config: package://mbm/configs/sensors/camera.yaml
look_objects:
  - name: "side_left"
    position: [0, 0.0, 0.0]
  - name: "side_right"
    position: [0, 0.0, 0.0]
  - name: "base"
    position: [-0.1, 0.0, 0.0]
cam_points:
  - [0.0, 0.0, 0.8]
  - [0.0, 0.0, 1.2]
  - [0.0, 0.0, 1.6]
resolution: .inf
