// libFuzzer harness: path YAML (pathNNNN.yaml, a trajectory).
#include "fuzz_targets.h"

MBM_FUZZ_HARNESS(trajectory)
