# mbm's built-in Franka Emika Panda, in the robot description format of the original
# MotionBenchMaker (configs/robots/*.yaml). The kinematics match the Panda of
# robowflex_resources; the collision geometry is a few primitives per link (capsules,
# boxes, cylinders) fitted around the real collision meshes, so no mesh file is needed.
srdf: package://mbm/assets/robots/panda/panda.srdf
kinematics: package://mbm/assets/robots/panda/kinematics.yaml
limits: package://mbm/assets/robots/panda/joint_limits.yaml
# Default state: the arm in 'ready', the fingers at 0.065 as in the original's Panda
# problems (above the URDF's 0.04 limit; kept for joints outside the planning group).
robot_state:
  joint_state:
    name: [panda_finger_joint1, panda_finger_joint2, panda_joint1, panda_joint2, panda_joint3, panda_joint4, panda_joint5, panda_joint6, panda_joint7]
    position: [0.065, 0.065, 0, -0.785, 0, -2.356, 0, 1.571, 0.785]
