planner_configs:
  RRTConnectkConfigDefault:
    range: 0.5
