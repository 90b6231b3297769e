# Where the simulated depth camera looks at the table with bars (the original's sensors format;
# the sensing stage reads it): points to look at, each in an object's frame, camera positions
# relative to them, and the OctoMap resolution (m). The look points are the original's, given
# from the shelves' object pose (the top board's centre (0.59, 0, 0.88) in the table's frame):
# in the table's frame they lie in its front plane (x 0) at y 0, +-0.25 and +-0.5, z 0.4, 0.6
# and 0.8.
camera_config: package://mbm/configs/sensors/camera.yaml
look_objects:
  - name: "shelves"
    position: [-0.59, -0.25, -0.28]  # [0, -0.25, 0.6] in the table's frame
  - name: "shelves"
    position: [-0.59, 0.25, -0.28]  # [0, 0.25, 0.6] in the table's frame
  - name: "shelves"
    position: [-0.59, -0.25, -0.08]  # [0, -0.25, 0.8] in the table's frame
  - name: "shelves"
    position: [-0.59, 0.25, -0.08]  # [0, 0.25, 0.8] in the table's frame
  - name: "shelves"
    position: [-0.59, -0.25, -0.48]  # [0, -0.25, 0.4] in the table's frame
  - name: "shelves"
    position: [-0.59, 0.25, -0.48]  # [0, 0.25, 0.4] in the table's frame
  - name: "shelves"
    position: [-0.59, -0.5, -0.28]  # [0, -0.5, 0.6] in the table's frame
  - name: "shelves"
    position: [-0.59, 0.5, -0.28]  # [0, 0.5, 0.6] in the table's frame
  - name: "shelves"
    position: [-0.59, -0.5, -0.08]  # [0, -0.5, 0.8] in the table's frame
  - name: "shelves"
    position: [-0.59, 0.5, -0.08]  # [0, 0.5, 0.8] in the table's frame
  - name: "shelves"
    position: [-0.59, -0.5, -0.48]  # [0, -0.5, 0.4] in the table's frame
  - name: "shelves"
    position: [-0.59, 0.5, -0.48]  # [0, 0.5, 0.4] in the table's frame
  - name: "shelves"
    position: [-0.59, 0, -0.08]  # [0, 0, 0.8] in the table's frame
  - name: "shelves"
    position: [-0.59, 0, -0.48]  # [0, 0, 0.4] in the table's frame
  - name: "shelves"
    position: [-0.59, 0, -0.28]  # [0, 0, 0.6] in the table's frame
cam_points:  # 0.3 m in front of the look point, level with it and 0.1 m above and below
  - [-0.3, 0.0, 0.6]
  - [-0.3, 0.0, 0.7]
  - [-0.3, 0.0, 0.5]
resolution: 0.02
