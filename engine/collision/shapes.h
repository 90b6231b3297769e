// Internal: Bullet shapes built from mbm shapes, and the narrow-phase pair tests.
#pragma once

#include "mesh_bvh.h"

#include <mbm/geometry.h>
#include <mbm/math.h>

#include <btBulletCollisionCommon.h>

#include <memory>
#include <string>
#include <vector>

namespace mbm::detail {

/// One collision geometry: a convex Bullet shape, an exact triangle mesh, or a plane.
struct Geom {
  enum class Kind { Convex, Concave, Plane };
  Kind kind = Kind::Convex;
  /// Convex: the Bullet shape. Null for Concave (the tree `bvh` stands for it) and Plane.
  std::unique_ptr<btCollisionShape> shape;
  // Concave meshes: the mesh, its triangles (3 vertex indices each) and vertices (x, y, z
  // each), and the triangle tree every pair test with the mesh descends.
  std::shared_ptr<const Mesh> mesh;
  std::vector<int> indices;
  std::vector<btScalar> vertices;
  std::shared_ptr<const MeshBvh> bvh;
  /// A closed concave mesh has an inside: a shape wholly within it collides too, which
  /// triangle tests alone cannot see.
  bool closed = false;
  // Plane: n . x + d = 0 in the geometry frame (unit n).
  Vec3 plane_normal = Vec3::UnitZ();
  double plane_d = 0.0;
  /// Pose of the geometry in its body's frame (link frame, or world for world objects).
  Pose local = Pose::Identity();
  /// Bounds of the shape in its own frame: centre and half extents.
  Vec3 aabb_center = Vec3::Zero();
  Vec3 aabb_half = Vec3::Zero();
  std::string description;  // "box", "hull(42)", "mesh(1200 triangles)", ...
  /// What the primitive fast path (primitive_path.h) needs: the shape's kind and size in its
  /// own frame. Capsules and cylinders run along z; None for hulls, meshes, cones and planes.
  enum class Primitive { Sphere, Capsule, Box, Cylinder, None };
  Primitive primitive = Primitive::None;
  double radius = 0.0;       // sphere, capsule, cylinder
  double half_length = 0.0;  // capsule (of its segment), cylinder
  Vec3 half = Vec3::Zero();  // box: half extents
};

/// Builds a Geom from a shape. Meshes are convex hulls when the mesh is convex (closed and
/// its hull's volume within 1 % of its own), otherwise exact triangle meshes.
std::unique_ptr<Geom> makeGeom(const Shape& shape, const Pose& local);
/// A capsule of radius r whose segment of length `length` runs along the local z axis.
std::unique_ptr<Geom> makeCapsule(double radius, double length, const Pose& local);
/// The vertices of a convex mesh geometry's hull (in the geometry's frame); empty for other
/// geometry.
std::vector<Vec3> hullVertices(const Geom& g);

/// The convex hull of a concave mesh geometry (same pose), which holds it: for conservative
/// tests ("the hulls are apart, so are the meshes"). Null when `concave` is not a mesh.
std::unique_ptr<Geom> makeHullOf(const Geom& concave);

btTransform toBt(const Pose& p);
inline btVector3 toBt(const Vec3& v) { return btVector3(v.x(), v.y(), v.z()); }
inline Vec3 fromBt(const btVector3& v) { return Vec3(v.x(), v.y(), v.z()); }

/// Result of a pair test.
struct PairResult {
  bool hit = false;        // closer than the threshold
  double distance = 0.0;   // signed distance when hit (negative = penetration)
  Vec3 point = Vec3::Zero();  // world point on b
};

/// Tests two geometries at world transforms ta, tb. `threshold` (m): report a hit when the
/// signed distance is below it. With `deepest` false the answer is only yes or no: the test
/// stops at the first hit and computes no penetration depth. With true it returns the
/// deepest contact and its depth. Performs no heap allocation.
///
/// Concave meshes go through their MeshBvh: mesh vs mesh by the exact triangle-triangle test
/// (triangle distance below a positive threshold), convex vs mesh by the convex's oriented
/// bounds, then an exact test per triangle (box: separating axes, sphere: nearest point,
/// others: GJK). Depths (`deepest`) are per triangle, Bullet's GJK/EPA between the convex (or
/// the other mesh's triangle) and the deepest triangle: for two meshes an estimate that can
/// be well below the true penetration depth of the volumes (two crossing triangles are
/// separated by a short move), but never a miss where the boolean test finds a hit.
PairResult testPair(const Geom& a, const btTransform& ta, const Geom& b, const btTransform& tb,
                    double threshold, bool deepest);

/// For two convex geometries apart: their distance and the unit direction (world) from a to b
/// of their closest points. False when either is not convex, or they touch.
bool closestDirection(const Geom& a, const btTransform& ta, const Geom& b, const btTransform& tb, Vec3& direction,
                      double& distance);

/// Whether two convex geometries are farther apart than `threshold` along `direction` (world,
/// any length): every point of a lies below every point of b by more than that (a separating
/// axis, exact up to rounding, which the 1e-9 m slack covers). Margins of Bullet's shapes count.
bool apartAlong(const Geom& a, const btTransform& ta, const Geom& b, const btTransform& tb, const Vec3& direction,
                double threshold);

/// Signed distance between two geometries (m), searched up to `max_distance`; returns
/// max_distance when farther.
double pairDistance(const Geom& a, const btTransform& ta, const Geom& b, const btTransform& tb,
                    double max_distance);

}  // namespace mbm::detail
