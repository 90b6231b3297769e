// libFuzzer harness: MoveIt MotionPlanRequest YAML.
#include "fuzz_targets.h"

MBM_FUZZ_HARNESS(request)
