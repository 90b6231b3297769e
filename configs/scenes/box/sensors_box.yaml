# Where the simulated depth camera looks at the original's box (scene_box.yaml; the original's
# sensors format, the sensing stage reads it): points to look at, each in an object's frame,
# camera positions relative to them, and the OctoMap resolution (m).
camera_config: package://mbm/configs/sensors/camera.yaml
look_objects:
  # the two side walls' centres, and the floor 0.1 m in front of its centre
  - name: "side_left"
    position: [0, 0.0, 0.0]
  - name: "side_right"
    position: [0, 0.0, 0.0]
  - name: "base"
    position: [-0.1, 0.0, 0.0]
cam_points:  # straight above, 0.6 to 2 m
  - [0.0, 0.0, 0.6]
  - [0.0, 0.0, 0.8]
  - [0.0, 0.0, 1.0]
  - [0.0, 0.0, 1.2]
  - [0.0, 0.0, 1.4]
  - [0.0, 0.0, 1.6]
  - [0.0, 0.0, 1.8]
  - [0.0, 0.0, 2.0]
resolution: 0.025
