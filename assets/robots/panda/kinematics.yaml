# Inverse kinematics settings per planning group (MoveIt's kinematics.yaml layout). mbm
# reads the search resolution and timeout; the solver name is kept for MoveIt users.
panda_arm:
  kinematics_solver: kdl_kinematics_plugin/KDLKinematicsPlugin
  kinematics_solver_search_resolution: 0.005  # rad
  kinematics_solver_timeout: 0.05             # s
