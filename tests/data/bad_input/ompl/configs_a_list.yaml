planner_configs: [RRTConnect]
