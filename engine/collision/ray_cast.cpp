// Rays against a collision world's shapes (the editor's picking): Bullet's single-object ray
// test for convex shapes, the ray against each triangle for exact meshes, planes analytically.
#include <mbm/collision.h>

#include "world_impl.h"

#include <BulletCollision/CollisionDispatch/btCollisionWorld.h>

#include <cmath>
#include <limits>

namespace mbm {

using detail::Geom;

namespace {

// Distance along the unit ray (o, d) to triangle (a, b, c), or +infinity (Moller-Trumbore).
double rayTriangle(const Vec3& o, const Vec3& d, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 p = d.cross(e2);
  const double det = e1.dot(p);
  if (std::abs(det) < 1e-14) return std::numeric_limits<double>::infinity();
  const double inv = 1.0 / det;
  const Vec3 t = o - a;
  const double u = t.dot(p) * inv;
  if (u < 0 || u > 1) return std::numeric_limits<double>::infinity();
  const Vec3 q = t.cross(e1);
  const double v = d.dot(q) * inv;
  if (v < 0 || u + v > 1) return std::numeric_limits<double>::infinity();
  const double s = e2.dot(q) * inv;
  return s >= 0 ? s : std::numeric_limits<double>::infinity();
}

// Distance along the unit ray to the geometry at world pose `pose`, or +infinity.
double rayGeom(const Geom& g, const Pose& pose, const Vec3& o, const Vec3& d, double max_distance) {
  const double none = std::numeric_limits<double>::infinity();
  switch (g.kind) {
    case Geom::Kind::Plane: {
      const Vec3 n = pose.linear() * g.plane_normal;
      const double offset = g.plane_d - n.dot(pose.translation());  // n . x + offset = 0 in the world
      const double denom = n.dot(d);
      if (std::abs(denom) < 1e-12) return none;
      const double s = -(n.dot(o) + offset) / denom;
      return s >= 0 ? s : none;
    }
    case Geom::Kind::Concave: {
      // In the mesh's frame: one transform of the ray, not of every vertex.
      const Pose inv = pose.inverse();
      const Vec3 lo = inv * o, ld = inv.linear() * d;
      double best = none;
      const auto vertex = [&](int i) {
        const std::size_t k = static_cast<std::size_t>(i) * 3;
        return Vec3(g.vertices[k], g.vertices[k + 1], g.vertices[k + 2]);
      };
      for (std::size_t t = 0; t + 2 < g.indices.size(); t += 3)
        best = std::min(best, rayTriangle(lo, ld, vertex(g.indices[t]), vertex(g.indices[t + 1]), vertex(g.indices[t + 2])));
      return best;
    }
    case Geom::Kind::Convex: {
      if (!g.shape) return none;
      btCollisionObject object;
      object.setCollisionShape(g.shape.get());
      const btTransform t = detail::toBt(pose);
      object.setWorldTransform(t);
      const btVector3 from = detail::toBt(o), to = detail::toBt(Vec3(o + max_distance * d));
      btCollisionWorld::ClosestRayResultCallback hit(from, to);
      btTransform tf, tt;
      tf.setIdentity();
      tt.setIdentity();
      tf.setOrigin(from);
      tt.setOrigin(to);
      btCollisionWorld::rayTestSingle(tf, tt, &object, g.shape.get(), t, hit);
      return hit.hasHit() ? hit.m_closestHitFraction * max_distance : none;
    }
  }
  return none;
}

}  // namespace

std::optional<RayHit> castRay(const CollisionWorld& world, const KinematicState& state, const Vec3& origin,
                              const Vec3& direction, double max_distance) {
  const CollisionWorldImpl& w = world.impl();
  const double length = direction.norm();
  if (!(length > 0) || !(max_distance > 0)) return std::nullopt;
  const Vec3 d = direction / length;
  std::optional<RayHit> best;
  const auto consider = [&](double s, int body, bool robot) {
    if (s <= max_distance && (!best || s < best->distance)) {
      best = RayHit{w.bodies[static_cast<std::size_t>(body)].name, robot, s, origin + s * d};
    }
  };
  for (const RobotBody& rb : w.robot_bodies) {
    const Pose link = state.linkPose(rb.link);
    for (int g = rb.first; g < rb.last; ++g) {
      const Geom& geom = *w.robot_geoms[static_cast<std::size_t>(g)].geom;
      consider(rayGeom(geom, link * geom.local, origin, d, max_distance), rb.body, true);
    }
  }
  for (const WorldBody& wb : w.world_bodies)
    for (int g = wb.first; g < wb.last; ++g) {
      const Geom& geom = *w.world_geoms[static_cast<std::size_t>(g)].geom;
      consider(rayGeom(geom, geom.local, origin, d, max_distance), wb.body, false);
    }
  return best;
}

}  // namespace mbm
