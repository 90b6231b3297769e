// libFuzzer harness: MoveIt PlanningScene YAML (objects, shapes, meshes, OctoMap messages, ACM).
#include "fuzz_targets.h"

MBM_FUZZ_HARNESS(scene)
