// libFuzzer harness: sensors YAML (look objects, cam points, resolution; its camera file).
#include "fuzz_targets.h"

MBM_FUZZ_HARNESS(sensors)
