#include "fcl_planning.h"

#include <mbm/collision.h>
#include <mbm/error.h>
#include <mbm/rng.h>

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <atomic>
#include <utility>

namespace mbm {

namespace ob = ompl::base;
namespace og = ompl::geometric;

CountingValidityChecker::CountingValidityChecker(const ob::SpaceInformationPtr& si, const PlanningProblem& problem,
                                                 StateCheckFn check)
    : ob::StateValidityChecker(si), group_(problem.group()), check_(std::move(check)), state_(problem.model()) {
  state_.setPositions(problem.startState());
}

bool CountingValidityChecker::isValid(const ob::State* state) const {
  if (!si_->satisfiesBounds(state)) return false;
  state_.setGroupPositions(group_, state->as<ob::RealVectorStateSpace::StateType>()->values);
  ++checks_;
  return check_(state_);
}

std::shared_ptr<CountingValidityChecker> mbmValidityChecker(const ob::SpaceInformationPtr& si,
                                                            const PlanningProblem& problem) {
  // std::function needs a copyable target: share the context.
  auto ctx = std::make_shared<CollisionContext>(problem.world());
  return std::make_shared<CountingValidityChecker>(si, problem,
                                                   [ctx](KinematicState& s) { return ctx->isValid(s); });
}

std::shared_ptr<CountingValidityChecker> fclValidityChecker(const ob::SpaceInformationPtr& si,
                                                            const PlanningProblem& problem, FclChecker& fcl) {
  return std::make_shared<CountingValidityChecker>(si, problem,
                                                   [&fcl](KinematicState& s) { return fcl.isValid(s); });
}

namespace {

// A uniform sampler with its own seed (as PlanningContext's), so that a run's samples depend
// on its seed only, not on how many OMPL RNGs were made before it.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed) : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed == 0 ? 1 : seed);
  }
};

void toState(const VecX& q, ob::State* s) {
  double* x = s->as<ob::RealVectorStateSpace::StateType>()->values;
  for (Eigen::Index i = 0; i < q.size(); ++i) x[i] = q[i];
}

}  // namespace

PlainSetup makePlainSetup(const PlanningProblem& problem, const PlannerConfig& config, double segment_fraction,
                          std::uint64_t seed, const CheckerFactory& make_checker) {
  MBM_ASSERT(problem.hasGoalState());
  const RobotModel& model = *problem.model();
  const GroupModel& group = problem.group();
  const auto dims = static_cast<unsigned>(group.active_joints.size());
  auto space = std::make_shared<ob::RealVectorStateSpace>(dims);
  ob::RealVectorBounds bounds(dims);
  for (unsigned i = 0; i < dims; ++i) {
    const JointModel& j = model.joint(group.active_joints[i]);
    if (j.wraps())
      throw InputError(problem.name(), group.name,
                       "joint " + j.name + " is continuous: the plain set-up has no wrapping joints");
    bounds.setLow(i, j.lower);
    bounds.setHigh(i, j.upper);
  }
  space->setBounds(bounds);
  space->setLongestValidSegmentFraction(segment_fraction);
  auto counter = std::make_shared<std::atomic<std::uint64_t>>(0);
  space->setStateSamplerAllocator([counter, seed](const ob::StateSpace* s) -> ob::StateSamplerPtr {
    return std::make_shared<SeededSampler>(s, static_cast<std::uint32_t>(deriveSeed(seed, (*counter)++)));
  });

  PlainSetup out;
  out.ss = std::make_unique<og::SimpleSetup>(space);
  const ob::SpaceInformationPtr si = out.ss->getSpaceInformation();
  out.checker = make_checker(si);
  out.ss->setStateValidityChecker(out.checker);
  ob::ScopedState<> start(space), goal(space);
  toState(problem.start(), start.get());
  toState(problem.goal(), goal.get());
  out.ss->setStartState(start);
  auto goal_state = std::make_shared<ob::GoalState>(si);
  goal_state->setState(goal);
  goal_state->setThreshold(problem.goalTolerance());
  out.ss->setGoal(goal_state);
  out.ss->setPlanner(allocatePlanner(config, si));
  out.ss->setup();
  return out;
}

}  // namespace mbm
