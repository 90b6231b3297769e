// Convex hull (qhull) and the smallest enclosing sphere (Welzl).
#include "fit_detail.h"

#include <mbm/error.h>
#include <mbm/primitive_fit.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <unordered_map>

extern "C" {
#include <libqhull_r/qhull_ra.h>
}

namespace mbm {

using namespace fit_detail;

ConvexHull convexHull(const std::vector<Vec3>& points) {
  // qhull (libqhull_r, reentrant: one qhT per call), triangulated output ("Qt"): each
  // facet a triangle of input points. Flat, collinear and tiny sets have no volume: qhull
  // refuses them, and they are returned as all their points without triangles.
  ConvexHull hull;
  if (points.empty()) return hull;
  if (points.size() < 4) {
    hull.vertices = points;
    return hull;
  }
  std::vector<coordT> coords(3 * points.size());
  for (std::size_t i = 0; i < points.size(); ++i)
    for (int k = 0; k < 3; ++k) coords[3 * i + static_cast<std::size_t>(k)] = points[i][k];
  auto qh = std::make_unique<qhT>();
  std::FILE* devnull = std::fopen("/dev/null", "w");  // qhull's messages: the error code is enough
  qh_zero(qh.get(), devnull);
  char flags[] = "qhull Qt";
  const int status = qh_new_qhull(qh.get(), 3, static_cast<int>(points.size()), coords.data(), False, flags, nullptr,
                                  devnull);
  if (status == 0) {
    std::unordered_map<int, int> index;  // input point -> hull vertex
    auto vertexOf = [&](const vertexT* v) {
      const int id = qh_pointid(qh.get(), v->point);
      auto [it, added] = index.emplace(id, static_cast<int>(hull.vertices.size()));
      if (added) hull.vertices.push_back(points[static_cast<std::size_t>(id)]);
      return it->second;
    };
    for (facetT* facet = qh->facet_list; facet && facet->next; facet = facet->next) {
      std::array<int, 3> t{};
      int k = 0;
      void** vp = facet->vertices ? &facet->vertices->e[0].p : nullptr;
      for (; vp && *vp && k < 3; ++vp) t[static_cast<std::size_t>(k++)] = vertexOf(static_cast<const vertexT*>(*vp));
      if (k != 3) continue;
      // Counter-clockwise seen from outside: along the facet's outward normal.
      const Vec3& p0 = hull.vertices[static_cast<std::size_t>(t[0])];
      const Vec3 n = (hull.vertices[static_cast<std::size_t>(t[1])] - p0).cross(hull.vertices[static_cast<std::size_t>(t[2])] - p0);
      if (n.dot(Vec3(facet->normal[0], facet->normal[1], facet->normal[2])) < 0) std::swap(t[1], t[2]);
      hull.triangles.push_back(t);
    }
  }
  qh_freeqhull(qh.get(), !qh_ALL);
  int curlong = 0, totlong = 0;
  qh_memfreeshort(qh.get(), &curlong, &totlong);
  if (devnull) std::fclose(devnull);
  if (status != 0 || hull.triangles.size() < 4) {
    hull.vertices = points;
    hull.triangles.clear();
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
