#include "core_spheres.h"

#include "model_cache.h"
#include "shapes.h"

#include <mbm/primitive_fit.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace mbm::detail {

namespace {

// Radii are shrunk by this (and relatively by 1e-9) against rounding: a core sphere must lie
// inside its geometry.
constexpr double kShrink = 1e-7;

struct Plane {
  Vec3 n;  // outward unit normal
  double d = 0.0;  // n . x <= d inside
};

double depth(const std::vector<Plane>& planes, const Vec3& c) {
  double m = std::numeric_limits<double>::infinity();
  for (const Plane& p : planes) m = std::min(m, p.d - p.n.dot(c));
  return m;
}

// Up to three spheres inside the convex hull of `points`: the deepest point (a grid, then a
// pattern search), then the grid points farthest from the spheres chosen that are at least
// 0.6 of the first radius deep.
std::vector<CoreSphere> hullCores(const std::vector<Vec3>& points) {
  std::vector<CoreSphere> out;
  if (points.size() < 4) return out;
  const ConvexHull hull = convexHull(points);
  if (hull.triangles.empty()) return out;
  Vec3 centroid = Vec3::Zero();
  for (const Vec3& v : hull.vertices) centroid += v;
  centroid /= static_cast<double>(hull.vertices.size());
  std::vector<Plane> planes;
  for (const auto& t : hull.triangles) {
    const Vec3& a = hull.vertices[static_cast<std::size_t>(t[0])];
    Vec3 n = (hull.vertices[static_cast<std::size_t>(t[1])] - a).cross(hull.vertices[static_cast<std::size_t>(t[2])] - a);
    if (n.norm() < 1e-15) continue;
    n.normalize();
    double d = n.dot(a);
    if (n.dot(centroid) > d) {
      n = -n;
      d = -d;
    }
    planes.push_back({n, d});
  }
  if (planes.size() < 4) return out;
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vec3& v : hull.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  constexpr int kGrid = 9;
  std::vector<std::pair<Vec3, double>> grid;
  for (int i = 0; i < kGrid; ++i)
    for (int j = 0; j < kGrid; ++j)
      for (int k = 0; k < kGrid; ++k) {
        const Vec3 t((i + 0.5) / kGrid, (j + 0.5) / kGrid, (k + 0.5) / kGrid);
        const Vec3 c = lo + t.cwiseProduct(hi - lo);
        const double r = depth(planes, c);
        if (r > 0) grid.emplace_back(c, r);
      }
  if (grid.empty()) return out;
  auto best = *std::max_element(grid.begin(), grid.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
  Vec3 c = best.first;
  double r = best.second;
  for (double step = 0.25 * (hi - lo).minCoeff(); step > 1e-5;) {
    bool moved = false;
    for (int axis = 0; axis < 3 && !moved; ++axis)
      for (double sign : {-1.0, 1.0}) {
        Vec3 x = c;
        x[axis] += sign * step;
        const double rx = depth(planes, x);
        if (rx > r) {
          c = x;
          r = rx;
          moved = true;
          break;
        }
      }
    if (!moved) step *= 0.5;
  }
  out.push_back({c, r});
  for (int extra = 0; extra < 2; ++extra) {
    double far = 0.0;
    const std::pair<Vec3, double>* pick = nullptr;
    for (const auto& g : grid) {
      if (g.second < 0.6 * out.front().radius) continue;
      double near = std::numeric_limits<double>::infinity();
      for (const CoreSphere& s : out) near = std::min(near, (g.first - s.centre).norm() - s.radius);
      if (near > far) {
        far = near;
        pick = &g;
      }
    }
    if (!pick) break;
    out.push_back({pick->first, pick->second});
  }
  return out;
}

}  // namespace

std::vector<CoreSphere> coreSpheres(const Geom& g) {
  std::vector<CoreSphere> local;  // in the geometry's frame
  auto along = [&](int axis, double half, double r) {  // spheres of radius r on an axis of half-length half
    Vec3 e = Vec3::Zero();
    e[axis] = 1.0;
    local.push_back({Vec3::Zero(), r});
    if (half > 1e-9) {
      local.push_back({half * e, r});
      local.push_back({-half * e, r});
    }
  };
  if (g.kind == Geom::Kind::Convex) {
    switch (g.primitive) {
      case Geom::Primitive::Sphere:
        local.push_back({Vec3::Zero(), g.radius});
        break;
      case Geom::Primitive::Capsule:
        along(2, g.half_length, g.radius);
        break;
      case Geom::Primitive::Cylinder: {
        const double r = std::min(g.radius, g.half_length);
        along(2, g.half_length - r, r);
        break;
      }
      case Geom::Primitive::Box: {
        int a = 0;
        for (int k = 1; k < 3; ++k)
          if (g.half[k] > g.half[a]) a = k;
        const double r = std::min(g.half[(a + 1) % 3], g.half[(a + 2) % 3]);
        along(a, g.half[a] - r, r);
        break;
      }
      case Geom::Primitive::None:
        local = hullCores(hullVertices(g));
        break;
    }
  }
  std::vector<CoreSphere> out;
  for (const CoreSphere& s : local) {
    const double r = s.radius * (1 - 1e-9) - kShrink;
    if (r > 0) out.push_back({g.local * s.centre, r});
  }
  return out;
}

std::shared_ptr<const std::vector<CoreSphere>> linkCoreSpheres(const RobotModelPtr& model, int link,
                                                              const std::vector<const Geom*>& geoms) {
  static ModelCache<int, std::vector<CoreSphere>> cache;
  return cache.get(model, link, [&] {
    auto all = std::make_shared<std::vector<CoreSphere>>();
    for (const Geom* g : geoms)
      for (const CoreSphere& s : coreSpheres(*g)) all->push_back(s);
    return all;
  });
}

}  // namespace mbm::detail
