// Internal: what a CollisionWorld holds (bodies, geometries, the pairs to test), shared by the
// general pair walk (collision_world.cpp) and the primitive fast path (primitive_path.h).
#pragma once

#include "primitive_path.h"
#include "shapes.h"
#include "sphere_layer.h"
#include "voxel_map.h"

#include <mbm/collision.h>

#include <memory>
#include <string>
#include <vector>

namespace mbm {

/// A body: a robot link, an attached object (moves with a link) or a world object.
struct Body {
  std::string name;
  int link = -1;  // robot link it moves with; -1 for world objects
  bool attached = false;
  std::vector<std::string> touch_links;  // attached objects only
};

struct GeomRef {
  std::shared_ptr<const detail::Geom> geom;  // robot links': shared by the model's worlds
  int body = -1;
};

/// A robot body (link or attached object) with its geometries [first, last) in robot_geoms
/// and a bounding sphere in its link's frame, tested before any of its geometries.
struct RobotBody {
  int body = -1;
  int link = -1;
  int first = 0, last = 0;
  Vec3 sphere_center = Vec3::Zero();
  double sphere_radius = 0.0;
};

/// A world object with its geometries [first, last) in world_geoms and their union's bounds.
struct WorldBody {
  int body = -1;
  int first = 0, last = 0;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // infinite for planes
};

struct BodyPair {
  int a = -1;  // index into robot_bodies
  int b = -1;  // index into robot_bodies (self pairs) or world_bodies
};

class CollisionWorldImpl {
 public:
  RobotModelPtr model;
  CollisionOptions options;
  std::vector<Body> bodies;
  std::vector<GeomRef> robot_geoms;  // poses relative to their link, grouped by body
  std::vector<GeomRef> world_geoms;  // poses in the world, grouped by body
  std::vector<RobotBody> robot_bodies;
  std::vector<WorldBody> world_bodies;
  std::vector<btTransform> world_transforms;
  std::vector<Vec3> world_lo, world_hi;  // per world geometry (planes: infinite)
  std::vector<detail::Obb> world_obb;    // per world geometry (planes: unused)
  std::vector<BodyPair> self_pairs;
  std::vector<BodyPair> world_pairs;            // grouped by robot body, in order
  std::vector<int> world_pairs_begin;            // per robot body: its first world pair
  Vec3 world_lo_all = Vec3::Zero(), world_hi_all = Vec3::Zero();  // bounds of every world object
  std::size_t self_geom_pairs = 0, world_geom_pairs = 0;
  /// The scene's octomap as MoveIt's world object "<octomap>" (null without one, or when it
  /// has no occupied cell); its body in `bodies`; per robot body whether the pair is tested
  /// (the scene's ACM may allow it); a box of the voxels' size (general path's pair tests).
  std::shared_ptr<const detail::VoxelMap> octomap;
  int octomap_body = -1;
  std::vector<char> octomap_checked;
  std::shared_ptr<const detail::Geom> voxel_geom;
  /// The primitive fast path of yes/no checks; null when some geometry is not a sphere,
  /// capsule, box or cylinder (or the options turn it off).
  std::unique_ptr<const detail::PrimitivePath> primitive_path;
  /// The sphere layer of yes/no checks (sphere_layer.h); null when off or when some robot body
  /// has no spheres.
  SphereModelPtr spheres;
  std::unique_ptr<const detail::SphereLayer> sphere_layer;
};

namespace detail {
/// Distance (m) between robot body `body` (forward kinematics done in `st`) and the world
/// objects it is tested against, searched up to `cap`: returns min(cap, distance), and sets
/// `nearest` (if given) to the nearest object's index in `bodies` when one is within cap.
double bodyObjectsDistance(const CollisionWorldImpl& w, std::size_t body, const KinematicState& st, double cap,
                           int* nearest);
/// Distance (m) between robot body `body` (forward kinematics done in `st`) and the world's
/// octomap, searched up to `best`: returns min(best, distance). Needs w.octomap.
double octomapBodyDistance(const CollisionWorldImpl& w, std::size_t body, const KinematicState& st, double best);
}  // namespace detail

}  // namespace mbm
