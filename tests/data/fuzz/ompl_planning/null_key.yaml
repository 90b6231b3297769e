# Planner configurations for mbm's built-in Panda in MoveIt's ompl_planning.yaml format
# (`mbm benchmark --config`, and the verification planner of `mbm generate`). Unlisted
# parameters keep OMPL's defaults.
planner_configs:
: RRTConnectkConfigDefault:
    type: geometric::RRTConnect
    range: 0.0  # 0: set by OMPL from the state space's extent
  RRTkConfigDefault:
    type: geometric::RRT
    range: 0.0
    goal_bias: 0.05
  BiESTkConfigDefault:
    type: geometric::BiEST
    range: 0.0
  BKPIECEkConfigDefault:
    type: geometric::BKPIECE
    range: 0.0
    border_fraction: 0.9
    failed_expansion_score_factor: 0.5
    min_valid_path_fraction: 0.5
  KPIECEkConfigDefault:
    type: geometric::KPIECE
    range: 0.0
    goal_bias: 0.05
    border_fraction: 0.9
  PRMkConfigDefault:
    type: geometric::PRM
    max_nearest_neighbors: 10
  RRTstarkConfigDefault:
    type: geometric::RRTstar
    range: 0.0
    goal_bias: 0.05
panda_arm:
  default_planner_config: RRTConnectkConfigDefault
  planner_configs:
    - RRTConnectkConfigDefault
    - RRTkConfigDefault
    - BiESTkConfigDefault
    - BKPIECEkConfgDefault
    - KPIECEkConfigDefault
    - PRMkConfigDefault
    - RRTstarkConfigDefault
  longest_valid_segment_fraction: 0.005
