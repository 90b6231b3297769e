#include "shapes.h"

#include <mbm/error.h>

#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkPairDetector.h>
#include <BulletCollision/NarrowPhaseCollision/btPointCollector.h>
#include <BulletCollision/NarrowPhaseCollision/btVoronoiSimplexSolver.h>
#include <BulletCollision/CollisionShapes/btTriangleShape.h>
#include <LinearMath/btConvexHullComputer.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

namespace mbm::detail {

btTransform toBt(const Pose& p) {
  const Mat3& R = p.linear();
  btMatrix3x3 basis(R(0, 0), R(0, 1), R(0, 2), R(1, 0), R(1, 1), R(1, 2), R(2, 0), R(2, 1), R(2, 2));
  return btTransform(basis, toBt(Vec3(p.translation())));
}

namespace {

void setBounds(Geom& g) {
  btVector3 lo, hi;
  g.shape->getAabb(btTransform::getIdentity(), lo, hi);
  g.aabb_center = 0.5 * (fromBt(lo) + fromBt(hi));
  g.aabb_half = 0.5 * (fromBt(hi) - fromBt(lo));
}

// Volume of a closed, consistently oriented triangle mesh (absolute value), or a negative
// number when the mesh is not closed (some edge not shared by exactly two triangles).
double closedMeshVolume(const Mesh& mesh) {
  std::map<std::pair<std::uint32_t, std::uint32_t>, int> edges;
  double six_v = 0.0;
  for (const auto& t : mesh.triangles) {
    const Vec3& a = mesh.vertices[t[0]];
    const Vec3& b = mesh.vertices[t[1]];
    const Vec3& c = mesh.vertices[t[2]];
    six_v += a.dot(b.cross(c));
    for (int k = 0; k < 3; ++k) {
      std::uint32_t u = t[k], v = t[(k + 1) % 3];
      ++edges[{std::min(u, v), std::max(u, v)}];
    }
  }
  for (const auto& [e, n] : edges)
    if (n != 2) return -1.0;
  return std::abs(six_v) / 6.0;
}

double hullVolume(const btConvexHullComputer& hull) {
  double six_v = 0.0;
  for (int f = 0; f < hull.faces.size(); ++f) {
    const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
    const btVector3& a = hull.vertices[first->getSourceVertex()];
    const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace();
    while (true) {
      const btConvexHullComputer::Edge* next = e->getNextEdgeOfFace();
      if (next == first) break;
      const btVector3& b = hull.vertices[e->getSourceVertex()];
      const btVector3& c = hull.vertices[next->getSourceVertex()];
      six_v += a.dot(b.cross(c));
      e = next;
    }
  }
  return std::abs(six_v) / 6.0;
}

std::unique_ptr<Geom> makeMeshGeom(const Shape& shape, const Pose& local) {
  MBM_ASSERT(shape.mesh != nullptr);
  const Mesh& mesh = *shape.mesh;
  auto g = std::make_unique<Geom>();
  g->local = local;
  g->mesh = shape.mesh;

  std::vector<btScalar> coords;
  coords.reserve(mesh.vertices.size() * 3);
  for (const auto& v : mesh.vertices) coords.insert(coords.end(), {v.x(), v.y(), v.z()});

  btConvexHullComputer hull;
  hull.compute(coords.data(), 3 * sizeof(btScalar), static_cast<int>(mesh.vertices.size()), 0, 0);
  const double mesh_volume = closedMeshVolume(mesh);
  const double hull_volume = hullVolume(hull);
  const bool convex = mesh_volume > 0.0 && hull_volume <= mesh_volume * 1.01 + 1e-12;
  if (convex && hull.vertices.size() >= 4) {
    auto* s = new btConvexHullShape();
    for (int i = 0; i < hull.vertices.size(); ++i) s->addPoint(hull.vertices[i], false);
    s->recalcLocalAabb();
    s->setMargin(0);
    g->shape.reset(s);
    g->kind = Geom::Kind::Convex;
    g->description = "hull(" + std::to_string(hull.vertices.size()) + " vertices)";
  } else {
    g->vertices = std::move(coords);
    g->indices.reserve(mesh.triangles.size() * 3);
    for (const auto& t : mesh.triangles)
      for (auto i : t) g->indices.push_back(static_cast<int>(i));
    g->mesh_interface = std::make_unique<btTriangleIndexVertexArray>(
        static_cast<int>(mesh.triangles.size()), g->indices.data(), 3 * sizeof(int),
        static_cast<int>(mesh.vertices.size()), g->vertices.data(), 3 * sizeof(btScalar));
    auto* s = new btBvhTriangleMeshShape(g->mesh_interface.get(), true, true);
    s->setMargin(0);
    g->shape.reset(s);
    g->kind = Geom::Kind::Concave;
    g->description = "mesh(" + std::to_string(mesh.triangles.size()) + " triangles, concave)";
  }
  setBounds(*g);
  return g;
}

}  // namespace

std::unique_ptr<Geom> makeCapsule(double radius, double length, const Pose& local) {
  auto g = std::make_unique<Geom>();
  g->local = local;
  g->shape = std::make_unique<btCapsuleShapeZ>(radius, length);
  g->description = "capsule";
  setBounds(*g);
  return g;
}

std::unique_ptr<Geom> makeGeom(const Shape& shape, const Pose& local) {
  const auto& d = shape.dimensions;
  auto g = std::make_unique<Geom>();
  g->local = local;
  switch (shape.type) {
    case Shape::Type::Box: {
      auto* s = new btBoxShape(btVector3(d.at(0) / 2, d.at(1) / 2, d.at(2) / 2));
      s->setMargin(0);
      g->shape.reset(s);
      g->description = "box";
      break;
    }
    case Shape::Type::Sphere:
      g->shape = std::make_unique<btSphereShape>(d.at(0));  // a point with margin = radius
      g->description = "sphere";
      break;
    case Shape::Type::Cylinder: {
      auto* s = new btCylinderShapeZ(btVector3(d.at(1), d.at(1), d.at(0) / 2));
      s->setMargin(0);
      g->shape.reset(s);
      g->description = "cylinder";
      break;
    }
    case Shape::Type::Cone: {
      auto* s = new btConeShapeZ(d.at(1), d.at(0));
      s->setMargin(0);
      g->shape.reset(s);
      g->description = "cone";
      break;
    }
    case Shape::Type::Mesh:
      return makeMeshGeom(shape, local);
    case Shape::Type::Plane: {
      g->kind = Geom::Kind::Plane;
      Vec3 n(shape.plane[0], shape.plane[1], shape.plane[2]);
      const double len = n.norm();
      MBM_ASSERT(len > 0);
      g->plane_normal = n / len;
      g->plane_d = shape.plane[3] / len;
      g->description = "plane";
      return g;
    }
  }
  setBounds(*g);
  return g;
}

namespace {

PairResult convexConvex(const btConvexShape* a, const btTransform& ta, const btConvexShape* b,
                        const btTransform& tb, double threshold) {
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  btGjkPairDetector gjk(a, b, &simplex, &epa);
  btDiscreteCollisionDetectorInterface::ClosestPointInput in;
  in.m_transformA = ta;
  in.m_transformB = tb;
  // GJK stops early once it proves the shapes' cores (shapes without margins) farther apart
  // than this; spheres and capsules are a core plus a margin.
  const double reach = std::max(threshold, 0.0) + a->getMargin() + b->getMargin() + 1e-9;
  in.m_maximumDistanceSquared = reach * reach;
  btPointCollector out;
  gjk.getClosestPoints(in, out, nullptr);
  PairResult r;
  if (out.m_hasResult && out.m_distance < threshold) {
    r.hit = true;
    r.distance = out.m_distance;
    r.point = fromBt(out.m_pointInWorld);
  }
  return r;
}

// Tests a convex shape against the triangles of a mesh near it.
struct TriangleTester : public btTriangleCallback {
  const btConvexShape* convex = nullptr;
  btTransform convex_in_mesh;
  double threshold = 0.0;
  bool deepest = false;
  PairResult best;
  bool done = false;

  void processTriangle(btVector3* tri, int, int) override {
    if (done) return;
    btTriangleShape t(tri[0], tri[1], tri[2]);
    t.setMargin(0);
    const PairResult r = convexConvex(convex, convex_in_mesh, &t, btTransform::getIdentity(), threshold);
    if (r.hit && (!best.hit || r.distance < best.distance)) {
      best = r;
      if (!deepest) done = true;
    }
  }
};

PairResult convexConcave(const btConvexShape* c, const btTransform& tc, const Geom& mesh,
                         const btTransform& tm, double threshold, bool deepest) {
  TriangleTester tester;
  tester.convex = c;
  tester.convex_in_mesh = tm.inverse() * tc;
  tester.threshold = threshold;
  tester.deepest = deepest;
  btVector3 lo, hi;
  c->getAabb(tester.convex_in_mesh, lo, hi);
  const btVector3 pad(std::max(threshold, 0.0), std::max(threshold, 0.0), std::max(threshold, 0.0));
  static_cast<const btConcaveShape*>(mesh.shape.get())->processAllTriangles(&tester, lo - pad, hi + pad);
  PairResult r = tester.best;
  if (r.hit) r.point = fromBt(tm * toBt(r.point));
  return r;
}

// Tests the triangles of mesh A near mesh B against B.
struct MeshMeshTester : public btTriangleCallback {
  const Geom* b = nullptr;
  btTransform ta, tb;
  double threshold = 0.0;
  bool deepest = false;
  PairResult best;
  bool done = false;

  void processTriangle(btVector3* tri, int, int) override {
    if (done) return;
    btTriangleShape t(tri[0], tri[1], tri[2]);
    t.setMargin(0);
    const PairResult r = convexConcave(&t, ta, *b, tb, threshold, deepest);
    if (r.hit && (!best.hit || r.distance < best.distance)) {
      best = r;
      if (!deepest) done = true;
    }
  }
};

PairResult concaveConcave(const Geom& a, const btTransform& ta, const Geom& b,
                          const btTransform& tb, double threshold, bool deepest) {
  MeshMeshTester tester;
  tester.b = &b;
  tester.ta = ta;
  tester.tb = tb;
  tester.threshold = threshold;
  tester.deepest = deepest;
  btVector3 lo, hi;
  b.shape->getAabb(ta.inverse() * tb, lo, hi);
  const btVector3 pad(std::max(threshold, 0.0), std::max(threshold, 0.0), std::max(threshold, 0.0));
  static_cast<const btConcaveShape*>(a.shape.get())->processAllTriangles(&tester, lo - pad, hi + pad);
  return tester.best;
}

// Signed distance of a geometry to a plane geometry (negative below the plane).
PairResult againstPlane(const Geom& g, const btTransform& tg, const Geom& plane,
                        const btTransform& tp, double threshold) {
  const Vec3 n = fromBt(tp.getBasis() * toBt(plane.plane_normal));
  const Vec3 p0 = fromBt(tp * toBt(Vec3(-plane.plane_d * plane.plane_normal)));
  double dist = std::numeric_limits<double>::infinity();
  Vec3 deepest_point = Vec3::Zero();
  if (g.kind == Geom::Kind::Convex) {
    const auto* c = static_cast<const btConvexShape*>(g.shape.get());
    const btVector3 dir_local = tg.getBasis().transpose() * toBt(Vec3(-n));
    const Vec3 s = fromBt(tg * c->localGetSupportingVertex(dir_local));
    dist = n.dot(s - p0);
    deepest_point = s;
  } else if (g.kind == Geom::Kind::Concave) {
    for (std::size_t i = 0; i + 2 < g.vertices.size(); i += 3) {
      const Vec3 v = fromBt(tg * btVector3(g.vertices[i], g.vertices[i + 1], g.vertices[i + 2]));
      const double dv = n.dot(v - p0);
      if (dv < dist) {
        dist = dv;
        deepest_point = v;
      }
    }
  }
  PairResult r;
  if (dist < threshold) {
    r.hit = true;
    r.distance = dist;
    r.point = deepest_point - dist * n;
  }
  return r;
}

}  // namespace

PairResult testPair(const Geom& a, const btTransform& ta, const Geom& b, const btTransform& tb,
                    double threshold, bool deepest) {
  using K = Geom::Kind;
  if (a.kind == K::Plane && b.kind == K::Plane) return {};
  if (b.kind == K::Plane) return againstPlane(a, ta, b, tb, threshold);
  if (a.kind == K::Plane) {
    PairResult r = againstPlane(b, tb, a, ta, threshold);
    return r;
  }
  if (a.kind == K::Convex && b.kind == K::Convex)
    return convexConvex(static_cast<const btConvexShape*>(a.shape.get()), ta,
                        static_cast<const btConvexShape*>(b.shape.get()), tb, threshold);
  if (a.kind == K::Convex)
    return convexConcave(static_cast<const btConvexShape*>(a.shape.get()), ta, b, tb, threshold, deepest);
  if (b.kind == K::Convex)
    return convexConcave(static_cast<const btConvexShape*>(b.shape.get()), tb, a, ta, threshold, deepest);
  return concaveConcave(a, ta, b, tb, threshold, deepest);
}

double pairDistance(const Geom& a, const btTransform& ta, const Geom& b, const btTransform& tb,
                    double max_distance) {
  const PairResult r = testPair(a, ta, b, tb, max_distance, true);
  return r.hit ? r.distance : max_distance;
}

}  // namespace mbm::detail
