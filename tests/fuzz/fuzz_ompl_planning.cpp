// libFuzzer harness: MoveIt ompl_planning.yaml (planner_configs, groups).
#include "fuzz_targets.h"

MBM_FUZZ_HARNESS(ompl_planning)
