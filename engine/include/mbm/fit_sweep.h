// Which collision pairs a fitted robot adds: link pairs whose primitives touch somewhere in the
// range of the joints between them while the real robot's meshes never do there. fit-primitives
// disables them, as MoveIt's setup assistant disables pairs that never collide.
//
//   auto pairs = pairsOnlyTheFitTouches(real, fitted);   // same links and joints
#pragma once

#include <mbm/robot_model.h>

#include <optional>
#include <string>
#include <vector>

namespace mbm {

struct SweptPair {
  std::string link_a, link_b;
  bool adjacent = false;  // parent and child
  int joints = 0;         // movable joints between them (0, 1 or 2), swept
};

struct SweepOptions {
  int steps_one = 181;  // values over one joint's range (both ends included)
  int steps_two = 61;   // values per joint over two joints' ranges (a grid)
};

/// Link pairs of `fitted` (a fit of `reference`: the same links and joints) whose relative pose
/// depends on at most two joints (those on the tree path between them; a mimic joint counts as
/// its source, which is swept), with collision geometry on both, not disabled, that touch in
/// `fitted` at some grid value of those joints but touch in `reference` at none (others at the
/// default positions). Deterministic; in model link order.
std::vector<SweptPair> pairsOnlyTheFitTouches(const RobotModelPtr& reference, const RobotModelPtr& fitted,
                                              const SweepOptions& options = {});

/// Whether links a and b of `model` touch at some grid value of the joints between them (as
/// pairsOnlyTheFitTouches sweeps them); nullopt when more than two joints are between them.
/// Throws InputError for unknown link names.
std::optional<bool> touchesOverJointsBetween(const RobotModelPtr& model, const std::string& link_a,
                                             const std::string& link_b, const SweepOptions& options = {});

}  // namespace mbm
