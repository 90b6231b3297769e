// libFuzzer harness: problem config YAML (the original's configs/problems/*.yaml, mbm's manifest).
#include "fuzz_targets.h"

MBM_FUZZ_HARNESS(problem_config)
