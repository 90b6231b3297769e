// libFuzzer harness: results databases (mbm's results.db and OMPL's PlannerArena databases) as reports read them.
#include "fuzz_targets.h"

MBM_FUZZ_HARNESS(results)
