// Internal: the fast path of yes/no collision checks for worlds made of primitives only.
//
// When every robot and world geometry is a sphere, capsule, box or cylinder, a check needs
// neither Bullet nor per-geometry transforms: spheres and capsules are segments with a radius,
// tested exactly against each other (segment-segment distance) and against boxes
// (segment-box distance); boxes against boxes by separating axes. A cylinder lies inside the
// capsule around its axis, its box and that box turned 45 degrees about the axis, and holds a
// shorter capsule and a square prism: those decide most pairs, a boolean GJK on analytic
// support mappings the rest (Bullet only if GJK does not settle). Each self geometry pair
// keeps its last separating axis in the per-thread scratch and tries it first. World geometry
// is culled through a grid of distance lower bounds built once, robot geometry through body
// and geometry bounding spheres, the first culling tests run branch-free into bit masks, and
// self pairs through configuration-space tables of the joints between them (self_table.h). The
// answers are the general path's (exact up to rounding); contacts() and worldDistance() keep
// using the general path. A scene's octomap is checked last: its voxels are boxes, reached
// through the map's distance field and bitmap (voxel_map.h).
#pragma once

#include <mbm/math.h>

#include <cstdint>
#include <memory>
#include <vector>

namespace mbm {
class CollisionWorldImpl;
class KinematicState;
}  // namespace mbm

namespace mbm::detail {

struct Geom;
struct SelfTable;

/// A primitive geometry as the fast path stores it: pose in its frame (link frame for robot
/// geometry, world for world geometry) and size.
struct PrimGeom {
  int kind = 0;  // Geom::Primitive as an int: 0 sphere, 1 capsule, 2 box, 3 cylinder
  Mat3 rot = Mat3::Identity();
  Vec3 pos = Vec3::Zero();
  bool rotated = false;      // rot is not the identity
  Vec3 half = Vec3::Zero();  // half extents of its box (cylinders: r, r, hl; others unused)
  double radius = 0.0;       // sphere, capsule, cylinder
  double half_length = 0.0;  // capsule segment, cylinder
  double bound = 0.0;        // radius of a sphere about pos that holds it
  int link = -1;             // robot geometry: the link it moves with
  const Geom* geom = nullptr;  // the general path's geometry (Bullet fallback)
};

/// Per-thread scratch of the fast path (part of CollisionContext's scratch).
struct PrimitiveScratch {
  std::vector<std::uint64_t> pose_stamp;  // per robot geometry: check number of rot
  std::vector<std::uint64_t> body_stamp;  // per robot body: check number of its geometries' centres
  std::vector<Vec3> centre;  // world centre of each robot geometry
  std::vector<Mat3> rot;     // world rotation of each robot geometry
  std::vector<double> body_xyz;   // world centre of each robot body's bounding sphere: x, y, z arrays
  std::vector<Vec3> axes;  // per geometry pair of the self pairs: the last separating axis
  std::uint64_t now = 0;
  std::uint64_t fallbacks = 0;  // pairs left to Bullet's GJK (tests and profiling)
};

class PrimitivePath {
 public:
  /// The fast path for `w`, or null when some geometry is not a primitive it handles.
  static std::unique_ptr<const PrimitivePath> build(const CollisionWorldImpl& w);

  void initScratch(PrimitiveScratch& s) const;
  /// True when the robot at `state` (forward kinematics done) collides; the general path's
  /// answer for the same world.
  bool inCollision(const KinematicState& state, PrimitiveScratch& s) const;

  /// Whether two posed primitives are closer than `pad` (exact; cylinders may ask Bullet).
  /// Exposed for tests.
  /// `axis`, when given, is the pair's last separating axis in a's frame (tried first and
  /// updated; any non-zero start will do): it changes the work, never the answer.
  static bool pairHit(const PrimGeom& a, const Vec3& ca, const Mat3& Ra, const PrimGeom& b, const Vec3& cb,
                      const Mat3& Rb, double pad, std::uint64_t& fallbacks, Vec3* axis = nullptr);
  /// A PrimGeom for a primitive Geom (kind None: not one).
  static PrimGeom describe(const Geom& g);

  ~PrimitivePath();
  struct Grid;

 private:
  PrimitivePath();
  std::uint64_t worldSurvivors(std::size_t first, std::size_t count, const double* bx, const double* by,
                               const double* bz) const;
  std::uint64_t selfSurvivors(std::size_t first, std::size_t count, const double* bx, const double* by,
                              const double* bz) const;
  struct RobotBodyBound {
    Vec3 centre = Vec3::Zero();  // link frame
    double radius = 0.0;
  };
  const CollisionWorldImpl* w_ = nullptr;
  double pad_ = 0.0;
  std::vector<PrimGeom> robot_;
  std::vector<PrimGeom> world_;
  PrimGeom voxel_;  // a voxel of the scene's octomap (a box at the origin), when it has one
  std::vector<RobotBodyBound> body_bound_;
  std::vector<int> body_link_;  // per robot body: its link
  std::vector<double> body_reach_;  // per robot body: its sphere's radius plus the padding
  std::vector<double> self_reach2_;  // per self pair: squared reach of the two body spheres
  std::vector<int> self_a_, self_b_;  // per self pair: its robot bodies
  std::vector<int> self_offset_;       // per self pair: its first slot in PrimitiveScratch::axes
  std::vector<std::shared_ptr<const SelfTable>> self_table_;  // per self pair, may be null
  int self_geom_pairs_ = 0;
  std::unique_ptr<const Grid> grid_;  // null without world geometry
};

}  // namespace mbm::detail
