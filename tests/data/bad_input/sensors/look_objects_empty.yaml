# Where a simulated depth camera looks at mbm's built-in box scene (the original's sensors
# format; the sensing stage reads it): objects to look at, camera positions relative to them,
# and the OctoMap resolution (m).
camera_config: package://mbm/configs/sensors/camera.yaml
look_objects: []
cam_points:
  - [0.0, 0.0, 0.8]
  - [0.0, 0.0, 1.2]
  - [0.0, 0.0, 1.6]
resolution: 0.025
