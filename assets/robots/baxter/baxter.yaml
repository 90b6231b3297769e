# baxter: robot description in the original MotionBenchMaker's format (written by mbm robot fit-primitives from baxter.yaml).
urdf: baxter.urdf
srdf: baxter.srdf
kinematics: kinematics.yaml
limits: joint_limits.yaml
robot_state:
  joint_state:
    name: [left_e0, left_e1, left_s0, left_s1, left_w0, left_w1, left_w2, right_e0, right_e1, right_s0, right_s1, right_w0, right_w1, right_w2]
    position: [0.00421845, 1.39861, -0.00345146, 0.0118884, 0.0145728, 0.238918, 0.00076699, 0.00230097, 1.41586, 0.00115049, 0.0145728, -0.00115049, 0.253107, -0.18868]
