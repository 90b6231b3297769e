// Continuous-time certification of joint-space paths by conservative advancement.
//
// A discrete motion check (states every fraction × extent) can miss a link passing through an
// obstacle between two checked states. The certificate closes that gap: along a straight
// joint-space segment a -> b, no point of link L moves farther per unit of the segment's
// parameter than M_L = sum over the joints j above L of |b_j - a_j| · R_Lj, where R_Lj bounds
// the distance of L's geometry from joint j's axis (the chain's joint offsets from j down to L
// plus L's bounding sphere; 1 for prismatic joints). From a state at parameter t with
// clearance d_L to the world (and d_LK to each link K it is checked against), the robot cannot
// touch anything before t + min(d_L / M_L, d_LK / (M_L + M_K)); the next state is measured
// there, until the segment's end. It decides with the distances of the same collision
// geometry the checker uses (minus CollisionOptions::padding).
#pragma once

#include <mbm/collision.h>
#include <mbm/kinematics.h>
#include <mbm/math.h>

#include <cstddef>
#include <limits>
#include <string>
#include <vector>

namespace mbm {

struct CertifyOptions {
  /// A clearance below this (m) at a measured state ends certification: the robot touches,
  /// or steps would shrink without end.
  double contact_clearance = 1e-6;
  /// Distance queries (measured states) allowed for the whole path before giving up.
  std::size_t max_states = 200000;
};

/// The outcome of certifyPath. Not certified is a verdict, not an error: a path through or
/// grazing an obstacle, or one too close to finish within max_states.
struct PathCertificate {
  bool certified = false;
  /// Smallest distance between the robot and the scene (m, minus padding) at the measured
  /// states: the states certification stopped at, which crowd where the robot comes close.
  /// +infinity for a scene with nothing to check against.
  double min_clearance = std::numeric_limits<double>::infinity();
  /// Smallest distance between checked pairs of the robot's own links (m, minus padding) at
  /// the measured states, as far as certification needed to know it (a lower bound on pairs
  /// far apart is reported as it).
  double min_self_clearance = std::numeric_limits<double>::infinity();
  std::size_t states = 0;   // states measured
  std::size_t segment = 0;  // not certified: the segment (from state `segment`) that failed
  double at = 0.0;          // ... and where along it (0..1)
  std::string message;      // not certified: why, naming the bodies
};

/// Certifies that `path` (group values, as PlanningProblem paths; straight segments between
/// them, continuous joints the short way round) is collision-free in continuous time for the
/// robot of `world`. `state` holds the other joints' values and the root pose (scratch:
/// left at an unspecified state of the path). Thread-safe for distinct states and contexts.
PathCertificate certifyPath(const CollisionWorld& world, const GroupModel& group, KinematicState& state,
                            const std::vector<VecX>& path, const CertifyOptions& options = {});

}  // namespace mbm
