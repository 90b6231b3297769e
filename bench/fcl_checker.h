// A collision checker built the way MoveIt's FCL plugin (collision_detection_fcl) builds one,
// as an independent baseline for mbm's Bullet checker: for benchmarks (bench/collision_bench)
// and for cross-checking results (tests/integration/bullet_vs_fcl_test).
//
//   FclChecker fcl(model, scene);          // once per scene
//   KinematicState state(model);
//   bool ok = fcl.isValid(state);          // forward kinematics + check, stops at the first contact
//
// Geometry: meshes are fcl::BVHModel<OBBRSS> over the same triangles mbm loaded (no convex
// hulls), primitives are FCL primitives, planes are half-spaces. The robot's objects and the
// world's sit in one fcl::DynamicAABBTreeCollisionManager each; every check sets the robot
// objects' transforms, refits the robot tree, collides robot vs world and then the robot with
// itself. Pairs are filtered exactly as mbm filters them (see collision.h): robot-robot pairs
// by the scene's ACM where it names both, else by the SRDF; robot-world pairs only by the ACM;
// attached objects never against their own link or their touch links.
//
// Not thread-safe: it holds the robot's collision objects. Make one per thread.
#pragma once

#include <mbm/kinematics.h>
#include <mbm/robot_model.h>
#include <mbm/scene.h>

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace mbm {

/// A colliding pair as FCL reports it: body names are link names or object ids; depth (m) is
/// the deepest penetration_depth FCL gave for the pair (FCL's estimate: for triangle meshes
/// it is per triangle, not the depth of the solids).
struct FclContact {
  std::string body_a;
  std::string body_b;
  double depth = 0.0;
};

class FclChecker {
 public:
  /// Builds the robot's and the scene's FCL objects. The scene's robot_state places attached
  /// objects given in another frame. Throws InputError for attached objects on unknown links.
  FclChecker(RobotModelPtr model, const PlanningScene& scene);
  ~FclChecker();
  FclChecker(const FclChecker&) = delete;
  FclChecker& operator=(const FclChecker&) = delete;

  /// Runs forward kinematics on `state`, then inCollision(). True when collision-free.
  bool isValid(KinematicState& state);
  /// True when the robot at `state` (forward kinematics already done) collides with the world
  /// or itself. Stops at the first colliding pair, as MoveIt's isStateValid does.
  bool inCollision(const KinematicState& state);
  /// Every colliding body pair at `state` (forward kinematics already done), with the deepest
  /// penetration FCL reports for it (CollisionRequest with enable_contact).
  std::vector<FclContact> contacts(const KinematicState& state);
  /// Minimum distance (m) between two bodies (link names or object ids) at `state` (forward
  /// kinematics already done), over their geometries; 0 or negative when they touch (FCL
  /// gives no penetration depth for meshes here). +infinity when either has no geometry.
  double pairDistance(const KinematicState& state, const std::string& body_a,
                      const std::string& body_b);
  /// Minimum distance (m) from the robot to any world object it is checked against (pairs the
  /// ACM allows are left out); +infinity when there are none.
  double worldDistance(const KinematicState& state);

  /// Number of robot and world FCL collision objects (one per geometry).
  std::size_t robotObjectCount() const;
  std::size_t worldObjectCount() const;
  /// Total triangles of the robot's meshes (BVH models).
  std::size_t robotTriangleCount() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace mbm
