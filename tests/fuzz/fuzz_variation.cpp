// libFuzzer harness: variation YAML (the original's variation_*.yaml).
#include "fuzz_targets.h"

MBM_FUZZ_HARNESS(variation)
