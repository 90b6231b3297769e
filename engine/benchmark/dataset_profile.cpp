// mbm profile: the geometry of each problem of a dataset (dataset_profile.h).
#include <mbm/collision.h>
#include <mbm/dataset_profile.h>
#include <mbm/kinematics.h>
#include <mbm/planning.h>

#include <cmath>
#include <limits>

namespace mbm {

DatasetProfile profileProblems(const std::string& dataset, const std::vector<BenchmarkProblem>& problems,
                               double segment_fraction) {
  DatasetProfile profile;
  profile.dataset = dataset;
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  for (const BenchmarkProblem& bp : problems) {
    const PlanningProblem& p = *bp.problem;
    ProblemProfile row;
    row.name = bp.name;
    row.has_goal = p.hasGoalState();
    CollisionContext ctx(p.world());
    KinematicState state(p.model());
    state.setPositions(p.startState());
    auto clearance = [&](const VecX& q) {
      state.setGroupPositions(p.group(), q.data());
      forwardKinematics(*p.model(), state);
      return ctx.worldDistance(state);
    };
    row.start_clearance = clearance(p.start());
    row.median_time = kNaN;
    if (row.has_goal) {
      row.goal_clearance = clearance(p.goal());
      // The group's state space distance: Euclidean over its joints, a continuous joint's
      // difference the short way round (as planning's state space measures it).
      double d2 = 0.0;
      for (std::size_t k = 0; k < p.group().active_joints.size(); ++k) {
        const Eigen::Index i = static_cast<Eigen::Index>(k);
        double d = p.goal()[i] - p.start()[i];
        if (p.model()->joints()[static_cast<std::size_t>(p.group().active_joints[k])].wraps()) d = std::remainder(d, 2.0 * M_PI);
        d2 += d * d;
      }
      row.joint_distance = std::sqrt(d2);
      for (std::size_t k = 0; k < p.group().active_joints.size(); ++k) {
        const double v = p.goal()[static_cast<Eigen::Index>(k)];
        const bool wraps = p.model()->joints()[static_cast<std::size_t>(p.group().active_joints[k])].wraps();
        row.goal_joints.push_back(wraps ? std::remainder(v, 2.0 * M_PI) : v);
      }
      row.straight_valid = pathValid(p, {p.start(), p.goal()}, segment_fraction);
    } else {
      row.goal_clearance = kNaN;
      row.joint_distance = kNaN;
    }
    if (profile.joint_names.empty())
      for (const int j : p.group().active_joints) {
        const JointModel& jm = p.model()->joints()[static_cast<std::size_t>(j)];
        profile.joint_names.push_back(jm.name);
        profile.joint_units.push_back(jm.type == JointModel::Type::Prismatic ? "m" : "rad");
      }
    profile.problems.push_back(std::move(row));
  }
  return profile;
}

}  // namespace mbm
