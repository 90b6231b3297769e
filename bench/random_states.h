// Random states of a planning group, as the benchmarks and the cross-checks draw them: each
// active joint of the group uniform within its limits (in the group's joint order, one draw
// per joint), every other joint as in `base`.
#pragma once

#include <mbm/kinematics.h>
#include <mbm/rng.h>
#include <mbm/robot_model.h>

#include <cstddef>
#include <vector>

namespace mbm::bench {

/// Draws the next state of `group` from `rng` into `state` (positions only; no kinematics).
inline void drawGroupState(const RobotModel& model, const GroupModel& group, Rng& rng, KinematicState& state) {
  std::vector<double> values(group.active_joints.size());
  for (std::size_t d = 0; d < values.size(); ++d) {
    const JointModel& j = model.joint(group.active_joints[d]);
    values[d] = rng.uniform(j.lower, j.upper);
  }
  state.setGroupPositions(group, values.data());
}

/// `n` states drawn in turn from `rng`, each starting from `base`'s positions.
inline std::vector<VecX> randomGroupStates(const KinematicState& base, const GroupModel& group, Rng& rng,
                                           std::size_t n) {
  KinematicState state = base;
  std::vector<VecX> out;
  out.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    drawGroupState(state.model(), group, rng, state);
    out.push_back(state.positions());
  }
  return out;
}

}  // namespace mbm::bench
