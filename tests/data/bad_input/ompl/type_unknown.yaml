planner_configs:
  RRTConnectkConfigDefault:
    type: geometric::Teleport
