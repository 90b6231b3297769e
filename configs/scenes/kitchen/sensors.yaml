# Where the simulated depth camera looks at the kitchen (the original's sensors format; the
# sensing stage reads it): points to look at, each in an object's frame, camera positions
# relative to them, and the OctoMap resolution (m). The look points are the original's, given
# from the cupboard's object pose (its first collision shape, the bottom board's centre (0.8135,
# -0.3, 1.346) in the kitchen frame): in the kitchen frame they stand 1 m into the units at y =
# 0.5 and -0.5 (above the counter and the dishwasher), 0.3 to 2 m high.
camera_config: package://mbm/configs/sensors/camera.yaml
look_objects:
  - name: "cupboard"
    position: [0.1865, 0.8, -0.346]  # [1, 0.5, 1] in the kitchen frame
  - name: "cupboard"
    position: [0.1865, 0.8, 0.154]  # [1, 0.5, 1.5] in the kitchen frame
  - name: "cupboard"
    position: [0.1865, 0.8, 0.654]  # [1, 0.5, 2] in the kitchen frame
  - name: "cupboard"
    position: [0.1865, -0.2, -1.046]  # [1, -0.5, 0.3] in the kitchen frame
  - name: "cupboard"
    position: [0.1865, -0.2, 0.154]  # [1, -0.5, 1.5] in the kitchen frame
  - name: "cupboard"
    position: [0.1865, -0.2, 0.654]  # [1, -0.5, 2] in the kitchen frame
cam_points:  # 0.5 m in front of and behind the look point, at y 0 and -0.5, 0.3 to 2.5 m up (one at 1.3 m, as in the original)
  - [-0.5, 0.0, 0.3]
  - [-0.5, 0.0, 1.0]
  - [-0.5, 0.0, 1.5]
  - [-0.5, 0.0, 2.0]
  - [-0.5, 0.0, 2.5]
  - [0.5, 0.0, 0.3]
  - [0.5, 0.0, 1.0]
  - [0.5, 0.0, 1.5]
  - [0.5, 0.0, 2.0]
  - [0.5, 0.0, 2.5]
  - [-0.5, -0.5, 0.3]
  - [-0.5, -0.5, 1.0]
  - [-0.5, -0.5, 1.3]
  - [-0.5, -0.5, 2.0]
  - [-0.5, -0.5, 2.5]
  - [0.5, -0.5, 0.3]
  - [0.5, -0.5, 1.0]
  - [0.5, -0.5, 1.5]
  - [0.5, -0.5, 2.0]
  - [0.5, -0.5, 2.5]
resolution: 0.02
