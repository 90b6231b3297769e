// libFuzzer harness: queries YAML (start_queries, goal_queries).
#include "fuzz_targets.h"

MBM_FUZZ_HARNESS(queries)
