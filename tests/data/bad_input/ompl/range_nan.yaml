planner_configs:
  RRTConnectkConfigDefault:
    type: geometric::RRTConnect
    range: .nan
