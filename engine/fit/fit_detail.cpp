#include "fit_detail.h"

#include <mbm/error.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace mbm::fit_detail {

namespace {

Circle circleFrom2(const Vec2& a, const Vec2& b) {
  return {0.5 * (a + b), 0.5 * (a - b).norm()};
}

// The circle through three points; for (nearly) collinear points, the circle on the
// farthest pair (then it still contains the third).
Circle circleFrom3(const Vec2& a, const Vec2& b, const Vec2& c) {
  const Vec2 ab = b - a, ac = c - a;
  const double d = 2.0 * (ab.x() * ac.y() - ab.y() * ac.x());
  const double scale = std::max(ab.squaredNorm(), ac.squaredNorm());
  if (std::abs(d) <= 1e-14 * scale) {
    Circle best = circleFrom2(a, b);
    for (const Circle& cand : {circleFrom2(a, c), circleFrom2(b, c)})
      if (cand.radius > best.radius) best = cand;
    return best;
  }
  const double ab2 = ab.squaredNorm(), ac2 = ac.squaredNorm();
  const Vec2 off((ac.y() * ab2 - ab.y() * ac2) / d, (ab.x() * ac2 - ac.x() * ab2) / d);
  return {a + off, off.norm()};
}

bool outside(const Circle& c, const Vec2& p) {
  return (p - c.center).norm() > c.radius * (1.0 + 1e-12) + 1e-300;
}

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

}  // namespace

Circle minEnclosingCircle(std::vector<Vec2> points) {
  MBM_ASSERT(!points.empty());
  shuffleFixed(points, 0x5eed2du);
  Circle c{points[0], 0.0};
  for (std::size_t i = 1; i < points.size(); ++i) {
    if (!outside(c, points[i])) continue;
    c = {points[i], 0.0};
    for (std::size_t j = 0; j < i; ++j) {
      if (!outside(c, points[j])) continue;
      c = circleFrom2(points[i], points[j]);
      for (std::size_t k = 0; k < j; ++k)
        if (outside(c, points[k])) c = circleFrom3(points[i], points[j], points[k]);
    }
  }
  double r = 0.0;
  for (const Vec2& p : points) r = std::max(r, (p - c.center).norm());
  c.radius = r;
  return c;
}

std::vector<Vec2> convexHull2D(std::vector<Vec2> points) {
  std::sort(points.begin(), points.end(), [](const Vec2& a, const Vec2& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  points.erase(std::unique(points.begin(), points.end()), points.end());
  if (points.size() < 3) return points;
  std::vector<Vec2> hull(2 * points.size());
  std::size_t k = 0;
  for (const Vec2& p : points) {  // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0) --k;
    hull[k++] = p;
  }
  for (std::size_t i = points.size() - 1, t = k + 1; i-- > 0;) {  // upper hull
    while (k >= t && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

Rect minAreaRect(const std::vector<Vec2>& hull) {
  Rect best{Vec2::UnitX(), std::numeric_limits<double>::infinity()};
  if (hull.size() < 3) {  // a point or a segment: zero area, aligned with the segment
    best.area = 0.0;
    if (hull.size() == 2 && (hull[1] - hull[0]).norm() > 0)
      best.u = (hull[1] - hull[0]).normalized();
    return best;
  }
  const std::size_t n = hull.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2 edge = hull[(i + 1) % n] - hull[i];
    const double len = edge.norm();
    if (len <= 0) continue;
    const Vec2 u = edge / len, v(-u.y(), u.x());
    double umin = std::numeric_limits<double>::infinity(), umax = -umin;
    double vmin = umin, vmax = -umin;
    for (const Vec2& p : hull) {
      const double a = p.dot(u), b = p.dot(v);
      umin = std::min(umin, a);
      umax = std::max(umax, a);
      vmin = std::min(vmin, b);
      vmax = std::max(vmax, b);
    }
    const double area = (umax - umin) * (vmax - vmin);
    if (area < best.area) best = {u, area};
  }
  return best;
}

void tangentBasis(const Vec3& d, Vec3& e1, Vec3& e2) {
  // Start from the coordinate axis least aligned with d.
  Vec3 helper = Vec3::UnitX();
  if (std::abs(d.y()) < std::abs(d.x()) && std::abs(d.y()) <= std::abs(d.z()))
    helper = Vec3::UnitY();
  else if (std::abs(d.z()) < std::abs(d.x()) && std::abs(d.z()) < std::abs(d.y()))
    helper = Vec3::UnitZ();
  e1 = (helper - helper.dot(d) * d).normalized();
  e2 = d.cross(e1);
}

Vec3 canonicalAxis(const Vec3& d) {
  Eigen::Index i = 0;
  d.cwiseAbs().maxCoeff(&i);
  return d[i] < 0 ? Vec3(-d) : d;
}

Mat3 rotationWithZ(const Vec3& d) {
  return Quat::FromTwoVectors(Vec3::UnitZ(), d.normalized()).toRotationMatrix();
}

double minimize1D(const std::function<double(double)>& f, double lo, double hi, int grid,
                  double rel_tol) {
  if (!(hi > lo)) return lo;
  const int kGrid = std::max(1, grid);
  double best_x = lo, best_f = f(lo);
  int best_i = 0;
  for (int i = 1; i <= kGrid; ++i) {
    const double x = lo + (hi - lo) * i / kGrid;
    const double fx = f(x);
    if (fx < best_f) best_f = fx, best_x = x, best_i = i;
  }
  double a = lo + (hi - lo) * std::max(0, best_i - 1) / kGrid;
  double b = lo + (hi - lo) * std::min(kGrid, best_i + 1) / kGrid;
  const double g = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = b - g * (b - a), x2 = a + g * (b - a);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 100 && b - a > rel_tol * (hi - lo); ++it) {
    if (f1 < f2) {
      b = x2, x2 = x1, f2 = f1;
      x1 = b - g * (b - a), f1 = f(x1);
    } else {
      a = x1, x1 = x2, f1 = f2;
      x2 = a + g * (b - a), f2 = f(x2);
    }
  }
  const double x = f1 < f2 ? x1 : x2;
  return std::min(f1, f2) < best_f ? x : best_x;
}

Mat3 principalAxes(const std::vector<Vec3>& points, Vec3* centroid) {
  Vec3 mean = Vec3::Zero();
  for (const Vec3& p : points) mean += p;
  mean /= static_cast<double>(std::max<std::size_t>(1, points.size()));
  Mat3 cov = Mat3::Zero();
  for (const Vec3& p : points) cov += (p - mean) * (p - mean).transpose();
  if (centroid) *centroid = mean;
  Eigen::SelfAdjointEigenSolver<Mat3> solver(cov);
  Mat3 axes = solver.eigenvectors();  // increasing eigenvalues
  Mat3 out;
  out << axes.col(2), axes.col(1), axes.col(0);
  return out;
}

double pointSetScale(const std::vector<Vec3>& points) {
  if (points.empty()) return 1e-300;
  Vec3 lo = points[0], hi = points[0];
  for (const Vec3& p : points) lo = lo.cwiseMin(p), hi = hi.cwiseMax(p);
  const Vec3 mid = 0.5 * (lo + hi);
  double s = 0.0;
  for (const Vec3& p : points) s = std::max(s, (p - mid).norm());
  return std::max(s, 1e-300);
}

std::vector<Vec3> surfaceSamples(const Primitive& p, int n) {
  std::vector<Vec3> out;
  std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Box>) {
          for (int f = 0; f < 6; ++f)
            for (int i = 0; i <= n; ++i)
              for (int j = 0; j <= n; ++j) {
                Vec3 q;
                const int a = f / 2;
                q[a] = (f % 2 ? 0.5 : -0.5) * s.size[a];
                q[(a + 1) % 3] = (static_cast<double>(i) / n - 0.5) * s.size[(a + 1) % 3];
                q[(a + 2) % 3] = (static_cast<double>(j) / n - 0.5) * s.size[(a + 2) % 3];
                out.push_back(s.pose * q);
              }
        } else {
          double r = 0, half = 0;
          bool caps = false;
          if constexpr (std::is_same_v<T, Sphere>) r = s.radius;
          else if constexpr (std::is_same_v<T, Capsule>) {
            r = s.radius;
            half = s.length / 2;
            caps = true;
          } else {
            r = s.radius;
            half = s.length / 2;
          }
          for (int i = 0; i <= n; ++i)
            for (int j = 0; j < 2 * n; ++j) {
              const double ph = std::numbers::pi * j / n;
              const Vec3 ring(r * std::cos(ph), r * std::sin(ph), 0);
              if constexpr (std::is_same_v<T, Sphere>) {
                const double th = std::numbers::pi * i / n;
                out.push_back(s.pose * Vec3(r * std::sin(th) * std::cos(ph), r * std::sin(th) * std::sin(ph), r * std::cos(th)));
              } else {
                out.push_back(s.pose * (ring + Vec3(0, 0, -half + 2 * half * i / n)));  // the side
                if (caps) {
                  const double th = std::numbers::pi / 2 * i / n;  // hemispheres
                  const Vec3 d(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th));
                  out.push_back(s.pose * (Vec3(0, 0, half) + r * d));
                  out.push_back(s.pose * (Vec3(0, 0, -half) - r * d));
                } else {
                  out.push_back(s.pose * Vec3(ring.x() * i / n, ring.y() * i / n, half));  // the discs
                  out.push_back(s.pose * Vec3(ring.x() * i / n, ring.y() * i / n, -half));
                }
              }
            }
        }
      },
      p);
  return out;
}

HullPlanes::HullPlanes(const ConvexHull& hull) {
  for (const auto& t : hull.triangles) {
    const Vec3& a = hull.vertices[static_cast<std::size_t>(t[0])];
    const Vec3 n = (hull.vertices[static_cast<std::size_t>(t[1])] - a).cross(hull.vertices[static_cast<std::size_t>(t[2])] - a);
    const double len = n.norm();
    if (len < 1e-15) continue;
    points_.push_back(a);
    normals_.push_back(n);
    lengths_.push_back(len);
  }
}

double HullPlanes::distance(const Vec3& p) const {
  double d = 0.0;
  for (std::size_t i = 0; i < normals_.size(); ++i) d = std::max(d, normals_[i].dot(p - points_[i]) / lengths_[i]);
  return d;
}

}  // namespace mbm::fit_detail
