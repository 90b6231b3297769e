goal_queries: 5
