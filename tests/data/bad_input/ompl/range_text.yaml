planner_configs:
  RRTConnectkConfigDefault:
    type: geometric::RRTConnect
    range: far
