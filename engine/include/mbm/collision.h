// Collision checking: Bullet's narrow phase, and analytic tests for worlds of primitives.
//
//   auto world = CollisionWorld::create(model, scene);   // once per scene; immutable, shared
//   CollisionContext ctx(world);                         // one per thread
//   KinematicState state(model);  state.apply(request.start_state);
//   bool ok = ctx.isValid(state);                        // forward kinematics + check
//
// Shapes are built once per world: primitives become Bullet primitives (a URDF cylinder with
// a sphere of its radius on each end cap becomes one capsule), convex meshes become convex
// hulls, and concave meshes (checked by comparing the hull's volume with the mesh's) stay
// exact triangle meshes under a bounding-volume tree, so a hull never reports a collision the
// real mesh does not have. Robot-robot pairs disabled in the SRDF or allowed by the scene's
// allowed collision matrix are never tested. When every robot and world geometry is a sphere,
// capsule, box or cylinder, yes/no checks skip Bullet: exact segment and box tests, bounds for
// cylinders with GJK between them, a grid of distance bounds around the world (same answers).
// A scene's octomap (world.octomap) is a world body named "<octomap>": its occupied leaves are
// boxes of their size, found through a bitmap of the occupied cells under a distance field
// (voxel_map.h), on both paths; only voxels that a geometry's bounds meet are ever tested.
#pragma once

#include <mbm/kinematics.h>
#include <mbm/robot_model.h>
#include <mbm/scene.h>
#include <mbm/sphere_model.h>

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace mbm {

/// The name of a scene's octomap (world.octomap) as a collision body: in contacts and in the
/// scene's allowed collision matrix, as MoveIt names it.
inline constexpr const char* kOctomapBody = "<octomap>";

/// The default of CollisionOptions::sphere_layer in options made after the call: on, unless the
/// command line said `--no-spheres` (the answers are the same; only the time differs).
void setSphereLayerDefault(bool on);
bool sphereLayerDefault();

struct CollisionOptions {
  /// Extra clearance (m): two bodies closer than this count as colliding. 0 = touching.
  double padding = 0.0;
  bool check_self = true;   // robot vs robot (and attached objects)
  bool check_world = true;  // robot vs world objects
  /// Yes/no checks (isValid, inCollision) of worlds whose geometry is all spheres, capsules,
  /// boxes and cylinders take a fast path of analytic tests with the same answers (up to
  /// rounding). Off: always the general Bullet path (for cross-checks and timing).
  bool primitive_fast_path = true;
  /// Rows of states (firstCollision: the states of a motion) first test spheres that enclose the robot's links
  /// (sphere_model.h) against the world's obstacles (each seen through a sphere, capsule, box,
  /// cylinder or half-space that holds it; the octomap through its distance field) and against
  /// each other for the checked pairs, several states at once with SIMD. Only states they do
  /// not certify free take the exact check, so the answers are the exact checker's. Off: the
  /// exact check for every state (`--no-spheres`).
  bool sphere_layer = sphereLayerDefault();
  /// The sphere layer also where every geometry takes the primitive fast path (the built-in
  /// robots): batches and motions through the layer are faster than that path alone (single
  /// states: a context keeps whichever of the two is faster, as for mesh robots). Off: that
  /// path alone.
  bool sphere_layer_on_fast_path = true;
  /// The links' spheres; null: sphereModelFor(model) (beside the robot, cached, or fitted).
  SphereModelPtr spheres;
};

/// A colliding pair: bodies are link names or object ids. depth is minus the signed distance
/// (m): > 0 is a penetration depth; with padding, a pair closer than the padding but apart has
/// a depth in [-padding, 0]. For two concave meshes it is an estimate, possibly below the true
/// penetration depth of the solids.
struct Contact {
  std::string body_a;
  std::string body_b;
  double depth = 0.0;
  Vec3 point = Vec3::Zero();  // world frame, on body_b's surface
};

/// The world pose of a frame a scene names (an object's frame_id): the world (empty, "world" or
/// the virtual joint's parent frame), a robot link at `state` (forward kinematics done), or a
/// fixed frame transform; any other name is the world (the original's configs say base_link).
/// As the collision world places objects, so the renderer does.
Pose sceneFramePose(const std::string& frame, const RobotModel& model, const KinematicState& state,
                    const PlanningScene& scene);

/// Where a ray first meets a body (castRay).
struct RayHit {
  std::string body;           // a link name or object id
  bool robot = false;         // a robot link or an attached object (false: a world object)
  double distance = 0.0;      // from the ray's origin (m)
  Vec3 point = Vec3::Zero();  // world frame
};

class CollisionWorld;

/// The first body of `world` that the ray from `origin` along `direction` meets within
/// `max_distance`: robot links at `state` (forward kinematics done), attached objects, world
/// objects, each with its collision shapes as checked (hulls, exact meshes, planes). For
/// picking in the editor: the engine's own geometry, not a second scene. Thread-safe.
std::optional<RayHit> castRay(const CollisionWorld& world, const KinematicState& state, const Vec3& origin,
                              const Vec3& direction, double max_distance = 1e3);

class CollisionWorldImpl;
namespace detail {
struct PairFilter;
}

/// The robot's and the scene's collision shapes and the pairs to test. Immutable once
/// created; share it between threads, each with its own CollisionContext.
class CollisionWorld {
 public:
  /// Throws InputError when the scene names links the robot lacks (attached objects).
  static std::shared_ptr<const CollisionWorld> create(RobotModelPtr model,
                                                      const PlanningScene& scene,
                                                      const CollisionOptions& options = {});
  ~CollisionWorld();

  const RobotModel& model() const;
  const RobotModelPtr& modelPtr() const;
  const CollisionOptions& options() const;
  /// Number of robot-robot and robot-world geometry pairs that are tested per check.
  std::size_t selfPairCount() const;
  std::size_t worldPairCount() const;
  /// How each robot link's meshes were turned into shapes, e.g. "panda_link1: hull(128)".
  std::vector<std::string> describeShapes() const;
  /// Whether yes/no checks take the primitive fast path (CollisionOptions::primitive_fast_path
  /// on and every geometry a sphere, capsule, box or cylinder).
  bool usesPrimitivePath() const;
  /// Occupied voxels (cells of the octomap's resolution) of the scene's octomap; 0 without one.
  std::size_t octomapVoxels() const;
  /// Whether yes/no checks go through the sphere layer (CollisionOptions::sphere_layer), with
  /// how many spheres, and its SIMD kernel ("avx2", "sse2" or "scalar"; $MBM_SIMD forces one).
  bool usesSphereLayer() const;
  std::size_t sphereCount() const;
  std::string sphereKernel() const;
  /// States firstCollision() takes per SIMD batch (1 without the sphere layer).
  int batchLanes() const;

  const CollisionWorldImpl& impl() const { return *impl_; }

 private:
  CollisionWorld() = default;
  std::unique_ptr<CollisionWorldImpl> impl_;
};

using CollisionWorldPtr = std::shared_ptr<const CollisionWorld>;

/// Per-thread checking state (scratch space for poses and bounds). Not thread-safe itself;
/// make one per thread. Checks perform no heap allocation (contacts() appends to its vector).
class CollisionContext {
 public:
  explicit CollisionContext(CollisionWorldPtr world);
  ~CollisionContext();
  CollisionContext(CollisionContext&&) noexcept;

  /// Runs forward kinematics on `state`, then inCollision(). True when collision-free.
  bool isValid(KinematicState& state);
  /// True when the robot at `state` (forward kinematics already done) collides.
  bool inCollision(const KinematicState& state);
  /// Checks `count` states in the order given, each a row of the model's positions (`stride`
  /// doubles apart) at `state`'s root pose, and returns the index of the first that collides,
  /// or `count` when none does: the verdicts of isValid() one state at a time, computed with the
  /// sphere layer several states at a time. `state` is scratch (left at an unspecified state of
  /// the rows, forward kinematics done). Counts a check per state decided.
  std::size_t firstCollision(KinematicState& state, const double* rows, std::size_t count, std::size_t stride);
  /// Whether some row collides (firstCollision's verdict, the rows taken in any order: a
  /// collision the sphere layer proves ends the check before the exact checks of earlier rows).
  bool anyCollision(KinematicState& state, const double* rows, std::size_t count, std::size_t stride);
  /// Checks `count` independent states (rows as for firstCollision) and sets valid[i] to 1 when
  /// row i is collision-free, else 0: isValid()'s verdicts, the sphere layer taking several
  /// states at a time. Returns how many are valid. Counts a check per state.
  std::size_t validStates(KinematicState& state, const double* rows, std::size_t count, std::size_t stride,
                          std::uint8_t* valid);
  /// Every colliding pair at `state` (forward kinematics already done), deepest contact per
  /// pair of bodies. Returns the number of pairs found.
  std::size_t contacts(const KinematicState& state, std::vector<Contact>& out);
  /// Signed distance between the robot and the world (m; negative when penetrating), over all
  /// world pairs; +infinity when there are none.
  double worldDistance(const KinematicState& state);

  /// Number of checks (inCollision/isValid/contacts calls) made with this context.
  std::size_t checkCount() const { return checks_; }
  /// Of those, the ones the sphere layer certified free without the exact check.
  std::size_t certifiedCount() const { return certified_; }
  /// Of those, the ones found colliding by spheres inside the links' geometry, without the exact
  /// check (never a free state).
  std::size_t provedCount() const { return proved_; }
  const CollisionWorld& world() const { return *world_; }

  struct Scratch;  // opaque per-context buffers

 private:
  /// The exact check, of the pairs `filter` names only (null: all); the primitive fast path
  /// takes them all.
  bool exactCheck(const KinematicState& state, const detail::PairFilter* filter);
  /// How checkRows takes its rows: First (firstCollision) and All (validStates) give
  /// verdict(i, collides) per row in order; Any (anyCollision) reports a row the spheres prove
  /// colliding before earlier rows' exact checks.
  enum class RowOrder { First, Any, All };
  /// verdict(i, collides) per row, stopping when it returns true (then returns i); returns count
  /// otherwise.
  template <class Verdict>
  std::size_t checkRows(KinematicState& state, const double* rows, std::size_t count, std::size_t stride,
                        RowOrder order, Verdict&& verdict);
  CollisionWorldPtr world_;
  std::unique_ptr<Scratch> scratch_;
  std::size_t checks_ = 0;
  std::size_t certified_ = 0;
  std::size_t proved_ = 0;
  // isValid of a mesh robot: the layer or the exact check, whichever its first states found
  // faster (calibrating until then).
  enum class Single { Calibrating, Layer, Exact };
  Single single_ = Single::Calibrating;
  std::size_t single_tries_ = 0;
  double single_layer_ns_ = 0.0, single_exact_ns_ = 0.0;
  bool singleExact(KinematicState& state);
  bool singleLayer(KinematicState& state);
  /// Lane j of the last sphere-layer batch, which the spheres neither certified nor proved
  /// colliding (its poses in `state`): the exact check of the pairs the spheres reach (a free
  /// state becomes the layer's reference).
  bool openLaneExact(const KinematicState& state, int j);
};

}  // namespace mbm
