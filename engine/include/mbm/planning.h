// Motion planning with OMPL on mbm's collision engine.
//
//   PlanningProblem problem = PlanningProblem::create(model, scene, request);   // immutable
//   PlannerRegistry planners = PlannerRegistry::fromYaml("ompl_planning.yaml");  // optional
//   PlanResult r = plan(problem, planners.resolve("RRTConnect:range=0.5"), options);
#pragma once

#include <mbm/collision.h>
#include <mbm/path_certificate.h>
#include <mbm/request.h>
#include <mbm/rng.h>
#include <mbm/scene.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace ompl::base {
class SpaceInformation;
class Planner;
}  // namespace ompl::base

namespace mbm {

/// A planner configuration: an OMPL geometric planner type and its parameters.
struct PlannerConfig {
  std::string name;  // how results name it: the config name ("RRTConnectkConfigDefault") or spec
  std::string type;  // OMPL planner class without namespace, e.g. "RRTConnect", "BKPIECE1"
  std::map<std::string, std::string> params;  // OMPL parameter name -> value
  std::string source;  // where it was defined (a file, or "command line"), for messages
};
/// A config's experience planner (its `experience` key, as the original's ompl_planning files
/// write it): "thunder" or "lightning" (OMPL's ompl::tools::Thunder / Lightning around the
/// config's planner), "" for none. Throws InputError for another value or an mbm planner.
std::string experienceOf(const PlannerConfig& config);


/// Settings of a planning group in a MoveIt ompl_planning.yaml.
struct GroupPlanningSettings {
  std::vector<std::string> planner_configs;  // names offered for the group
  double longest_valid_segment_fraction = 0.0;  // 0: use the default
  std::string default_planner_config;
};

/// The geometric planners of OMPL 1.5 and the configurations of an ompl_planning.yaml.
/// Planner configs one --planners sweep may expand to.
inline constexpr std::size_t kMaxSweepPoints = 1000;

class PlannerRegistry {
 public:
  /// Every OMPL geometric planner type mbm can run, e.g. {"ABITstar", "AITstar", "BFMT", ...}.
  static const std::vector<std::string>& plannerTypes();
  /// The canonical type for a name: "RRTConnect", "geometric::RRTConnect" and "rrtconnect"
  /// give "RRTConnect"; MoveIt's "BKPIECE" gives "BKPIECE1". Empty when unknown.
  static std::string canonicalType(const std::string& name);

  PlannerRegistry() = default;
  /// Reads `planner_configs:` and the per-group sections of a MoveIt ompl_planning.yaml.
  /// Throws InputError for unknown planner types (listing the known ones) and bad fields.
  static PlannerRegistry fromYaml(const std::filesystem::path& file);

  /// A planner from a spec: a config name from the YAML, a planner type (default params),
  /// or either followed by ":param=value,param=value" (e.g. "RRTConnect:range=0.5").
  /// Throws InputError naming the spec and listing what is known.
  PlannerConfig resolve(const std::string& spec) const;
  /// resolve() with parameter sweeps: a value LO..HI:STEP (e.g. "RRTConnect:range=0.1..2.0:0.1")
  /// stands for LO, LO + STEP, ... up to HI; several swept parameters make a grid (every
  /// combination). One config per point, named by the planner and its parameters
  /// ("RRTConnect[range=0.3]", "RRTConnect[intermediate_states=1,range=0.3]"). A spec without
  /// a sweep gives resolve(spec) alone. Throws InputError naming the spec for a malformed range
  /// (LO > HI, STEP <= 0, not numbers) or more than kMaxSweepPoints points (a grid: in all).
  std::vector<PlannerConfig> resolveSweep(const std::string& spec) const;
  /// A --planners list split into specs: commas separate planners, except inside one planner's
  /// ":param=value,param=value" list (a piece with '=' before any ':', a parameter or a sweep,
  /// continues the previous planner's parameters). Pieces are trimmed of spaces; empty ones
  /// are dropped.
  static std::vector<std::string> splitSpecs(const std::string& list);

  const std::map<std::string, PlannerConfig>& configs() const { return configs_; }
  /// Whether a spec names a config of this registry or an OMPL planner type.
  bool knows(const std::string& spec) const { return configs_.count(spec) || !canonicalType(spec).empty(); }
  /// Settings for a group (defaults when the YAML has none).
  GroupPlanningSettings group(const std::string& name) const;

 private:
  PlannerConfig resolveName(const std::string& spec) const;
  std::map<std::string, PlannerConfig> configs_;
  std::map<std::string, GroupPlanningSettings> groups_;
};

/// Allocates the planner for a config on `si` and sets its parameters. Parameters that the
/// planner does not know throw InputError listing the ones it knows (from a YAML config they
/// are warnings, as in MoveIt, since MoveIt configs carry keys for other OMPL versions).
std::shared_ptr<ompl::base::Planner> allocatePlanner(
    const PlannerConfig& config, const std::shared_ptr<ompl::base::SpaceInformation>& si);

/// An immutable planning problem: robot, collision world, group, start and goal.
class PlanningProblem {
 public:
  /// Builds the collision world for the scene and reads start and goal from the request (the
  /// goal state is the start with the goal's joint values). A pose goal (position and
  /// orientation constraints) becomes a few goal states sampled by collision-aware IK; when
  /// IK finds none, hasGoalState() is false and planning reports NoIkSolution. Throws
  /// InputError for unknown groups, joints or links.
  static std::shared_ptr<const PlanningProblem> create(RobotModelPtr model, const PlanningScene& scene,
                                                       const MotionPlanRequest& request,
                                                       const CollisionOptions& options = {},
                                                       const std::string& name = "");

  const std::string& name() const { return name_; }
  const RobotModelPtr& model() const { return model_; }
  const CollisionWorldPtr& world() const { return world_; }
  const GroupModel& group() const { return *group_; }
  const MotionPlanRequest& request() const { return request_; }
  /// Full state (all variables) at the start; the joints outside the group keep these values.
  const VecX& startState() const { return start_; }
  /// Group values at the start and the goal.
  const VecX& start() const { return start_group_; }
  const VecX& goal() const { return goal_group_; }
  /// Every goal state (one for a joint goal; the IK samples of a pose goal).
  const std::vector<VecX>& goals() const { return goals_; }
  bool hasGoalState() const { return has_goal_; }
  bool isPoseGoal() const { return pose_goal_; }
  /// Goal tolerance on each joint (the largest of the request's joint tolerances, or 1e-6).
  double goalTolerance() const { return goal_tolerance_; }

 private:
  std::string name_;
  RobotModelPtr model_;
  CollisionWorldPtr world_;
  const GroupModel* group_ = nullptr;
  MotionPlanRequest request_;
  VecX start_, start_group_, goal_group_;
  std::vector<VecX> goals_;
  bool has_goal_ = false;
  bool pose_goal_ = false;
  double goal_tolerance_ = 1e-6;
};

using PlanningProblemPtr = std::shared_ptr<const PlanningProblem>;

struct PlanningOptions {
  double timeout = 10.0;  // seconds of planning time
  /// Motion checking resolution as a fraction of the state space's extent (MoveIt: 0.005).
  double segment_fraction = 0.005;
  /// A reported path counts as solved only if it is valid at this finer resolution.
  double validation_fraction = 0.0005;
  bool simplify = true;
  double simplify_timeout = 1.0;  // seconds, at most
  /// Simplify with mbm's shortcutting drawn from the run's seed (shortcutPath) instead of
  /// OMPL's simplifier, whose random choices come from OMPL's process-wide seed generator:
  /// the path then depends on the seed only, whatever else runs (dataset generation).
  bool seeded_simplify = false;
  /// Interpolate the final path to at least this many states (0: leave as is).
  unsigned interpolate_states = 0;
  std::uint64_t seed = 1;
  /// Certify the final path in continuous time (path_certificate.h): a path that is not
  /// certified fails like one that fails re-validation (and is planned again). Off by
  /// default here (seconds per path on robots of concave meshes); generation and benchmarks
  /// turn it on.
  bool certify = false;
  /// When a path fails re-validation, plan again (within the timeout) with the motion
  /// resolution halved, up to this many attempts in all. 1: a single run (benchmarks).
  unsigned max_attempts = 4;
};

enum class PlanStatus {
  Solved,          // exact solution, valid at the validation resolution
  Approximate,     // only an approximate solution
  Timeout,         // no solution in the time allowed
  InvalidStart,    // the start state collides or is outside the bounds
  InvalidGoal,     // the goal state collides or is outside the bounds
  NoIkSolution,    // a pose goal for which IK found no collision-free state
  InvalidPath,     // the planner's path fails re-validation at the finer resolution, or certification
  Crash,           // the planner threw
};
std::string to_string(PlanStatus status);

struct PlanResult {
  PlanStatus status = PlanStatus::Crash;
  std::string message;
  double plan_time = 0.0;      // seconds in the planner
  double simplify_time = 0.0;  // seconds simplifying
  double length = 0.0;         // length of the final path in the state space (rad/m)
  std::size_t collision_checks = 0;
  unsigned attempts = 1;   // planner runs made (see PlanningOptions::max_attempts)
  std::vector<VecX> path;  // group values, start to goal (empty unless solved)
  /// The path's certificate (PlanningOptions::certify): whether it is free in continuous time,
  /// its smallest clearance to the scene (m) at the certificate's states.
  bool certified = false;
  double min_clearance = std::numeric_limits<double>::quiet_NaN();
  bool solved() const { return status == PlanStatus::Solved; }
};

/// Plans one problem with one planner configuration. Never throws for planning outcomes;
/// throws InputError for a bad configuration (unknown planner or parameter).
PlanResult plan(const PlanningProblem& problem, const PlannerConfig& config,
                const PlanningOptions& options);

/// Checks a path (group values) of a problem: every segment, interpolated at
/// `fraction` of the space's extent, must be collision-free and within bounds.
bool pathValid(const PlanningProblem& problem, const std::vector<VecX>& path, double fraction);

/// Certifies a path (group values) of a problem in continuous time by conservative
/// advancement (path_certificate.h): in the problem's scene, the joints outside the group at
/// the start state's values.
PathCertificate certifyPath(const PlanningProblem& problem, const std::vector<VecX>& path,
                            const CertifyOptions& options = {});

/// Shortens a valid path (group values): drops states a straight motion can skip, then
/// `rounds` random shortcuts between points along the path drawn from `rng`, each kept when
/// valid at `fraction` of the space's extent and shorter. Deterministic for an rng state.
std::vector<VecX> shortcutPath(const PlanningProblem& problem, const std::vector<VecX>& path, double fraction,
                               Rng& rng, int rounds = 100);

/// A joint-space path as moveit_msgs/RobotTrajectory YAML (the original's pathNNNN.yaml):
/// joint_trajectory with joint_names and points (positions, time_from_start in seconds).
/// With a finite `min_clearance` (a certified path's, m), also `mbm: {certified: true,
/// min_clearance: ...}`, a key MoveIt's and the original's readers pass over.
std::string trajectoryToYaml(const std::vector<std::string>& joint_names, const std::vector<VecX>& path,
                             double seconds_per_point = 0.0,
                             double min_clearance = std::numeric_limits<double>::quiet_NaN());
void saveTrajectory(const std::vector<std::string>& joint_names, const std::vector<VecX>& path,
                    const std::filesystem::path& file,
                    double min_clearance = std::numeric_limits<double>::quiet_NaN());
/// Reads a trajectory back: joint names and positions. Throws InputError.
std::pair<std::vector<std::string>, std::vector<VecX>> loadTrajectory(const std::filesystem::path& file);

/// Names of a group's active joints, in group order.
std::vector<std::string> groupJointNames(const RobotModel& model, const GroupModel& group);

}  // namespace mbm
