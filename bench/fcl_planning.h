// Plain OMPL set-ups for a planning problem that differ only in the validity checker: mbm's
// Bullet CollisionContext or the FCL baseline (fcl_checker.h). For bench/planning_bench, which
// compares planning times with the two checkers; see docs/PERFORMANCE.md.
//
//   FclChecker fcl(model, scene);                                   // once per problem
//   PlainSetup s = makePlainSetup(problem, config, 0.005, seed,
//                                 [&](const auto& si) { return fclValidityChecker(si, problem, fcl); });
//   s.ss->solve(10.0);
//   std::size_t checks = s.checker->checks();
//
// The set-up is what MoveIt's OMPL interface builds for a joint-space goal, without mbm's
// PlanningContext: an ompl::base::RealVectorStateSpace with the group's joint limits as bounds
// (groups with continuous joints are not supported: InputError), the longest valid segment
// fraction given, OMPL's DiscreteMotionValidator, a GoalState with the problem's goal
// tolerance, and uniform samplers seeded from (seed, sampler index) the way PlanningContext
// seeds them, so that with the same seed both checkers see the same samples.
#pragma once

#include "fcl_checker.h"

#include <mbm/kinematics.h>
#include <mbm/planning.h>

#include <ompl/base/StateValidityChecker.h>
#include <ompl/geometric/SimpleSetup.h>

#include <cstdint>
#include <functional>
#include <memory>

namespace mbm {

/// A full check of a robot state (forward kinematics included); true when collision-free.
using StateCheckFn = std::function<bool(KinematicState&)>;

/// OMPL validity of a problem's group states: sets the group's joints (the other joints keep
/// the problem's start state), rejects states outside the bounds, then calls the check and
/// counts it. Not thread-safe (one kinematic state): for single-threaded planners.
class CountingValidityChecker : public ompl::base::StateValidityChecker {
 public:
  CountingValidityChecker(const ompl::base::SpaceInformationPtr& si, const PlanningProblem& problem,
                          StateCheckFn check);

  bool isValid(const ompl::base::State* state) const override;
  /// Collision checks made (states within the bounds) since construction.
  std::size_t checks() const { return checks_; }

 private:
  const GroupModel& group_;
  StateCheckFn check_;
  mutable KinematicState state_;
  mutable std::size_t checks_ = 0;
};

/// A checker on mbm's collision engine: a CollisionContext of the problem's world, owned.
std::shared_ptr<CountingValidityChecker> mbmValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                                            const PlanningProblem& problem);
/// A checker on the FCL baseline; `fcl` must be built from the problem's scene and outlive it.
std::shared_ptr<CountingValidityChecker> fclValidityChecker(const ompl::base::SpaceInformationPtr& si,
                                                            const PlanningProblem& problem, FclChecker& fcl);

using CheckerFactory =
    std::function<std::shared_ptr<CountingValidityChecker>(const ompl::base::SpaceInformationPtr&)>;

/// One planning run's OMPL objects (set up: ss->setup() has run).
struct PlainSetup {
  std::unique_ptr<ompl::geometric::SimpleSetup> ss;
  std::shared_ptr<CountingValidityChecker> checker;
};

/// Builds the set-up described above for `problem` (which must have a goal state) with the
/// planner `config` (allocatePlanner: InputError for unknown parameters), motion checking at
/// `segment_fraction` of the space's extent and samplers seeded from `seed`.
PlainSetup makePlainSetup(const PlanningProblem& problem, const PlannerConfig& config, double segment_fraction,
                          std::uint64_t seed, const CheckerFactory& make_checker);

}  // namespace mbm
