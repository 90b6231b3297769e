// libFuzzer harness: the original's robot description YAML (urdf, srdf, limits, kinematics, default state).
#include "fuzz_targets.h"

MBM_FUZZ_HARNESS(robot_description)
