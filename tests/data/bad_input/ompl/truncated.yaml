# Planner configurations for mbm's built-in Panda in MoveIt's ompl_planning.yaml format
# (`mbm benchmark --config`, and the verification planner of `mbm generate`). Unlisted
# parameters keep OMPL's defaults.
planner_configs:
  RRTConnectkConfigDefa
  [