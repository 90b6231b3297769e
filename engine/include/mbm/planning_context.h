// One planning run's OMPL objects, set up for a problem: the group's state space, validity
// checking on mbm's collision engine (a context per thread), seeded samplers, start, goal
// and planner. `plan()` and the benchmark runner build their runs from it; user code can too.
#pragma once

#include <mbm/planning.h>

#include <ompl/geometric/SimpleSetup.h>

#include <filesystem>
#include <memory>
#include <vector>

namespace ompl::tools {
class ExperienceSetup;
}

namespace mbm {

class GroupValidityChecker;

class PlanningContext {
 public:
  /// Sets everything up (ss.setup() included). Throws InputError for a bad planner config;
  /// the problem must have a goal state (PlanningProblem::hasGoalState()).
  /// A config with an `experience` key (experienceOf) plans through OMPL's Thunder or Lightning,
  /// with the experience database `experience_file` (loaded when it exists; empty: none).
  PlanningContext(const PlanningProblem& problem, const PlannerConfig& config, double segment_fraction,
                  std::uint64_t seed, const std::filesystem::path& experience_file = {});
  ~PlanningContext();

  /// The experience planner (Thunder or Lightning), or nullptr.
  ompl::tools::ExperienceSetup* experience() const { return experience_; }
  /// Paths in the experience database (0 without one).
  std::size_t experiences() const;
  /// After a solve: adds its path to the experience database and writes the database to the
  /// experience file (training). False when there is no experience planner or the write failed.
  bool recordExperience();

  ompl::geometric::SimpleSetup& simpleSetup() { return *ss_; }
  const ompl::base::PlannerPtr& planner() const { return planner_; }
  const ompl::base::SpaceInformationPtr& spaceInformation() const { return ss_->getSpaceInformation(); }
  const PlanningProblem& problem() const { return problem_; }

  bool startValid() const;
  bool goalValid() const;
  /// Collision checks made through this context so far (all threads).
  std::size_t collisionChecks() const;
  /// A path's states as group values.
  std::vector<VecX> states(const ompl::geometric::PathGeometric& path) const;

 private:
  const PlanningProblem& problem_;
  std::unique_ptr<ompl::geometric::SimpleSetup> ss_;
  std::shared_ptr<GroupValidityChecker> checker_;
  ompl::base::PlannerPtr planner_;
  std::unique_ptr<ompl::base::ScopedState<>> start_, goal_;
  ompl::tools::ExperienceSetup* experience_ = nullptr;  // ss_ when it is one
};

/// Sets OMPL's console output to errors only and its global seed, once per process (the
/// first call wins). Planning entry points call it.
void initOmpl(std::uint64_t seed);

}  // namespace mbm
