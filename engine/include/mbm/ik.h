// Numeric inverse kinematics: damped least squares (Levenberg-Marquardt style) with joint
// limits, random restarts, position/orientation tolerances, several tips at once (both arms
// of a Baxter, the fingertips of a hand), and collision awareness.
//
//   IkTarget t;  t.link = model.requireLink("panda_link8");  t.pose = goal;
//   IkResult r = solveIk(model, model.group("panda_arm"), state, {t}, &ctx, rng);
//   if (r.solved()) state holds the solution (group values in r.q)
#pragma once

#include <mbm/collision.h>
#include <mbm/kinematics.h>
#include <mbm/rng.h>

#include <optional>
#include <string>
#include <vector>

namespace mbm {

/// Where one link should be: the point `offset` (link frame) of `link` at pose `pose` (world).
struct IkTarget {
  int link = -1;
  Pose offset = Pose::Identity();  // tip frame in the link frame (e.g. an end-effector offset)
  Pose pose = Pose::Identity();    // desired tip frame in the world
  /// Per-axis position tolerance (m): |error_i| <= tol_i along the axes of `position_axes`.
  Vec3 position_tolerance = Vec3::Constant(1e-4);
  /// Axes of the position tolerance box in the world (a MoveIt box region's orientation, or
  /// the world axes for the original generator's queries); unset: the target frame's axes.
  std::optional<Mat3> position_axes;
  /// Orientation tolerance (rad) on each axis of the rotation error (as rotation-vector
  /// components in the target frame); a negative value frees that axis.
  Vec3 orientation_tolerance = Vec3::Constant(1e-3);
  bool position_only = false;  // ignore orientation entirely
};

struct IkOptions {
  double timeout = 0.05;       // seconds for all attempts together
  int max_attempts = 200;      // restarts from random states (the first starts from `state`)
  int max_iterations = 60;     // per attempt
  double damping = 1e-2;       // lambda of the damped least squares step
  double max_step = 0.3;       // rad (or m) per joint and iteration
  bool check_collisions = true;  // reject colliding solutions (needs a context)
  /// When no attempt meets every tolerance: accept the collision-free end state of an attempt
  /// whose every tip lies within this distance beyond its tolerances (metres of position
  /// error plus radians of orientation error), the best such one (status Approximate). 0: off.
  /// The original MotionBenchMaker accepts such solutions (0.05) for several tips at once,
  /// whose full poses often cannot all be met (a hand's five fingertips).
  double approximate_distance = 0.0;
  /// Accept the first attempt that ends collision-free within approximate_distance, as the
  /// original's IK does (KDL returns its first collision-free result, robowflex validates it
  /// against valid_distance), instead of searching every attempt for an exact solution first.
  bool first_acceptable = false;
  /// Each attempt aims at a pose sampled inside the tolerances instead of at the region: the
  /// position uniformly in the tolerance box, the orientation turned by x-y-z Euler angles each
  /// uniform within its tolerance, as the original's robowflex IKQuery samples its regions
  /// (Geometry::sample, TF::sampleOrientation) and then asks KDL for that exact pose. An
  /// attempt that reaches its sampled pose is then judged against the tolerances (met:
  /// solved; else an approximation, see approximate_distance). Free axes stay free.
  bool sample_targets = false;
  /// Judge each attempt's end state as the original's robowflex validates an IK result
  /// (IKQuery::validate with valid_distance = approximate_distance): accepted when it is
  /// collision-free and its distance to the query is at most approximate_distance, the
  /// distance being MoveIt's KinematicConstraintSet::decide sum over the n tips of
  /// (1/n) * |tip position - centre of its region| + (1/2n) * (sum of the absolute x-y-z Euler
  /// angles of its rotation from the target). A state within the tolerances but farther than
  /// that (a large region's corner) is rejected; one outside them but near the centre (an
  /// attempt that did not converge) is accepted as an approximation.
  bool original_validation = false;
  /// The distance original_validation accepts a state within its tolerances at.
  double valid_distance = 0.05;
  /// Steps as MoveIt's KDL plugin takes them (the original's IK, CartToJnt): a full
  /// pseudo-inverse step while the error shrinks, back to the last good state with a smaller
  /// step when it grows, a joint stopped at a limit weighing 0.01 in the next step, a wiggle
  /// when the search stalls. Converges from far more random starts than the damped steps (the
  /// original's goals lie within their tolerances); damping and max_step are then unused.
  bool kdl_steps = false;
  /// Attempts after the first start where the attempt before ended, when that end state is
  /// collision-free; else from a random state. The original's: KDL hands back its last
  /// iterate when it has not converged and that state is collision-free (MoveIt's
  /// return_approximate_solution), robowflex rejects it (farther than valid_distance) but
  /// leaves it in the scratch state the next attempt starts from; only a colliding result makes
  /// KDL restart from a random state. Off: every later attempt from a random state.
  bool continue_stalled = false;
};

/// The original's validation distance of the tips at `state` to `targets`
/// (IkOptions::original_validation).
double originalQueryDistance(const KinematicState& state, const std::vector<IkTarget>& targets);

enum class IkStatus {
  Solved,        // within tolerance and, when checked, collision-free
  OnlyColliding, // solutions within tolerance were found, but every one collides
  NoSolution,    // no solution within tolerance in the budget
  Approximate,   // none within tolerance; one within IkOptions::approximate_distance of it
};
std::string to_string(IkStatus status);

struct IkResult {
  IkStatus status = IkStatus::NoSolution;
  VecX q;                  // group values of the solution (when solved)
  int attempts = 0;
  int iterations = 0;
  double seconds = 0.0;
  double position_error = 0.0;     // m beyond tolerance, largest over tips, of the best attempt
  double orientation_error = 0.0;  // rad beyond tolerance, largest over tips, of the best attempt
  bool solved() const { return status == IkStatus::Solved; }
  /// Solved, or Approximate (q holds the state then too).
  bool usable() const { return status == IkStatus::Solved || status == IkStatus::Approximate; }
};

/// Solves for the group's joints so that every target is met. `state` gives the first
/// attempt's start and the values of the joints outside the group; on success it holds the
/// solution (forward kinematics done). Restarts draw from `rng`. With `collision` null, or
/// options.check_collisions false, collisions are not checked. Never throws for unreachable
/// targets (that is a status).
IkResult solveIk(const RobotModel& model, const GroupModel& group, KinematicState& state,
                 const std::vector<IkTarget>& targets, CollisionContext* collision, Rng& rng,
                 const IkOptions& options = {});

/// The tip frame of a target at the state's current link poses (forward kinematics done).
Pose tipPose(const KinematicState& state, const IkTarget& target);

/// Whether a tip pose meets a target within its tolerances.
bool withinTolerance(const Pose& tip, const IkTarget& target);

}  // namespace mbm
