// A collision checker built the way MoveIt's FCL plugin (collision_detection_fcl) builds one,
// as an independent baseline for mbm's Bullet checker: for benchmarks (bench/collision_bench,
// bench/sensed_collision_bench) and for cross-checking results (tests/integration/
// bullet_vs_fcl_test, octomap_vs_fcl_test).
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
// A scene's octomap (world.octomap) is one more world object, as MoveIt's FCL plugin adds it:
// an fcl::OcTreed over the same octomap::OcTree (FCL descends the tree itself and tests each
// occupied leaf as a box of its size), placed at the frame's pose times the map's origin,
// body name "<octomap>" (kOctomapBody), filtered by the scene's ACM like any world object.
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

/// What a check tests (as CollisionOptions::check_self / check_world).
struct FclOptions {
  bool check_self = true;   // robot vs robot (and attached objects)
  bool check_world = true;  // robot vs world objects (and the octomap)
  /// Distances (pairDistance, worldDistance) with FCL's own GJK (GST_INDEP) instead of
  /// libccd, MoveIt's default. FCL 0.7's libccd distances between primitives (a voxel box and
  /// a cylinder, say) were off by up to 0.4 mm at 0.2 m in tests/integration/octomap_vs_fcl_test;
  /// GST_INDEP's were within a few micrometres of mbm's exact segment-box tests.
  bool indep_distance = false;
};

class FclChecker {
 public:
  /// Builds the robot's and the scene's FCL objects. The scene's robot_state places attached
  /// objects given in another frame. Throws InputError for attached objects on unknown links.
  FclChecker(RobotModelPtr model, const PlanningScene& scene, const FclOptions& options = {});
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

  /// Number of robot and world FCL collision objects (one per geometry; the octomap is one).
  std::size_t robotObjectCount() const;
  std::size_t worldObjectCount() const;
  /// Total triangles of the robot's meshes (BVH models).
  std::size_t robotTriangleCount() const;
  /// Whether the scene's octomap is one of the world objects (a scene with a non-empty one).
  bool hasOctomap() const;

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

}  // namespace mbm
