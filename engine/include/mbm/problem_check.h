// Validity of a problem's start and goal states, for `mbm check`, tests and the generator.
#pragma once

#include <mbm/collision.h>
#include <mbm/request.h>
#include <mbm/scene.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mbm {

/// Checks a request against the robot before anything is planned or checked: its group_name is
/// one of the robot's groups, it has a goal (joint constraints, or position and orientation
/// constraints), and its goal's joints and constraint links are the robot's. Throws InputError
/// naming `source` (the request's file), the field and what was expected.
void validateRequest(const RobotModel& model, const MotionPlanRequest& request, const std::string& source);

/// Checks that the joints a scene's robot_state names are the robot's. Throws InputError naming
/// `source` (the scene's file) and the field.
void validateSceneState(const RobotModel& model, const PlanningScene& scene, const std::string& source);

/// The robot state a request starts from: the scene's robot state, then the request's start
/// state over it (as MoveIt does). Throws InputError for unknown joints.
void applyStartState(const PlanningScene& scene, const MotionPlanRequest& request,
                     KinematicState& state, const std::string& source = "request");

/// Applies the joint values of the request's first goal (joint constraints) to `state`, which
/// should hold the start state: as in MoveIt, a goal state is the start state with the goal's
/// joint values. Returns false when the goal has no joint constraints (a pose goal: it needs
/// IK). Throws InputError for unknown joints.
bool applyGoalJoints(const MotionPlanRequest& request, KinematicState& state,
                     const std::string& source = "request");

struct StateCheck {
  bool checked = false;  // false: a pose goal that needs IK
  bool valid = false;
  std::vector<Contact> contacts;  // colliding pairs when invalid
};

struct ProblemCheck {
  std::string name;  // e.g. "0003"
  std::filesystem::path scene_file;
  std::filesystem::path request_file;
  StateCheck start;
  StateCheck goal;
};

/// Checks the start and goal of one problem.
ProblemCheck checkProblem(const RobotModelPtr& model, const PlanningScene& scene,
                          const MotionPlanRequest& request, const CollisionOptions& options = {},
                          const std::string& source = "request");

/// A dataset folder's problems: sceneNNNN.yaml files with their requestNNNN.yaml, in
/// number order. With `sensed`, each problem's scene is its scene_sensedNNNN.yaml (the
/// OctoMap of `mbm sense`) instead. Throws InputError when the folder is missing, holds no
/// scene, or a scene lacks its request (or, sensed, its sensed scene).
struct ProblemFiles {
  std::string name;
  std::filesystem::path scene;
  std::filesystem::path request;
};
std::vector<ProblemFiles> listProblems(const std::filesystem::path& dir, bool sensed = false);

/// Timing of full collision checks (forward kinematics included) at random states.
struct RandomCheckStats {
  std::size_t checks = 0;
  std::size_t valid = 0;
  double mean_ns = 0.0;
  double median_ns = 0.0;
  /// Of the one-at-a-time checks: decided by the sphere layer alone (certified free, proved
  /// colliding); the rest took the exact check.
  std::size_t certified = 0, proved = 0;
  /// The same states checked again as one batch (CollisionContext::validStates), per state;
  /// batch_valid must equal valid.
  double batch_mean_ns = 0.0;
  std::size_t batch_valid = 0;
};

/// Checks `n` states drawn uniformly within the group's bounds (the other joints keep the
/// values in `state`), timing each check. Deterministic for a seed.
RandomCheckStats checkRandomStates(const CollisionWorldPtr& world, const GroupModel& group,
                                   KinematicState& state, std::size_t n, std::uint64_t seed);

}  // namespace mbm
