// Convex hull (incremental) and the smallest enclosing sphere (Welzl).
#include "fit_detail.h"

#include <mbm/error.h>
#include <mbm/primitive_fit.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>

namespace mbm {

using namespace fit_detail;

namespace {

struct Face {
  std::array<int, 3> v;
  Vec3 normal;  // unit, outward
  double offset;  // normal . x = offset on the face's plane
  bool alive = true;
};

std::uint64_t edgeKey(int a, int b) {
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(a)) << 32) |
         static_cast<std::uint32_t>(b);
}

}  // namespace

ConvexHull convexHull(const std::vector<Vec3>& points) {
  ConvexHull hull;
  if (points.empty()) return hull;
  const double eps = 1e-10 * pointSetScale(points);
  const int n = static_cast<int>(points.size());

  // Initial tetrahedron from extreme points; a degenerate set has no volume.
  int i0 = 0;
  for (int i = 1; i < n; ++i)
    if (points[i].x() < points[i0].x()) i0 = i;
  int i1 = i0;
  double best = 0.0;
  for (int i = 0; i < n; ++i)
    if (double d = (points[i] - points[i0]).norm(); d > best) best = d, i1 = i;
  int i2 = i0;
  best = 0.0;
  const Vec3 dir01 = (points[i1] - points[i0]).normalized();
  for (int i = 0; i < n; ++i) {
    const Vec3 w = points[i] - points[i0];
    if (double d = (w - w.dot(dir01) * dir01).norm(); d > best) best = d, i2 = i;
  }
  if (best <= eps || (points[i1] - points[i0]).norm() <= eps) {
    hull.vertices = points;
    return hull;
  }
  const Vec3 n012 = (points[i1] - points[i0]).cross(points[i2] - points[i0]).normalized();
  int i3 = i0;
  best = 0.0;
  for (int i = 0; i < n; ++i)
    if (double d = std::abs((points[i] - points[i0]).dot(n012)); d > best) best = d, i3 = i;
  if (best <= eps) {
    hull.vertices = points;
    return hull;
  }

  std::vector<Face> faces;
  std::vector<int> alive;  // ids of the faces alive, ascending (dead ones dropped as met)
  std::unordered_map<std::uint64_t, int> edge_face;  // directed edge -> face holding it
  const Vec3 interior = 0.25 * (points[i0] + points[i1] + points[i2] + points[i3]);
  const auto addFace = [&](int a, int b, int c) {
    Face f;
    f.v = {a, b, c};
    f.normal = (points[b] - points[a]).cross(points[c] - points[a]);
    const double len = f.normal.norm();
    f.normal = len > 0 ? Vec3(f.normal / len) : Vec3::Zero();
    f.offset = f.normal.dot(points[a]);
    const int id = static_cast<int>(faces.size());
    faces.push_back(f);
    alive.push_back(id);
    edge_face[edgeKey(a, b)] = id;
    edge_face[edgeKey(b, c)] = id;
    edge_face[edgeKey(c, a)] = id;
  };
  const auto addOriented = [&](int a, int b, int c) {
    const Vec3 nrm = (points[b] - points[a]).cross(points[c] - points[a]);
    if (nrm.dot(interior - points[a]) > 0) std::swap(b, c);
    addFace(a, b, c);
  };
  addOriented(i0, i1, i2);
  addOriented(i0, i1, i3);
  addOriented(i0, i2, i3);
  addOriented(i1, i2, i3);

  std::vector<int> visible, stack;
  std::vector<char> seen;
  for (int p = 0; p < n; ++p) {
    if (p == i0 || p == i1 || p == i2 || p == i3) continue;
    const Vec3& x = points[p];
    // The face seeing x most; none above eps means x is inside (or on) the hull.
    // Faces in ascending id order, as a scan of all faces would meet them (same ties).
    int start = -1;
    double top = eps;
    std::size_t kept = 0;
    for (const int f : alive) {
      if (!faces[f].alive) continue;
      alive[kept++] = f;
      if (double d = faces[f].normal.dot(x) - faces[f].offset; d > top) top = d, start = f;
    }
    alive.resize(kept);
    if (start < 0) continue;
    // Flood the visible region from there, so it stays connected whatever the round-off.
    seen.assign(faces.size(), 0);
    visible.clear();
    stack.assign(1, start);
    seen[start] = 1;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      visible.push_back(f);
      for (int e = 0; e < 3; ++e) {
        const int a = faces[f].v[e], b = faces[f].v[(e + 1) % 3];
        const auto it = edge_face.find(edgeKey(b, a));
        if (it == edge_face.end()) continue;
        const int g = it->second;
        if (seen[g] || !faces[g].alive) continue;
        if (faces[g].normal.dot(x) - faces[g].offset > eps) {
          seen[g] = 1;
          stack.push_back(g);
        }
      }
    }
    // Horizon: edges of visible faces whose neighbour is not visible.
    std::vector<std::pair<int, int>> horizon;
    for (int f : visible)
      for (int e = 0; e < 3; ++e) {
        const int a = faces[f].v[e], b = faces[f].v[(e + 1) % 3];
        const auto it = edge_face.find(edgeKey(b, a));
        if (it == edge_face.end() || !seen[it->second]) horizon.emplace_back(a, b);
      }
    for (int f : visible) {
      faces[f].alive = false;
      for (int e = 0; e < 3; ++e) {
        const auto it = edge_face.find(edgeKey(faces[f].v[e], faces[f].v[(e + 1) % 3]));
        if (it != edge_face.end() && it->second == f) edge_face.erase(it);
      }
    }
    for (const auto& [a, b] : horizon) addFace(a, b, p);
  }

  std::vector<int> remap(points.size(), -1);
  for (const Face& f : faces) {
    if (!f.alive) continue;
    std::array<int, 3> t{};
    for (int e = 0; e < 3; ++e) {
      int& r = remap[static_cast<std::size_t>(f.v[e])];
      if (r < 0) {
        r = static_cast<int>(hull.vertices.size());
        hull.vertices.push_back(points[static_cast<std::size_t>(f.v[e])]);
      }
      t[e] = r;
    }
    hull.triangles.push_back(t);
  }
  return hull;
}

double volume(const ConvexHull& hull) {
  if (hull.triangles.empty()) return 0.0;
  Vec3 o = Vec3::Zero();
  for (const Vec3& v : hull.vertices) o += v;
  o /= static_cast<double>(hull.vertices.size());
  double v6 = 0.0;
  for (const auto& t : hull.triangles) {
    const Vec3 a = hull.vertices[t[0]] - o, b = hull.vertices[t[1]] - o,
               c = hull.vertices[t[2]] - o;
    v6 += a.dot(b.cross(c));
  }
  return v6 / 6.0;
}

std::vector<Vec3> clipHull(const ConvexHull& hull, const Vec3& normal, double offset) {
  std::vector<Vec3> out;
  std::vector<double> side(hull.vertices.size());
  for (std::size_t i = 0; i < hull.vertices.size(); ++i) {
    side[i] = normal.dot(hull.vertices[i]) - offset;
    if (side[i] <= 0) out.push_back(hull.vertices[i]);
  }
  if (out.empty()) return out;
  for (const auto& t : hull.triangles)
    for (int e = 0; e < 3; ++e) {
      const int a = t[e], b = t[(e + 1) % 3];
      if (a > b) continue;  // each edge is in two triangles, once in each direction
      const double sa = side[a], sb = side[b];
      if ((sa < 0 && sb > 0) || (sa > 0 && sb < 0)) {
        const double w = sa / (sa - sb);
        out.push_back(hull.vertices[a] + w * (hull.vertices[b] - hull.vertices[a]));
      }
    }
  return out;
}

namespace {

struct Ball {
  Vec3 center = Vec3::Zero();
  double radius = 0.0;
};

bool outside(const Ball& b, const Vec3& p) {
  return (p - b.center).norm() > b.radius * (1.0 + 1e-12) + 1e-300;
}

Ball ballFrom2(const Vec3& a, const Vec3& b) { return {0.5 * (a + b), 0.5 * (a - b).norm()}; }

// The smallest ball with a, b, c on its boundary (centre in their plane); for (nearly)
// collinear points, the ball on the farthest pair.
Ball ballFrom3(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, n = ab.cross(ac);
  const double n2 = n.squaredNorm();
  if (n2 <= 1e-24 * std::max(ab.squaredNorm(), ac.squaredNorm()) *
                std::max(ab.squaredNorm(), ac.squaredNorm())) {
    Ball best = ballFrom2(a, b);
    for (const Ball& cand : {ballFrom2(a, c), ballFrom2(b, c)})
      if (cand.radius > best.radius) best = cand;
    return best;
  }
  const Vec3 off = (ac.squaredNorm() * n.cross(ab) + ab.squaredNorm() * ac.cross(n)) / (2.0 * n2);
  return {a + off, off.norm()};
}

// The ball through four points; for (nearly) coplanar points, the smallest of the
// three-point balls that holds the fourth point.
Ball ballFrom4(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  Mat3 A;
  A.row(0) = 2.0 * (b - a);
  A.row(1) = 2.0 * (c - a);
  A.row(2) = 2.0 * (d - a);
  const Vec3 rhs((b - a).squaredNorm(), (c - a).squaredNorm(), (d - a).squaredNorm());
  const double scale = std::max({(b - a).norm(), (c - a).norm(), (d - a).norm()});
  if (std::abs(A.determinant()) > 1e-12 * std::pow(2.0 * scale, 3)) {
    const Vec3 off = A.partialPivLu().solve(rhs);
    return {a + off, off.norm()};
  }
  const std::array<Vec3, 4> p{a, b, c, d};
  Ball best{a, -1.0};
  Ball largest{a, -1.0};
  for (int skip = 0; skip < 4; ++skip) {
    std::array<Vec3, 3> q;
    for (int i = 0, k = 0; i < 4; ++i)
      if (i != skip) q[k++] = p[i];
    const Ball cand = ballFrom3(q[0], q[1], q[2]);
    if (cand.radius > largest.radius) largest = cand;
    if (!outside(cand, p[skip]) && (best.radius < 0 || cand.radius < best.radius)) best = cand;
  }
  return best.radius >= 0 ? best : largest;
}

}  // namespace

Sphere fitSphere(const std::vector<Vec3>& points) {
  MBM_ASSERT(!points.empty());
  // Only hull vertices can touch the sphere; fewer points make Welzl's loops cheaper.
  ConvexHull hull = convexHull(points);
  std::vector<Vec3> pts = std::move(hull.vertices);
  shuffleFixed(pts, 0xba11u);
  Ball ball{pts[0], 0.0};
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (!outside(ball, pts[i])) continue;
    ball = {pts[i], 0.0};
    for (std::size_t j = 0; j < i; ++j) {
      if (!outside(ball, pts[j])) continue;
      ball = ballFrom2(pts[i], pts[j]);
      for (std::size_t k = 0; k < j; ++k) {
        if (!outside(ball, pts[k])) continue;
        ball = ballFrom3(pts[i], pts[j], pts[k]);
        for (std::size_t l = 0; l < k; ++l)
          if (outside(ball, pts[l])) ball = ballFrom4(pts[i], pts[j], pts[k], pts[l]);
      }
    }
  }
  return encloseSphere(points, ball.center);
}

}  // namespace mbm
