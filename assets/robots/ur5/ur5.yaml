# ur5: robot description in the original MotionBenchMaker's format (written by mbm robot fit-primitives from ur5.yaml).
urdf: ur5.urdf
srdf: ur5.srdf
kinematics: kinematics.yaml
limits: joint_limits.yaml
robot_state:
  joint_state:
    name: [shoulder_pan_joint, shoulder_lift_joint, elbow_joint, wrist_1_joint, wrist_2_joint, wrist_3_joint]
    position: [1.57, -1.5707, 0, -1.5707, -1.57, 3.14]
