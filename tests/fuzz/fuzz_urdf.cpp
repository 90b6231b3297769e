// libFuzzer harness: URDF and SRDF loading (the robot model: tree, joints, limits, mimic
// joints, groups, disabled pairs). The input is the URDF, then a NUL byte and the SRDF.
#include "fuzz_targets.h"

MBM_FUZZ_HARNESS(urdf)
