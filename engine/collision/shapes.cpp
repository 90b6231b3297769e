#include "shapes.h"

#include "boolean_gjk.h"

#include <mbm/error.h>

#include <BulletCollision/NarrowPhaseCollision/btGjkEpaPenetrationDepthSolver.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>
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

// A convex hull whose support mapping climbs the hull's vertex graph instead of scanning every
// vertex: on a convex polytope a vertex no neighbour of which lies further along a direction
// is the furthest of all. Starting from the vertex furthest along the direction's dominant
// axis, a climb visits a handful of vertices where a scan visits them all. Immutable and so
// safe to share between threads.
class HullShape : public btConvexInternalAabbCachingShape {
 public:
  explicit HullShape(const btConvexHullComputer& hull) {
    m_shapeType = CUSTOM_POLYHEDRAL_SHAPE_TYPE;
    const int n = hull.vertices.size();
    vertices_.resize(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) vertices_[static_cast<std::size_t>(i)] = hull.vertices[i];
    std::vector<std::vector<int>> adjacent(static_cast<std::size_t>(n));
    for (int e = 0; e < hull.edges.size(); ++e) {
      const auto& edge = hull.edges[e];
      adjacent[static_cast<std::size_t>(edge.getSourceVertex())].push_back(edge.getTargetVertex());
    }
    offsets_.push_back(0);
    for (auto& a : adjacent) {
      std::sort(a.begin(), a.end());
      a.erase(std::unique(a.begin(), a.end()), a.end());
      neighbours_.insert(neighbours_.end(), a.begin(), a.end());
      offsets_.push_back(static_cast<int>(neighbours_.size()));
    }
    // Start vertices for 27 direction buckets: each component of a direction is -1, 0 or +1
    // by its sign, once above 0.4 of the largest component.
    for (int b = 0; b < 27; ++b) {
      const btVector3 d(b / 9 - 1, (b / 3) % 3 - 1, b % 3 - 1);
      start_[b] = d.length2() > 0 ? scan(d.normalized()) : 0;
    }
    setMargin(0);
    recalcLocalAabb();
  }

  btVector3 localGetSupportingVertexWithoutMargin(const btVector3& dir) const override {
    return vertices_[static_cast<std::size_t>(climb(dir))];
  }
  void batchedUnitVectorGetSupportingVertexWithoutMargin(const btVector3* dirs, btVector3* out,
                                                         int n) const override {
    for (int i = 0; i < n; ++i) out[i] = localGetSupportingVertexWithoutMargin(dirs[i]);
  }
  void calculateLocalInertia(btScalar, btVector3& inertia) const override { inertia.setZero(); }
  const char* getName() const override { return "mbmHull"; }
  std::size_t vertexCount() const { return vertices_.size(); }
  const btVector3& vertex(std::size_t i) const { return vertices_[i]; }

  /// The furthest vertex along dir by scanning them all (for tests and start points).
  int scan(const btVector3& dir) const {
    int best = 0;
    btScalar best_dot = -BT_LARGE_FLOAT;
    for (std::size_t i = 0; i < vertices_.size(); ++i) {
      const btScalar d = vertices_[i].dot(dir);
      if (d > best_dot) {
        best_dot = d;
        best = static_cast<int>(i);
      }
    }
    return best;
  }

  static int bucket(const btVector3& dir) {
    const btScalar m = 0.4 * std::max({std::abs(dir.x()), std::abs(dir.y()), std::abs(dir.z())});
    auto sign = [m](btScalar c) { return c > m ? 2 : (c < -m ? 0 : 1); };
    return sign(dir.x()) * 9 + sign(dir.y()) * 3 + sign(dir.z());
  }

  int climb(const btVector3& dir) const {
    int cur = start_[bucket(dir)];
    btScalar cur_dot = vertices_[static_cast<std::size_t>(cur)].dot(dir);
    for (bool improved = true; improved;) {
      improved = false;
      for (int k = offsets_[static_cast<std::size_t>(cur)]; k < offsets_[static_cast<std::size_t>(cur) + 1]; ++k) {
        const int nb = neighbours_[static_cast<std::size_t>(k)];
        const btScalar d = vertices_[static_cast<std::size_t>(nb)].dot(dir);
        if (d > cur_dot) {
          cur = nb;
          cur_dot = d;
          improved = true;
          break;
        }
      }
    }
    return cur;
  }

 private:
  std::vector<btVector3> vertices_;
  std::vector<int> offsets_;     // neighbours of vertex i: neighbours_[offsets_[i] .. offsets_[i+1])
  std::vector<int> neighbours_;
  int start_[27] = {};
};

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
    g->shape = std::make_unique<HullShape>(hull);
    g->kind = Geom::Kind::Convex;
    g->description = "hull(" + std::to_string(hull.vertices.size()) + " vertices)";
  } else {
    g->vertices = std::move(coords);
    g->indices.reserve(mesh.triangles.size() * 3);
    for (const auto& t : mesh.triangles)
      for (auto i : t) g->indices.push_back(static_cast<int>(i));
    g->bvh = std::make_shared<const MeshBvh>(mesh);
    g->kind = Geom::Kind::Concave;
    g->closed = mesh_volume > 0.0;
    g->description = "mesh(" + std::to_string(mesh.triangles.size()) + " triangles, concave" +
                     (g->closed ? "" : ", open") + ")";
    g->aabb_center = 0.5 * (g->bvh->lower() + g->bvh->upper());
    g->aabb_half = 0.5 * (g->bvh->upper() - g->bvh->lower());
    return g;
  }
  setBounds(*g);
  return g;
}

}  // namespace

std::vector<Vec3> hullVertices(const Geom& g) {
  std::vector<Vec3> out;
  if (const auto* h = dynamic_cast<const HullShape*>(g.shape.get()))
    for (std::size_t i = 0; i < h->vertexCount(); ++i) out.push_back(fromBt(h->vertex(i)));
  return out;
}

std::unique_ptr<Geom> makeHullOf(const Geom& concave) {
  if (concave.kind != Geom::Kind::Concave || concave.vertices.size() < 12) return nullptr;
  btConvexHullComputer hull;
  hull.compute(concave.vertices.data(), 3 * sizeof(btScalar), static_cast<int>(concave.vertices.size() / 3), 0, 0);
  if (hull.vertices.size() < 4) return nullptr;
  auto g = std::make_unique<Geom>();
  g->local = concave.local;
  g->shape = std::make_unique<HullShape>(hull);
  g->kind = Geom::Kind::Convex;
  g->description = "hull(" + std::to_string(hull.vertices.size()) + " vertices) of " + concave.description;
  setBounds(*g);
  return g;
}

std::unique_ptr<Geom> makeCapsule(double radius, double length, const Pose& local) {
  auto g = std::make_unique<Geom>();
  g->local = local;
  g->shape = std::make_unique<btCapsuleShapeZ>(radius, length);
  g->description = "capsule";
  g->primitive = Geom::Primitive::Capsule;
  g->radius = radius;
  g->half_length = length / 2;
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
      g->primitive = Geom::Primitive::Box;
      g->half = Vec3(d.at(0) / 2, d.at(1) / 2, d.at(2) / 2);
      break;
    }
    case Shape::Type::Sphere:
      g->shape = std::make_unique<btSphereShape>(d.at(0));  // a point with margin = radius
      g->description = "sphere";
      g->primitive = Geom::Primitive::Sphere;
      g->radius = d.at(0);
      break;
    case Shape::Type::Cylinder: {
      auto* s = new btCylinderShapeZ(btVector3(d.at(1), d.at(1), d.at(0) / 2));
      s->setMargin(0);
      g->shape.reset(s);
      g->description = "cylinder";
      g->primitive = Geom::Primitive::Cylinder;
      g->radius = d.at(1);
      g->half_length = d.at(0) / 2;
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

// Stands in for EPA when only a yes/no answer is wanted: GJK calls the penetration solver once
// it has found the shapes' cores overlapping, and the depth does not matter then.
class OverlapOnly : public btConvexPenetrationDepthSolver {
 public:
  bool calcPenDepth(btSimplexSolverInterface&, const btConvexShape*, const btConvexShape*,
                    const btTransform& ta, const btTransform&, btVector3& v, btVector3& pa,
                    btVector3& pb, btIDebugDraw*) override {
    v.setValue(0, 0, 1);
    pa = ta.getOrigin();
    pb = pa - btVector3(0, 0, 1e-9);  // a tiny penetration: reported as a hit
    return true;
  }
};

// Boolean GJK (boolean_gjk.h) on two Bullet convex shapes, each with its margin, A grown by
// `inflate`.
bool booleanGjk(const btConvexShape* a, const btTransform& ta, const btConvexShape* b, const btTransform& tb,
                double inflate, bool& resolved) {
  auto support = [&](const btVector3& d) {
    const btVector3 la = a->localGetSupportVertexNonVirtual(d * ta.getBasis());
    const btVector3 lb = b->localGetSupportVertexNonVirtual(-d * tb.getBasis());
    btVector3 s = ta(la) - tb(lb);
    if (inflate > 0) s += d.normalized() * inflate;
    return s;
  };
  BooleanGjk<btVector3, decltype(support)> gjk(support, tb.getOrigin() - ta.getOrigin(), btVector3(1, 0, 0));
  return gjk.intersect(resolved);
}

PairResult convexConvex(const btConvexShape* a, const btTransform& ta, const btConvexShape* b,
                        const btTransform& tb, double threshold, bool need_depth) {
  if (!need_depth && threshold >= 0) {
    bool resolved = false;
    const bool hit = booleanGjk(a, ta, b, tb, threshold, resolved);
    if (resolved) {
      PairResult r;
      r.hit = hit;
      return r;
    }
  }
  btVoronoiSimplexSolver simplex;
  btGjkEpaPenetrationDepthSolver epa;
  OverlapOnly overlap;
  btGjkPairDetector gjk(a, b, &simplex,
                        need_depth ? static_cast<btConvexPenetrationDepthSolver*>(&epa) : &overlap);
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

Mat3 toMat3(const btMatrix3x3& m) {
  Mat3 r;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) r(i, j) = m[i][j];
  return r;
}

btTriangleShape triangleShape(const Vec3* corners) {
  btTriangleShape t(toBt(corners[0]), toBt(corners[1]), toBt(corners[2]));
  t.setMargin(0);
  return t;
}

void keepDeepest(PairResult& best, const PairResult& r) {
  if (r.hit && (!best.hit || r.distance < best.distance)) best = r;
}

// Tests a convex shape against the triangles of a mesh near it: the tree culls by the shape's
// oriented bounds (in the mesh frame, grown by the threshold), then each triangle meets the
// same box (exact separating axes, which also settles boxes), then the shape itself: a
// sphere by its centre's nearest point on the triangle (exact), the others by GJK, and GJK/EPA
// for depths.
PairResult convexConcave(const btConvexShape* c, const btTransform& tc, const Geom& mesh,
                         const btTransform& tm, double threshold, bool deepest) {
  const btTransform rel = tm.inverseTimes(tc);  // the convex in the mesh frame
  btVector3 lo, hi;
  c->getAabb(btTransform::getIdentity(), lo, hi);
  Obb box;
  box.axes = toMat3(rel.getBasis());
  box.center = fromBt(rel(0.5 * (lo + hi)));
  box.half = fromBt(0.5 * (hi - lo)) + Vec3::Constant(std::max(threshold, 0.0));
  const MeshBvh& bvh = *mesh.bvh;
  const int type = c->getShapeType();
  const bool exact_sphere = type == SPHERE_SHAPE_PROXYTYPE && threshold >= 0;
  const bool exact_box = type == BOX_SHAPE_PROXYTYPE && threshold == 0 && c->getMargin() == 0;
  const Vec3 centre = fromBt(rel.getOrigin());
  const double radius = exact_sphere ? static_cast<const btSphereShape*>(c)->getRadius() : 0.0;
  auto sphereGap = [&](const Vec3* t, Vec3& nearest) {  // surface distance, m
    nearest = closestPointOnTriangle(centre, t[0], t[1], t[2]);
    return (nearest - centre).norm() - radius;
  };
  PairResult best;
  if (!deepest && exact_sphere) {
    const double reach = radius + threshold;
    best.hit = bvh.anyInBox(box, [&](int i) {
      const Vec3* t = bvh.triangle(i);
      return (closestPointOnTriangle(centre, t[0], t[1], t[2]) - centre).squaredNorm() <= reach * reach;
    });
    return best;
  }
  if (!deepest && exact_box) {  // the box is its own bounds
    best.hit = bvh.anyInBox(box, [&](int i) {
      const Vec3* t = bvh.triangle(i);
      return triangleObbOverlap(box, t[0], t[1], t[2]);
    });
    return best;
  }
  bvh.anyInBox(box, [&](int i) {
    const Vec3* t = bvh.triangle(i);
    if (!triangleObbOverlap(box, t[0], t[1], t[2])) return false;
    const btTriangleShape tri = triangleShape(t);
    PairResult r = convexConvex(c, rel, &tri, btTransform::getIdentity(), threshold, deepest);
    if (deepest && !r.hit && (exact_box || exact_sphere)) {
      // GJK/EPA can miss a graze that the exact yes/no test sees: report what that test saw.
      Vec3 nearest;
      const double gap = exact_sphere ? sphereGap(t, nearest) : 0.0;
      if (exact_box) nearest = closestPointOnTriangle(box.center, t[0], t[1], t[2]);
      if (gap <= threshold) {
        r.hit = true;
        r.distance = gap;
        r.point = nearest;
      }
    }
    keepDeepest(best, r);
    return best.hit && !deepest;
  });
  if (best.hit) best.point = fromBt(tm * toBt(best.point));
  return best;
}

// Two meshes: the trees descended together. A yes/no answer stops at the first pair of
// triangles that intersect (or come closer than a positive threshold); the deepest contact
// visits every such pair and takes GJK/EPA's signed distance between the two triangles.
PairResult concaveConcave(const Geom& a, const btTransform& ta, const Geom& b,
                          const btTransform& tb, double threshold, bool deepest) {
  const btTransform rel = ta.inverseTimes(tb);  // b in a's frame
  const Mat3 R = toMat3(rel.getBasis());
  const Vec3 t = fromBt(rel.getOrigin());
  PairResult best;
  if (!deepest && threshold >= 0) {
    best.hit = a.bvh->intersects(*b.bvh, R, t, threshold);
    return best;
  }
  // GJK/EPA runs in b's frame, as it did before the tree: its depths between flat triangles
  // depend on the frame by a fraction of a millimetre.
  const btTransform a_in_b = tb.inverseTimes(ta);
  a.bvh->anyPair(*b.bvh, R, t, threshold, [&](const Vec3* p, const Vec3* q, int, int jb) {
    const bool touch = trianglesIntersect(p, q);
    if (!touch && !(threshold > 0 && triangleDistance(p, q) < threshold)) return false;
    const btTriangleShape tri_a = triangleShape(p);
    const btTriangleShape tri_b = triangleShape(b.bvh->triangle(jb));
    PairResult r = convexConvex(&tri_a, a_in_b, &tri_b, btTransform::getIdentity(), threshold, true);
    if (r.hit) {
      r.point = fromBt(tb * toBt(r.point));
    } else if (touch && threshold >= 0) {
      // GJK/EPA can miss a graze that the exact test sees: count it as touching.
      r.hit = true;
      r.distance = 0.0;
      r.point = fromBt(ta * toBt(q[0]));
    }
    keepDeepest(best, r);
    return false;
  });
  return best;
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

// A point on a geometry's surface (or inside it), in the world.
btVector3 somePoint(const Geom& g, const btTransform& t) {
  if (g.kind == Geom::Kind::Convex)
    return t(static_cast<const btConvexShape*>(g.shape.get())->localGetSupportVertexNonVirtual(btVector3(1, 0, 0)));
  return t(btVector3(g.vertices[0], g.vertices[1], g.vertices[2]));
}

// Whether a world point lies inside a convex geometry.
bool insideConvex(const Geom& g, const btTransform& t, const btVector3& p) {
  btGjkEpaSolver2::sResults r;
  return btGjkEpaSolver2::SignedDistance(p, 0, static_cast<const btConvexShape*>(g.shape.get()), t, r) < 0;
}

// When no surfaces touch, one geometry can still lie wholly inside the other: a point of the
// inner one is then inside the outer one. Only closed meshes have an inside.
PairResult containment(const Geom& a, const btTransform& ta, const Geom& b, const btTransform& tb) {
  PairResult r;
  double depth = 0.0;
  auto inside = [&](const Geom& outer, const btTransform& to, const btVector3& world_point) {
    if (outer.kind == Geom::Kind::Concave)
      return outer.closed && outer.bvh->contains(fromBt(to.invXform(world_point)), depth);
    if (outer.kind == Geom::Kind::Convex) return insideConvex(outer, to, world_point);
    return false;
  };
  const btVector3 pa = somePoint(a, ta), pb = somePoint(b, tb);
  if (inside(b, tb, pa)) {
    r.hit = true;
    r.point = fromBt(pa);
  } else if (inside(a, ta, pb)) {
    r.hit = true;
    r.point = fromBt(pb);
  }
  r.distance = -depth;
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
                        static_cast<const btConvexShape*>(b.shape.get()), tb, threshold, deepest);
  PairResult r;
  if (a.kind == K::Convex)
    r = convexConcave(static_cast<const btConvexShape*>(a.shape.get()), ta, b, tb, threshold, deepest);
  else if (b.kind == K::Convex)
    r = convexConcave(static_cast<const btConvexShape*>(b.shape.get()), tb, a, ta, threshold, deepest);
  else
    r = concaveConcave(a, ta, b, tb, threshold, deepest);
  if (!r.hit) r = containment(a, ta, b, tb);
  return r;
}

bool closestDirection(const Geom& a, const btTransform& ta, const Geom& b, const btTransform& tb, Vec3& direction,
                      double& distance) {
  if (a.kind != Geom::Kind::Convex || b.kind != Geom::Kind::Convex) return false;
  const auto* sa = static_cast<const btConvexShape*>(a.shape.get());
  const auto* sb = static_cast<const btConvexShape*>(b.shape.get());
  btVoronoiSimplexSolver simplex;
  btGjkPairDetector gjk(sa, sb, &simplex, nullptr);  // no depth: touching shapes have no direction here
  btDiscreteCollisionDetectorInterface::ClosestPointInput in;
  in.m_transformA = ta;
  in.m_transformB = tb;
  btPointCollector out;
  gjk.getClosestPoints(in, out, nullptr);
  if (!out.m_hasResult || !(out.m_distance > 0)) return false;
  direction = -fromBt(out.m_normalOnBInWorld);  // Bullet's normal points from b to a
  distance = out.m_distance;
  return direction.allFinite() && direction.squaredNorm() > 0.5;
}

bool apartAlong(const Geom& a, const btTransform& ta, const Geom& b, const btTransform& tb, const Vec3& direction,
                double threshold) {
  if (a.kind != Geom::Kind::Convex || b.kind != Geom::Kind::Convex) return false;
  const auto* sa = static_cast<const btConvexShape*>(a.shape.get());
  const auto* sb = static_cast<const btConvexShape*>(b.shape.get());
  const double len = direction.norm();
  if (!(len > 0)) return false;
  const btVector3 n = toBt(direction / len);
  // The farthest point of a along n and of b against it, each in its own frame (with margins).
  const btScalar top = ta(sa->localGetSupportVertexNonVirtual(n * ta.getBasis())).dot(n);
  const btScalar bottom = tb(sb->localGetSupportVertexNonVirtual(-n * tb.getBasis())).dot(n);
  return bottom - top > threshold + 1e-9;
}

double pairDistance(const Geom& a, const btTransform& ta, const Geom& b, const btTransform& tb,
                    double max_distance) {
  const PairResult r = testPair(a, ta, b, tb, max_distance, true);
  return r.hit ? r.distance : max_distance;
}

}  // namespace mbm::detail
