// The mesh BVH (engine/collision/mesh_bvh.h): its exact triangle tests against independent
// brute-force ones, every tree query against testing all triangles, on random triangle soups
// and closed meshes at random poses (fixed seeds, touching cases included); then the
// collision pipeline's mesh paths (convex vs mesh, mesh vs mesh, padding, contacts, no
// allocation) end to end against brute force over all triangles.
#include "fixture.h"

// An internal header of mbm_collision (free of Bullet); tests/ does not have its folder on the
// include path.
#include "../../../engine/collision/mesh_bvh.h"

#include <mbm/collision.h>
#include <mbm/kinematics.h>
#include <mbm/rng.h>
#include <mbm/robot_model.h>
#include <mbm/scene.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <functional>
#include <string>
#include <thread>
#include <vector>

namespace mbm {

namespace test {
// The counter of tests/alloc_counter.h, which collision_test.cpp includes and so replaces the
// global operator new of this program; an inline variable may be defined again, identically.
inline std::atomic<long> g_allocations{0};
}  // namespace test

namespace {

using detail::MeshBvh;
using detail::trianglesIntersect;

// ---------------------------------------------------------------------------------------------
// Random geometry.

Vec3 randomPoint(Rng& rng, double half) {
  return Vec3(rng.uniform(-half, half), rng.uniform(-half, half), rng.uniform(-half, half));
}

Mat3 randomRotation(Rng& rng) {
  Quat q(rng.gaussian(), rng.gaussian(), rng.gaussian(), rng.gaussian());
  q.normalize();
  return q.toRotationMatrix();
}

struct Tri {
  Vec3 v[3];
};

Tri randomTriangle(Rng& rng, const Vec3& centre, double size) {
  return {{centre + randomPoint(rng, size), centre + randomPoint(rng, size), centre + randomPoint(rng, size)}};
}

// n random triangles of about `size` within a cube of half side `spread`: open, concave.
std::shared_ptr<Mesh> soup(Rng& rng, int n, double spread, double size) {
  auto m = std::make_shared<Mesh>();
  for (int i = 0; i < n; ++i) {
    const Tri t = randomTriangle(rng, randomPoint(rng, spread), size);
    const auto base = static_cast<std::uint32_t>(m->vertices.size());
    for (const Vec3& v : t.v) m->vertices.push_back(v);
    m->triangles.push_back({base, base + 1, base + 2});
  }
  return m;
}

// A closed torus about z (major radius R, minor r), nu x nv quads, outward facing.
std::shared_ptr<Mesh> torus(double R, double r, int nu, int nv) {
  auto m = std::make_shared<Mesh>();
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      const double u = 2 * M_PI * i / nu, v = 2 * M_PI * j / nv;
      m->vertices.emplace_back((R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u),
                               r * std::sin(v));
    }
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>((i % nu) * nv + (j % nv)); };
  for (int i = 0; i < nu; ++i)
    for (int j = 0; j < nv; ++j) {
      m->triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m->triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

// A closed, bumpy (star-shaped) sphere: a latitude-longitude grid with radial noise.
std::shared_ptr<Mesh> bumpySphere(Rng& rng, double radius, double noise, int nlat, int nlon) {
  auto m = std::make_shared<Mesh>();
  auto jitter = [&] { return radius * (1 + rng.uniform(-noise, noise)); };
  m->vertices.emplace_back(0, 0, jitter());  // north pole
  for (int i = 1; i < nlat; ++i)
    for (int j = 0; j < nlon; ++j) {
      const double th = M_PI * i / nlat, ph = 2 * M_PI * j / nlon;
      m->vertices.push_back(jitter() * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
    }
  m->vertices.emplace_back(0, 0, -jitter());  // south pole
  const auto south = static_cast<std::uint32_t>(m->vertices.size() - 1);
  auto at = [&](int i, int j) { return static_cast<std::uint32_t>(1 + (i - 1) * nlon + (j % nlon)); };
  for (int j = 0; j < nlon; ++j) {
    m->triangles.push_back({0, at(1, j), at(1, j + 1)});
    m->triangles.push_back({south, at(nlat - 1, j + 1), at(nlat - 1, j)});
  }
  for (int i = 1; i + 1 < nlat; ++i)
    for (int j = 0; j < nlon; ++j) {
      m->triangles.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      m->triangles.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  return m;
}

Tri corners(const Mesh& m, std::size_t i) {
  const auto& t = m.triangles[i];
  return {{m.vertices[t[0]], m.vertices[t[1]], m.vertices[t[2]]}};
}

// A sphere around a triangle (centroid, farthest corner), to skip brute-force work on pairs
// clearly apart.
struct Ball {
  Vec3 c;
  double r;
};
Ball ballAround(const Tri& t) {
  const Vec3 c = (t.v[0] + t.v[1] + t.v[2]) / 3;
  return {c, std::max({(t.v[0] - c).norm(), (t.v[1] - c).norm(), (t.v[2] - c).norm()})};
}

// ---------------------------------------------------------------------------------------------
// Independent brute-force tests (signed volumes, clipping, ternary search), written without
// the algorithms under test.

double orient3d(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  return (b - a).cross(c - a).dot(d - a);
}

// Whether segment ab crosses triangle t (general position: not coplanar).
bool segmentCrossesTriangle(const Vec3& a, const Vec3& b, const Tri& t) {
  const double sa = orient3d(t.v[0], t.v[1], t.v[2], a), sb = orient3d(t.v[0], t.v[1], t.v[2], b);
  if ((sa > 0 && sb > 0) || (sa < 0 && sb < 0) || (sa == 0 && sb == 0)) return false;
  const double s0 = orient3d(a, b, t.v[0], t.v[1]), s1 = orient3d(a, b, t.v[1], t.v[2]),
               s2 = orient3d(a, b, t.v[2], t.v[0]);
  return (s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0);
}

// Two triangles in general position meet exactly when an edge of one crosses the other.
bool bruteTriTri(const Tri& p, const Tri& q) {
  for (int i = 0; i < 3; ++i)
    if (segmentCrossesTriangle(p.v[i], p.v[(i + 1) % 3], q) || segmentCrossesTriangle(q.v[i], q.v[(i + 1) % 3], p))
      return true;
  return false;
}

double pointSegmentDistance(const Vec3& x, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double s = std::clamp((x - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + s * ab - x).norm();
}

double pointTriangleDistance(const Vec3& x, const Tri& t) {
  const Vec3 n = (t.v[1] - t.v[0]).cross(t.v[2] - t.v[0]).normalized();
  const double h = n.dot(x - t.v[0]);
  const Vec3 foot = x - h * n;
  bool inside = true;
  for (int i = 0; i < 3; ++i)
    inside = inside && n.dot((t.v[(i + 1) % 3] - t.v[i]).cross(foot - t.v[i])) >= 0;
  if (inside) return std::abs(h);
  return std::min({pointSegmentDistance(x, t.v[0], t.v[1]), pointSegmentDistance(x, t.v[1], t.v[2]),
                   pointSegmentDistance(x, t.v[2], t.v[0])});
}

// Distance between segments by ternary search: the distance from a point moving along one
// segment to the other segment is convex in the point's parameter.
double segmentDistance(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  auto f = [&](double s) { return pointSegmentDistance(a + s * (b - a), c, d); };
  double lo = 0, hi = 1;
  for (int i = 0; i < 90; ++i) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    (f(m1) < f(m2) ? hi : lo) = f(m1) < f(m2) ? m2 : m1;
  }
  return std::min({f(lo), f(0.0), f(1.0)});
}

double bruteTriangleDistance(const Tri& p, const Tri& q) {
  if (bruteTriTri(p, q)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    best = std::min({best, pointTriangleDistance(p.v[i], q), pointTriangleDistance(q.v[i], p)});
    for (int j = 0; j < 3; ++j)
      best = std::min(best, segmentDistance(p.v[i], p.v[(i + 1) % 3], q.v[j], q.v[(j + 1) % 3]));
  }
  return best;
}

double segmentTriangleDistance(const Vec3& a, const Vec3& b, const Tri& t) {
  if (segmentCrossesTriangle(a, b, t)) return 0.0;
  double best = std::min(pointTriangleDistance(a, t), pointTriangleDistance(b, t));
  for (int i = 0; i < 3; ++i) best = std::min(best, segmentDistance(a, b, t.v[i], t.v[(i + 1) % 3]));
  return best;
}

// Whether a triangle (box frame) meets the box |x_k| <= h_k: clip it by the six planes.
bool clippedTriangleRemains(const Tri& t, const Vec3& h) {
  std::vector<Vec3> poly(t.v, t.v + 3), next;
  for (int k = 0; k < 3; ++k)
    for (double sign : {1.0, -1.0}) {
      next.clear();
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec3& a = poly[i];
        const Vec3& b = poly[(i + 1) % poly.size()];
        const double da = sign * a[k] - h[k], db = sign * b[k] - h[k];  // <= 0 inside
        if (da <= 0) next.push_back(a);
        if ((da < 0 && db > 0) || (da > 0 && db < 0)) next.push_back(a + (b - a) * (da / (da - db)));
      }
      poly.swap(next);
      if (poly.empty()) return false;
    }
  return true;
}

// Points of two coplanar triangles in the z = 0 plane: separated by some edge normal?
double coplanarGap(const Tri& p, const Tri& q) {  // > 0: separated by that much (scaled)
  double gap = -std::numeric_limits<double>::infinity();
  for (const Tri* t : {&p, &q})
    for (int i = 0; i < 3; ++i) {
      const Vec3 e = t->v[(i + 1) % 3] - t->v[i];
      const Vec3 n = Vec3(-e.y(), e.x(), 0).normalized();
      double pl = 1e300, ph = -1e300, ql = 1e300, qh = -1e300;
      for (const Vec3& v : p.v) pl = std::min(pl, n.dot(v)), ph = std::max(ph, n.dot(v));
      for (const Vec3& v : q.v) ql = std::min(ql, n.dot(v)), qh = std::max(qh, n.dot(v));
      gap = std::max(gap, std::max(ql - ph, pl - qh));
    }
  return gap;
}

// All triangle pairs of b (moved by x_a = R x_b + t, computed as the tree does) against a.
bool allPairsIntersect(const Mesh& a, const Mesh& b, const Mat3& R, const Vec3& t) {
  for (std::size_t j = 0; j < b.triangles.size(); ++j) {
    const Tri qb = corners(b, j);
    const Vec3 q[3] = {R * qb.v[0] + t, R * qb.v[1] + t, R * qb.v[2] + t};
    for (std::size_t i = 0; i < a.triangles.size(); ++i)
      if (trianglesIntersect(corners(a, i).v, q)) return true;
  }
  return false;
}

bool allPairsWithin(const Mesh& a, const Mesh& b, const Mat3& R, const Vec3& t, double threshold) {
  for (std::size_t j = 0; j < b.triangles.size(); ++j) {
    const Tri qb = corners(b, j);
    const Vec3 q[3] = {R * qb.v[0] + t, R * qb.v[1] + t, R * qb.v[2] + t};
    for (std::size_t i = 0; i < a.triangles.size(); ++i)
      if (detail::triangleDistance(corners(a, i).v, q) < threshold) return true;
  }
  return false;
}

int allCrossings(const Mesh& m, const Vec3& origin, const Vec3& dir) {
  int n = 0;
  for (std::size_t i = 0; i < m.triangles.size(); ++i) {
    const Tri t = corners(m, i);
    n += detail::rayTriangle(origin, dir, t.v[0], t.v[1], t.v[2]) > 0;
  }
  return n;
}

// ---------------------------------------------------------------------------------------------
// The exact triangle tests.

TEST(TriangleTests, IntersectionAgreesWithEdgeCrossings) {
  Rng rng(11);
  int hits = 0, misses = 0;
  for (int i = 0; i < 200000; ++i) {
    const Tri p = randomTriangle(rng, Vec3::Zero(), 1.0);
    const Tri q = randomTriangle(rng, randomPoint(rng, 0.8), rng.uniform(0.05, 1.0));
    const bool expected = bruteTriTri(p, q);
    ASSERT_EQ(trianglesIntersect(p.v, q.v), expected) << "case " << i;
    ASSERT_EQ(trianglesIntersect(q.v, p.v), expected) << "case " << i << " swapped";
    (expected ? hits : misses)++;
  }
  EXPECT_GT(hits, 10000);
  EXPECT_GT(misses, 10000);
}

TEST(TriangleTests, CoplanarTriangles) {
  Rng rng(12);
  int hits = 0, misses = 0;
  for (int i = 0; i < 50000; ++i) {
    Tri p = randomTriangle(rng, Vec3::Zero(), 1.0), q = randomTriangle(rng, randomPoint(rng, 1.0), 0.7);
    for (Tri* t : {&p, &q})
      for (Vec3& v : t->v) v.z() = 0;
    const double gap = coplanarGap(p, q);
    if (std::abs(gap) < 1e-9) continue;
    ASSERT_EQ(trianglesIntersect(p.v, q.v), gap < 0) << "case " << i << ", gap " << gap;
    // The same triangles in another coordinate plane (an exact permutation) and offset.
    Tri pp = p, qq = q;
    for (Tri* t : {&pp, &qq})
      for (Vec3& v : t->v) v = Vec3(v.y(), 0.25, v.x());
    ASSERT_EQ(trianglesIntersect(pp.v, qq.v), gap < 0) << "case " << i << " permuted";
    (gap < 0 ? hits : misses)++;
  }
  EXPECT_GT(hits, 5000);
  EXPECT_GT(misses, 5000);
  // Touching: a shared corner, a shared edge, a corner on an edge; and apart by a hair.
  const Vec3 o(0, 0, 0), x(1, 0, 0), y(0, 1, 0);
  EXPECT_TRUE(trianglesIntersect(o, x, y, o, Vec3(-1, 0, 0), Vec3(0, -1, 0)));
  EXPECT_TRUE(trianglesIntersect(o, x, y, x, y, Vec3(1, 1, 0)));
  EXPECT_TRUE(trianglesIntersect(o, x, y, Vec3(0.5, 0.5, 0), Vec3(1, 1, 0), Vec3(2, 0.5, 0)));
  EXPECT_FALSE(trianglesIntersect(o, x, y, Vec3(0.5 + 1e-9, 0.5 + 1e-9, 0), Vec3(1, 1, 0), Vec3(2, 0.5, 0)));
  // Non-coplanar touching: a corner on the face, an edge across an edge.
  EXPECT_TRUE(trianglesIntersect(o, x, y, Vec3(0.2, 0.2, 0), Vec3(0.2, 0.3, 1), Vec3(0.3, 0.2, 1)));
  EXPECT_FALSE(trianglesIntersect(o, x, y, Vec3(0.2, 0.2, 1e-9), Vec3(0.2, 0.3, 1), Vec3(0.3, 0.2, 1)));
  EXPECT_TRUE(trianglesIntersect(o, x, y, Vec3(0.5, -1, 0), Vec3(0.5, 1, 0), Vec3(0.5, 0, 1)));
  // Degenerate triangles (segments) through and beside a triangle.
  EXPECT_TRUE(trianglesIntersect(o, x, y, Vec3(0.2, 0.2, -1), Vec3(0.2, 0.2, 1), Vec3(0.2, 0.2, 0.5)));
  EXPECT_FALSE(trianglesIntersect(o, x, y, Vec3(0.8, 0.8, -1), Vec3(0.8, 0.8, 1), Vec3(0.8, 0.8, 0.5)));
}

TEST(TriangleTests, DistanceAgreesWithBruteForce) {
  Rng rng(13);
  int apart = 0;
  for (int i = 0; i < 3000; ++i) {
    const Tri p = randomTriangle(rng, Vec3::Zero(), 1.0);
    const Tri q = randomTriangle(rng, randomPoint(rng, 1.5), rng.uniform(0.05, 1.0));
    const double expected = bruteTriangleDistance(p, q);
    ASSERT_NEAR(detail::triangleDistance(p.v, q.v), expected, 1e-9) << "case " << i;
    apart += expected > 0;
  }
  EXPECT_GT(apart, 1000);
}

TEST(TriangleTests, TriangleBoxAgreesWithClipping) {
  Rng rng(14);
  int hits = 0, misses = 0;
  for (int i = 0; i < 50000; ++i) {
    const Vec3 h(rng.uniform(0.05, 0.5), rng.uniform(0.05, 0.5), rng.uniform(0.05, 0.5));
    const Tri t = randomTriangle(rng, randomPoint(rng, 0.7), rng.uniform(0.05, 0.6));
    const bool in = clippedTriangleRemains(t, h * (1 - 1e-7)), out = clippedTriangleRemains(t, h * (1 + 1e-7));
    if (in != out) continue;  // too close to call
    ASSERT_EQ(detail::triangleBoxOverlap(h, t.v[0], t.v[1], t.v[2]), in) << "case " << i;
    // The same with the box elsewhere, through the tester the traversals use.
    const Vec3 c = randomPoint(rng, 2.0);
    detail::TriangleBoxTester tester;
    tester.prepare(t.v[0] + c, t.v[1] + c, t.v[2] + c);
    ASSERT_EQ(tester.overlaps(c, h), in) << "case " << i << ", prepared";
    (in ? hits : misses)++;
  }
  EXPECT_GT(hits, 5000);
  EXPECT_GT(misses, 5000);
}

TEST(TriangleTests, NearestPointAndSegments) {
  Rng rng(15);
  for (int i = 0; i < 20000; ++i) {
    const Tri t = randomTriangle(rng, Vec3::Zero(), 1.0);
    const Vec3 x = randomPoint(rng, 1.5);
    const Vec3 c = detail::closestPointOnTriangle(x, t.v[0], t.v[1], t.v[2]);
    ASSERT_NEAR((c - x).norm(), pointTriangleDistance(x, t), 1e-9) << "case " << i;
    const Vec3 a = randomPoint(rng, 1), b = randomPoint(rng, 1), d = randomPoint(rng, 1), e = randomPoint(rng, 1);
    ASSERT_NEAR(std::sqrt(detail::segmentSegmentDistanceSquared(a, b, d, e)), segmentDistance(a, b, d, e), 1e-9);
  }
}

// ---------------------------------------------------------------------------------------------
// The tree.

TEST(MeshBvh, TreeHoldsEveryTriangleOnceWithinItsBoxes) {
  Rng rng(20);
  for (const auto& mesh : {soup(rng, 1000, 1.0, 0.1), torus(1.0, 0.3, 40, 20), soup(rng, 3, 1.0, 0.1)}) {
    const MeshBvh bvh(*mesh);
    ASSERT_EQ(bvh.triangleCount(), mesh->triangles.size());
    std::vector<int> seen(mesh->triangles.size(), 0);
    for (std::size_t i = 0; i < bvh.triangleCount(); ++i) {
      const int k = bvh.originalIndex(static_cast<int>(i));
      ++seen[static_cast<std::size_t>(k)];
      const Tri t = corners(*mesh, static_cast<std::size_t>(k));
      for (int c = 0; c < 3; ++c) EXPECT_EQ(bvh.triangle(static_cast<int>(i))[c], t.v[c]);
    }
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), static_cast<long>(seen.size()));
    // Each leaf's box holds its triangles; each child's box lies in its parent's.
    const auto& nodes = bvh.nodes();
    auto inside = [](const MeshBvh::Node& n, const Vec3& p) {
      return ((p - n.center).cwiseAbs() - n.half).maxCoeff() <= 1e-12;
    };
    for (std::size_t n = 0; n < nodes.size(); ++n) {
      const auto& node = nodes[n];
      if (node.leaf()) {
        EXPECT_LE(node.count, MeshBvh::kLeafTriangles);
        for (int i = node.first; i < node.first + node.count; ++i)
          for (int c = 0; c < 3; ++c) EXPECT_TRUE(inside(node, bvh.triangle(i)[c]));
        continue;
      }
      for (std::size_t child : {n + 1, static_cast<std::size_t>(node.first)}) {
        const auto& ch = nodes[child];
        EXPECT_TRUE(inside(node, ch.center + ch.half) && inside(node, ch.center - ch.half));
      }
    }
    EXPECT_LE(bvh.depth(), 30) << "a mesh of " << mesh->triangles.size() << " triangles";
  }
}

// Poses of b about a: random rotations, translations within `reach`.
struct Posed {
  Mat3 R;
  Vec3 t;
};

// Random poses, and for a third of them a pose moved to the brink of contact, or of coming
// within `threshold` (bisection on the distance along a random direction, then nudged by up
// to a few nanometres either way).
std::vector<Posed> poses(Rng& rng, int n, double reach, const MeshBvh& a, const MeshBvh& b,
                         double threshold = 0.0) {
  std::vector<Posed> out;
  for (int i = 0; i < n; ++i) {
    Posed p{randomRotation(rng), randomPoint(rng, reach)};
    if (i % 3 == 0) {
      const Vec3 dir = randomPoint(rng, 1).normalized();
      double lo = 0, hi = 4 * reach;  // b's centre at lo * dir overlaps a; at hi it is far
      if (!a.intersects(b, p.R, lo * dir, threshold) || a.intersects(b, p.R, hi * dir, threshold)) {
        out.push_back(p);
        continue;
      }
      for (int k = 0; k < 60; ++k)
        (a.intersects(b, p.R, 0.5 * (lo + hi) * dir, threshold) ? lo : hi) = 0.5 * (lo + hi);
      p.t = (lo + rng.uniform(-3e-9, 3e-9)) * dir;
    }
    out.push_back(p);
  }
  return out;
}

TEST(MeshBvh, MeshVsMeshEqualsAllTrianglePairs) {
  Rng rng(21);
  const auto s1 = soup(rng, 120, 0.5, 0.2), s2 = soup(rng, 90, 0.4, 0.3);
  const auto closed = bumpySphere(rng, 0.4, 0.15, 8, 12), ring = torus(0.4, 0.1, 16, 8);
  struct Case {
    const char* name;
    std::shared_ptr<Mesh> a, b;
    double reach;
  };
  const Case cases[] = {{"soup-soup", s1, s2, 0.9}, {"sphere-soup", closed, s1, 0.9},
                        {"torus-sphere", ring, closed, 0.9}, {"torus-torus", ring, ring, 0.6}};
  for (const auto& c : cases) {
    const MeshBvh a(*c.a), b(*c.b);
    int hits = 0, misses = 0;
    for (const Posed& p : poses(rng, 900, c.reach, a, b)) {
      const bool expected = allPairsIntersect(*c.a, *c.b, p.R, p.t);
      ASSERT_EQ(a.intersects(b, p.R, p.t, 0.0), expected) << c.name << " t = " << p.t.transpose();
      (expected ? hits : misses)++;
    }
    EXPECT_GT(hits, 100) << c.name;
    EXPECT_GT(misses, 100) << c.name;
  }
}

TEST(MeshBvh, ClearanceEqualsAllTrianglePairDistances) {
  Rng rng(22);
  const auto s1 = soup(rng, 60, 0.5, 0.2), ring = torus(0.4, 0.1, 12, 6);
  const MeshBvh a(*s1), b(*ring);
  int hits = 0, misses = 0;
  for (const double threshold : {0.01, 0.1}) {
    for (const Posed& p : poses(rng, 200, 1.0, a, b, threshold)) {
      const bool expected = allPairsWithin(*s1, *ring, p.R, p.t, threshold);
      ASSERT_EQ(a.intersects(b, p.R, p.t, threshold), expected) << "threshold " << threshold;
      (expected ? hits : misses)++;
    }
  }
  EXPECT_GT(hits, 100);
  EXPECT_GT(misses, 100);
}

TEST(MeshBvh, TraversalOutgrowingItsStackRecursesAndStaysExact) {
  // The builder keeps trees shallow enough for the default stacks; tiny stacks force the
  // fallback on every step.
  Rng rng(23);
  const auto s1 = soup(rng, 200, 0.5, 0.2), s2 = soup(rng, 150, 0.5, 0.2);
  const MeshBvh a(*s1), b(*s2);
  auto exact = [](const Vec3* p, const Vec3* q, int, int) { return trianglesIntersect(p, q); };
  int hits = 0;
  for (const Posed& p : poses(rng, 300, 0.9, a, b)) {
    const bool expected = allPairsIntersect(*s1, *s2, p.R, p.t);
    ASSERT_EQ(a.anyPair<2>(b, p.R, p.t, 0.0, exact), expected);
    ASSERT_EQ(a.anyPair<3>(b, p.R, p.t, 0.0, exact), expected);
    hits += expected;
  }
  EXPECT_GT(hits, 30);
  for (int i = 0; i < 300; ++i) {
    detail::Obb box;
    box.axes = randomRotation(rng);
    box.center = randomPoint(rng, 0.7);
    box.half = Vec3(rng.uniform(0.01, 0.3), rng.uniform(0.01, 0.3), rng.uniform(0.01, 0.3));
    int small = 0, normal = 0;
    a.anyInBox<2>(box, [&](int) {
      ++small;
      return false;
    });
    a.anyInBox(box, [&](int) {
      ++normal;
      return false;
    });
    ASSERT_EQ(small, normal);
  }
}

TEST(MeshBvh, BoxQueryVisitsEveryTriangleTheBoxMeets) {
  Rng rng(24);
  const auto mesh = soup(rng, 800, 1.0, 0.15);
  const MeshBvh bvh(*mesh);
  for (int i = 0; i < 2000; ++i) {
    detail::Obb box;
    box.axes = randomRotation(rng);
    box.center = randomPoint(rng, 1.2);
    box.half = Vec3(rng.uniform(0.01, 0.4), rng.uniform(0.01, 0.4), rng.uniform(0.01, 0.4));
    std::vector<char> visited(mesh->triangles.size(), 0);
    bvh.anyInBox(box, [&](int k) {
      visited[static_cast<std::size_t>(bvh.originalIndex(k))] = 1;
      return false;
    });
    for (std::size_t k = 0; k < mesh->triangles.size(); ++k) {
      const Tri t = corners(*mesh, k);
      if (detail::triangleObbOverlap(box, t.v[0], t.v[1], t.v[2])) {
        ASSERT_TRUE(visited[k]) << "box " << i;
      }
    }
    // Stopping early: the first triangle found ends the query.
    int calls = 0;
    const bool any = bvh.anyInBox(box, [&](int) { return ++calls > 0; });
    EXPECT_EQ(any, calls == 1);
  }
}

TEST(MeshBvh, RayCrossingsAndInsideEqualBruteForce) {
  Rng rng(25);
  const auto ring = torus(1.0, 0.3, 24, 12);
  const auto blob = bumpySphere(rng, 1.0, 0.1, 10, 16);
  for (const auto& mesh : {ring, blob}) {
    const MeshBvh bvh(*mesh);
    for (int i = 0; i < 3000; ++i) {
      const Vec3 o = randomPoint(rng, 1.5), dir = randomPoint(rng, 1);
      double nearest = 0;
      ASSERT_EQ(bvh.rayCrossings(o, dir, nearest), allCrossings(*mesh, o, dir));
    }
  }
  // Inside the torus: near its core circle; outside: beyond the tube.
  const MeshBvh tb(*ring);
  int inside = 0, outside = 0;
  for (int i = 0; i < 5000; ++i) {
    const Vec3 p = randomPoint(rng, 1.4);
    const double d = std::hypot(std::hypot(p.x(), p.y()) - 1.0, p.z());
    double depth = 0;
    if (d < 0.24) {
      ASSERT_TRUE(tb.contains(p, depth)) << p.transpose();
      EXPECT_GE(depth, 0.3 * 0.95 - d - 1e-3);  // the nearest crossing lies beyond the surface
      ++inside;
    } else if (d > 0.31) {
      ASSERT_FALSE(tb.contains(p, depth)) << p.transpose();
      ++outside;
    }
  }
  EXPECT_GT(inside, 200);
  EXPECT_GT(outside, 2000);
}

// ---------------------------------------------------------------------------------------------
// End to end: a free-flying link (x, y, z, then rotations about z, y, x) against a mesh.

std::string freeRobot(const std::string& tool_collision) {
  std::string urdf = R"(<robot name="free"><link name="base"/>)";
  const char* links[] = {"lx", "ly", "lz", "rz", "ry"};
  for (const char* l : links) urdf += std::string("<link name=\"") + l + "\"/>";
  urdf += "<link name=\"tool\">" + tool_collision + "</link>";
  const char* joints[][4] = {{"x", "base", "lx", "prismatic\"><axis xyz=\"1 0 0\"/"},
                             {"y", "lx", "ly", "prismatic\"><axis xyz=\"0 1 0\"/"},
                             {"z", "ly", "lz", "prismatic\"><axis xyz=\"0 0 1\"/"},
                             {"a", "lz", "rz", "revolute\"><axis xyz=\"0 0 1\"/"},
                             {"b", "rz", "ry", "revolute\"><axis xyz=\"0 1 0\"/"},
                             {"c", "ry", "tool", "revolute\"><axis xyz=\"1 0 0\"/"}};
  for (const auto& j : joints)
    urdf += std::string("<joint name=\"") + j[0] + "\" type=\"" + j[3] + "><parent link=\"" + j[1] +
            "\"/><child link=\"" + j[2] + "\"/><limit lower=\"-4\" upper=\"4\" effort=\"1\" velocity=\"1\"/></joint>";
  return urdf + "</robot>";
}

Shape meshShape(std::shared_ptr<const Mesh> m) {
  Shape s;
  s.type = Shape::Type::Mesh;
  s.mesh = std::move(m);
  return s;
}

CollisionObject meshObject(const std::string& id, std::shared_ptr<const Mesh> m) {
  CollisionObject o;
  o.id = id;
  o.shapes.push_back(meshShape(std::move(m)));
  o.shape_poses.push_back(Pose::Identity());
  return o;
}

class FreeLink : public ::testing::Test {
 protected:
  void load(const std::string& collision) { model_ = RobotModel::fromStrings(freeRobot(collision), "", resolver_); }
  // Sets a random pose of the tool, within `reach` of the origin; returns it.
  Pose randomPose(Rng& rng, KinematicState& state, double reach) {
    for (int v = 0; v < 3; ++v) state.setPosition(v, rng.uniform(-reach, reach));
    for (int v = 3; v < 6; ++v) state.setPosition(v, rng.uniform(-M_PI, M_PI));
    forwardKinematics(*model_, state);
    return state.linkPose(model_->linkIndex("tool"));
  }
  ResourceResolver resolver_;
  RobotModelPtr model_;
};

TEST_F(FreeLink, ConvexVsMeshEqualsBruteForceOverAllTriangles) {
  Rng rng(30);
  const auto mesh = soup(rng, 400, 0.6, 0.25);
  PlanningScene scene;
  scene.objects.push_back(meshObject("soup", mesh));
  const double r = 0.06, len = 0.3;
  const Vec3 h(0.1, 0.05, 0.15);
  const double kShapeRadius = std::max(r + len / 2, h.norm());  // a ball about each shape
  struct Case {
    const char* name;
    std::string urdf;
    double padding;
    // Signed distance-like test of the shape (tool frame -> world `pose`) against a
    // triangle: negative/zero = hit; NaN = too close to call.
    std::function<double(const Pose&, const Tri&)> gap;
  };
  auto sphereGap = [r](const Pose& pose, const Tri& t) { return pointTriangleDistance(pose.translation(), t) - r; };
  auto capsuleGap = [r, len](const Pose& pose, const Tri& t) {
    return segmentTriangleDistance(pose * Vec3(0, 0, -len / 2), pose * Vec3(0, 0, len / 2), t) - r;
  };
  auto boxGap = [h](const Pose& pose, const Tri& t) {
    const Pose inv = pose.inverse();
    const Tri local{{inv * t.v[0], inv * t.v[1], inv * t.v[2]}};
    const bool in = clippedTriangleRemains(local, h * (1 - 1e-7)), out = clippedTriangleRemains(local, h * (1 + 1e-7));
    return in != out ? std::nan("") : (in ? -1.0 : 1.0);
  };
  const std::string capsule = "<collision><geometry><cylinder radius=\"0.06\" length=\"0.3\"/></geometry></collision>"
                              "<collision><origin xyz=\"0 0 0.15\"/><geometry><sphere radius=\"0.06\"/></geometry></collision>"
                              "<collision><origin xyz=\"0 0 -0.15\"/><geometry><sphere radius=\"0.06\"/></geometry></collision>";
  const Case cases[] = {
      {"sphere", "<collision><geometry><sphere radius=\"0.06\"/></geometry></collision>", 0.0, sphereGap},
      {"sphere, padded", "<collision><geometry><sphere radius=\"0.06\"/></geometry></collision>", 0.03, sphereGap},
      {"capsule", capsule, 0.0, capsuleGap},
      {"capsule, padded", capsule, 0.03, capsuleGap},
      {"box", "<collision><geometry><box size=\"0.2 0.1 0.3\"/></geometry></collision>", 0.0, boxGap},
  };
  for (const auto& c : cases) {
    load(c.urdf);
    CollisionOptions options;
    options.padding = c.padding;
    auto world = CollisionWorld::create(model_, scene, options);
    CollisionContext ctx(world);
    KinematicState state(model_);
    state.setToDefault();
    std::vector<Contact> contacts;
    int hits = 0, misses = 0;
    for (int i = 0; i < 1500; ++i) {
      const Pose pose = randomPose(rng, state, 0.8);
      bool expected = false, unsure = false;
      for (std::size_t k = 0; k < mesh->triangles.size() && !expected; ++k) {
        const Tri t = corners(*mesh, k);
        const Ball b = ballAround(t);
        if ((b.c - pose.translation()).norm() - b.r > kShapeRadius + c.padding + 1e-3) continue;
        const double g = c.gap(pose, t) - c.padding;
        if (std::isnan(g) || std::abs(g) < 1e-7)
          unsure = true;
        else if (g < 0)
          expected = true;
      }
      if (unsure && !expected) continue;
      ASSERT_EQ(ctx.inCollision(state), expected) << c.name << " state " << i;
      contacts.clear();
      ctx.contacts(state, contacts);
      ASSERT_EQ(contacts.empty(), !expected) << c.name << ": contacts() and inCollision() disagree, state " << i;
      (expected ? hits : misses)++;
    }
    EXPECT_GT(hits, 150) << c.name;
    EXPECT_GT(misses, 150) << c.name;
  }
}

TEST_F(FreeLink, MeshVsMeshEqualsBruteForceAndContactsAgree) {
  Rng rng(31);
  const auto world_mesh = soup(rng, 300, 0.6, 0.2), tool_mesh = soup(rng, 150, 0.25, 0.15);
  load("");
  PlanningScene scene;
  scene.objects.push_back(meshObject("soup", world_mesh));
  AttachedObject held;
  held.link_name = "tool";
  held.object = meshObject("held", tool_mesh);
  scene.robot_state.attached.push_back(held);
  for (const double padding : {0.0, 0.02}) {
    CollisionOptions options;
    options.padding = padding;
    CollisionContext ctx(CollisionWorld::create(model_, scene, options));
    KinematicState state(model_);
    state.setToDefault();
    std::vector<Contact> contacts;
    int hits = 0, misses = 0;
    for (int i = 0; i < (padding > 0 ? 300 : 600); ++i) {
      const Pose pose = randomPose(rng, state, 1.1);
      bool expected = false;
      for (std::size_t j = 0; j < tool_mesh->triangles.size() && !expected; ++j) {
        Tri q = corners(*tool_mesh, j);
        for (Vec3& v : q.v) v = pose * v;
        const Ball bq = ballAround(q);
        for (std::size_t k = 0; k < world_mesh->triangles.size() && !expected; ++k) {
          const Tri p = corners(*world_mesh, k);
          const Ball bp = ballAround(p);
          if ((bp.c - bq.c).norm() - bp.r - bq.r > padding + 1e-3) continue;
          expected = padding > 0 ? bruteTriangleDistance(p, q) < padding : bruteTriTri(p, q);
        }
      }
      ASSERT_EQ(ctx.inCollision(state), expected) << "padding " << padding << ", state " << i;
      contacts.clear();
      ctx.contacts(state, contacts);
      ASSERT_EQ(contacts.empty(), !expected) << "contacts() and inCollision() disagree, state " << i;
      // depth = -(signed distance): at least 0 for touching pairs, above -padding for near ones.
      for (const Contact& k : contacts) EXPECT_TRUE(std::isfinite(k.depth) && k.depth > -padding - 1e-9) << k.depth;
      (expected ? hits : misses)++;
    }
    EXPECT_GT(hits, padding > 0 ? 30 : 100);
    EXPECT_GT(misses, padding > 0 ? 30 : 100);
  }
}

TEST_F(FreeLink, ShapeInsideAClosedMeshCollides) {
  load("<collision><geometry><sphere radius=\"0.05\"/></geometry></collision>");
  PlanningScene scene;
  scene.objects.push_back(meshObject("ring", torus(1.0, 0.3, 24, 12)));
  CollisionContext ctx(CollisionWorld::create(model_, scene));
  KinematicState state(model_);
  state.setToDefault();
  Rng rng(32);
  int inside = 0, outside = 0;
  for (int i = 0; i < 3000; ++i) {
    const Vec3 p = randomPose(rng, state, 1.4).translation();
    const double d = std::hypot(std::hypot(p.x(), p.y()) - 1.0, p.z());  // to the tube's core
    if (d < 0.2) {
      ASSERT_TRUE(ctx.inCollision(state)) << "inside the tube at " << p.transpose();
      ++inside;
    } else if (d > 0.36) {
      ASSERT_FALSE(ctx.inCollision(state)) << "outside the tube at " << p.transpose();
      ++outside;
    }
  }
  EXPECT_GT(inside, 50);
  EXPECT_GT(outside, 500);
}

TEST_F(FreeLink, MeshChecksAllocateNothing) {
  // Is operator new counted in this program (tests/alloc_counter.h)?
  const long probe = test::g_allocations.load();
  static std::vector<int>* volatile escape = nullptr;
  escape = new std::vector<int>(3);
  delete escape;
  if (test::g_allocations.load() == probe) GTEST_SKIP() << "allocations are not counted in this program";

  Rng rng(33);
  load("<collision><geometry><box size=\"0.2 0.1 0.3\"/></geometry></collision>");
  PlanningScene scene;
  scene.objects.push_back(meshObject("soup", soup(rng, 300, 0.6, 0.2)));
  AttachedObject held;
  held.link_name = "tool";
  held.object = meshObject("held", torus(0.2, 0.05, 16, 8));
  scene.robot_state.attached.push_back(held);
  for (const double padding : {0.0, 0.01}) {
    CollisionOptions options;
    options.padding = padding;
    CollisionContext ctx(CollisionWorld::create(model_, scene, options));
    KinematicState state(model_);
    state.setToDefault();
    int hits = 0;
    const long before = test::g_allocations.load();
    for (int i = 0; i < 300; ++i) {
      randomPose(rng, state, 0.9);
      hits += ctx.inCollision(state);
    }
    EXPECT_EQ(test::g_allocations.load() - before, 0) << "mesh checks allocated";
    EXPECT_GT(hits, 30);
    EXPECT_LT(hits, 270);
  }
}

TEST_F(FreeLink, ThreadsShareTheTrees) {
  Rng rng(34);
  load("<collision><geometry><sphere radius=\"0.08\"/></geometry></collision>");
  PlanningScene scene;
  scene.objects.push_back(meshObject("soup", soup(rng, 300, 0.6, 0.2)));
  AttachedObject held;
  held.link_name = "tool";
  held.object = meshObject("held", torus(0.2, 0.05, 16, 8));
  scene.robot_state.attached.push_back(held);
  const auto world = CollisionWorld::create(model_, scene);
  std::vector<VecX> states;
  KinematicState state(model_);
  state.setToDefault();
  for (int i = 0; i < 400; ++i) {
    randomPose(rng, state, 0.9);
    states.push_back(state.positions());
  }
  auto run = [&](std::vector<char>& out) {
    CollisionContext ctx(world);
    KinematicState s(model_);
    for (const VecX& q : states) {
      s.setPositions(q);
      out.push_back(!ctx.isValid(s));
    }
  };
  std::vector<char> alone;
  run(alone);
  std::vector<std::vector<char>> results(4);
  std::vector<std::thread> threads;
  for (auto& r : results) threads.emplace_back(run, std::ref(r));
  for (auto& t : threads) t.join();
  for (const auto& r : results) EXPECT_EQ(r, alone);
}

}  // namespace
}  // namespace mbm
