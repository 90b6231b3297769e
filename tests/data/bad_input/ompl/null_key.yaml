planner_configs:
  : {type: geometric::RRTConnect}
