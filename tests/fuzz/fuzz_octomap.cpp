// libFuzzer harness: the OctoMap message of a sensed scene (the tree's stream, as zlib hex or a
// byte list), checked by mbm before octomap's readers see it.
#include "fuzz_targets.h"

MBM_FUZZ_HARNESS(octomap)
