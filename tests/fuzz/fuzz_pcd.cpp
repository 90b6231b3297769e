// libFuzzer harness: PCD point clouds (scene_pcdNNNN.pcd, read back for pictures of sensed
// scenes), ascii and binary.
#include "fuzz_targets.h"

MBM_FUZZ_HARNESS(pcd)
