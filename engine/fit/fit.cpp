// Enclosing capsules, cylinders and boxes: a search over axis directions, each direction
// scored by the smallest primitive along it, then exact dimensions from all points.
#include "fit_detail.h"

#include <mbm/error.h>
#include <mbm/primitive_fit.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace mbm {

using namespace fit_detail;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

using DirectionCost = std::function<double(const Vec3&)>;

// Start directions: principal axes, coordinate axes (meshes are often modelled along them),
// the normals of the largest hull faces (a face of a small box or a cylinder cap often lies
// on one) and a spread of directions over the half sphere.
std::vector<Vec3> candidateDirections(const std::vector<Vec3>& points, const ConvexHull& hull) {
  // Coordinate axes first: near-duplicates of them are dropped, which keeps them exact.
  std::vector<Vec3> dirs{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
  const Mat3 pca = principalAxes(points);
  for (int i = 0; i < 3; ++i) dirs.push_back(pca.col(i));
  std::vector<std::pair<double, Vec3>> faces;
  for (const auto& t : hull.triangles) {
    const Vec3 n = (hull.vertices[t[1]] - hull.vertices[t[0]])
                       .cross(hull.vertices[t[2]] - hull.vertices[t[0]]);
    if (n.norm() > 0) faces.emplace_back(n.norm(), n.normalized());
  }
  std::sort(faces.begin(), faces.end(),
            [](const auto& a, const auto& b) { return a.first > b.first; });
  for (std::size_t i = 0; i < faces.size() && i < 40; ++i) dirs.push_back(faces[i].second);
  constexpr int kSpread = 48;  // Fibonacci points on the upper half sphere
  const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
  for (int i = 0; i < kSpread; ++i) {
    const double z = 1.0 - (i + 0.5) / kSpread;
    const double r = std::sqrt(1.0 - z * z);
    dirs.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
  }
  // Directions and their opposites are the same axis; drop near-duplicates.
  std::vector<Vec3> unique;
  for (const Vec3& d : dirs) {
    const bool dup = std::any_of(unique.begin(), unique.end(), [&](const Vec3& u) {
      return std::abs(u.dot(d)) > std::cos(0.5 * std::numbers::pi / 180.0);
    });
    if (!dup) unique.push_back(d.normalized());
  }
  return unique;
}

// Pattern search on the sphere of directions: tilt by `step` towards 8 directions around
// the current one, take the first improvement, halve the step when none improves.
Vec3 refineDirection(const DirectionCost& cost, Vec3 d, double& f) {
  double step = 0.05;
  for (int iter = 0; iter < 2000 && step > 1e-5; ++iter) {
    Vec3 e1, e2;
    tangentBasis(d, e1, e2);
    bool improved = false;
    for (int k = 0; k < 8 && !improved; ++k) {
      const double a = k * std::numbers::pi / 4.0;
      const Vec3 t = std::cos(a) * e1 + std::sin(a) * e2;
      const Vec3 cand = (std::cos(step) * d + std::sin(step) * t).normalized();
      const double fc = cost(cand);
      if (fc < f * (1.0 - 1e-12)) d = cand, f = fc, improved = true;
    }
    if (!improved) step *= 0.5;
  }
  return d;
}

// The direction of least cost: score every candidate, refine the best few.
// `coarse` scores the candidates (it may be a cheaper estimate of `cost`).
Vec3 searchDirection(const std::vector<Vec3>& points, const ConvexHull& hull,
                     const DirectionCost& cost, const DirectionCost& coarse) {
  std::vector<std::pair<double, Vec3>> scored;
  for (const Vec3& d : candidateDirections(points, hull)) scored.emplace_back(coarse(d), d);
  std::stable_sort(scored.begin(), scored.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  constexpr std::size_t kRefined = 4;
  std::vector<Vec3> starts;
  for (const auto& scored_direction : scored) {
    const Vec3& d = scored_direction.second;  // not a structured binding: lambdas capture it (clang 14)
    if (starts.size() == kRefined) break;
    const bool near = std::any_of(starts.begin(), starts.end(), [&](const Vec3& s) {
      return std::abs(s.dot(d)) > std::cos(5.0 * std::numbers::pi / 180.0);
    });
    if (!near) starts.push_back(d);
  }
  Vec3 best = starts.front();
  double best_f = kInf;
  for (const Vec3& s : starts) {
    double f = cost(s);
    const Vec3 d = refineDirection(cost, s, f);
    if (f < best_f) best_f = f, best = d;
  }
  return best;
}

/// Points used for the search: the hull vertices (only they can touch a convex primitive).
struct SearchSet {
  ConvexHull hull;
  const std::vector<Vec3>& points() const { return hull.vertices; }
};

SearchSet searchSet(const std::vector<Vec3>& points) { return {convexHull(points)}; }

// ---- cylinder ----

struct AxisCircle {
  Vec3 center;  // on the axis, at mid-height
  double radius, length;
};

AxisCircle cylinderAlong(const std::vector<Vec3>& pts, const Vec3& d) {
  Vec3 e1, e2;
  tangentBasis(d, e1, e2);
  std::vector<Vec2> proj;
  proj.reserve(pts.size());
  double tmin = kInf, tmax = -kInf;
  for (const Vec3& p : pts) {
    proj.emplace_back(p.dot(e1), p.dot(e2));
    const double t = p.dot(d);
    tmin = std::min(tmin, t);
    tmax = std::max(tmax, t);
  }
  const Circle c = minEnclosingCircle(std::move(proj));
  return {c.center.x() * e1 + c.center.y() * e2 + 0.5 * (tmin + tmax) * d, c.radius,
          tmax - tmin};
}

Cylinder finishCylinder(const std::vector<Vec3>& points, const std::vector<Vec3>& pts,
                        const Vec3& d) {
  const Vec3 axis = canonicalAxis(d.normalized());
  const AxisCircle ac = cylinderAlong(pts, axis);
  Pose pose = Pose::Identity();
  pose.linear() = rotationWithZ(axis);
  pose.translation() = ac.center;
  return encloseCylinder(points, pose);
}

// ---- capsule ----

// Points relative to an axis line through c along d: parameter t along d and squared
// distance from the line.
struct AxisProjection {
  std::vector<double> t, rho2;
  double rho2_max = 0.0;
};

AxisProjection projectOnAxis(const std::vector<Vec3>& pts, const Vec3& d, const Vec3& c) {
  AxisProjection a;
  a.t.resize(pts.size());
  a.rho2.resize(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    const Vec3 w = pts[i] - c;
    a.t[i] = w.dot(d);
    a.rho2[i] = std::max(0.0, w.squaredNorm() - a.t[i] * a.t[i]);
    a.rho2_max = std::max(a.rho2_max, a.rho2[i]);
  }
  return a;
}

// The capsule on that axis line with radius max(r, largest distance from the line), whose
// segment is the shortest keeping every point within the radius: a <= t + s and
// b >= t - s for each point, s = sqrt(r^2 - rho^2). `mid` is the segment's midpoint
// parameter along d.
struct CapsuleEval {
  double volume, mid, length, radius;
};

CapsuleEval capsuleOn(const AxisProjection& a, double r) {
  r = std::max(r, std::sqrt(a.rho2_max));
  double lo = kInf, hi = -kInf;
  for (std::size_t i = 0; i < a.t.size(); ++i) {
    const double s = std::sqrt(std::max(0.0, r * r - a.rho2[i]));
    lo = std::min(lo, a.t[i] + s);
    hi = std::max(hi, a.t[i] - s);
  }
  const double length = std::max(0.0, hi - lo);
  const double vol = std::numbers::pi * r * r * length + 4.0 / 3.0 * std::numbers::pi * r * r * r;
  return {vol, 0.5 * (lo + hi), length, r};
}

CapsuleEval capsuleAt(const std::vector<Vec3>& pts, const Vec3& d, const Vec3& c, double r) {
  return capsuleOn(projectOnAxis(pts, d, c), r);
}

struct CapsuleState {
  Vec3 d, c;  // axis direction and a point on the axis line
  double r, volume;
};

// Best capsule along d with the axis through the centre of the projections' smallest
// enclosing circle, over the radius; `coarse` trades precision for speed when only
// comparing directions.
CapsuleState capsuleAlong(const std::vector<Vec3>& pts, const Vec3& d, bool coarse = false) {
  const AxisCircle ac = cylinderAlong(pts, d);
  const AxisProjection proj = projectOnAxis(pts, d, ac.center);
  const double r_lo = ac.radius;
  const double r_hi = std::sqrt(ac.radius * ac.radius + 0.25 * ac.length * ac.length);
  const double r = minimize1D([&](double r) { return capsuleOn(proj, r).volume; }, r_lo, r_hi,
                              coarse ? 8 : 16, coarse ? 1e-3 : 1e-10);
  return {d, ac.center, r, capsuleOn(proj, r).volume};
}

// Joint local refinement of direction (unless fixed), axis position and radius.
CapsuleState refineCapsule(const std::vector<Vec3>& pts, CapsuleState s, bool rotate,
                           double scale) {
  double step = 0.02;
  for (int iter = 0; iter < 5000 && step > 1e-7; ++iter) {
    Vec3 e1, e2;
    tangentBasis(s.d, e1, e2);
    bool improved = false;
    const auto tryMove = [&](const Vec3& d, const Vec3& c, double r) {
      if (improved || r < 0) return;
      const CapsuleEval e = capsuleAt(pts, d, c, r);
      if (e.volume < s.volume * (1.0 - 1e-12)) {
        // Keep the radius actually used (capsuleAt raises it to the largest axis distance).
        s = {d, c, e.radius, e.volume};
        improved = true;
      }
    };
    for (const Vec3& t : {e1, Vec3(-e1), e2, Vec3(-e2)}) {
      if (rotate) tryMove((std::cos(step) * s.d + std::sin(step) * t).normalized(), s.c, s.r);
      tryMove(s.d, s.c + step * scale * t, s.r);
    }
    tryMove(s.d, s.c, s.r + step * scale);
    tryMove(s.d, s.c, s.r - step * scale);
    if (!improved) step *= 0.5;
  }
  return s;
}

Capsule finishCapsule(const std::vector<Vec3>& points, const std::vector<Vec3>& pts,
                      const CapsuleState& s) {
  const CapsuleEval e = capsuleAt(pts, s.d, s.c, s.r);
  Pose pose = Pose::Identity();
  pose.linear() = rotationWithZ(canonicalAxis(s.d));
  pose.translation() = s.c + e.mid * s.d;
  return encloseCapsule(points, pose);
}

// ---- box ----

struct BoxFrame {
  Mat3 rotation;
  double volume;
};

BoxFrame boxAlong(const std::vector<Vec3>& pts, const Vec3& d) {
  Vec3 e1, e2;
  tangentBasis(d, e1, e2);
  std::vector<Vec2> proj;
  proj.reserve(pts.size());
  double tmin = kInf, tmax = -kInf;
  for (const Vec3& p : pts) {
    proj.emplace_back(p.dot(e1), p.dot(e2));
    tmin = std::min(tmin, p.dot(d));
    tmax = std::max(tmax, p.dot(d));
  }
  const Rect rect = minAreaRect(convexHull2D(std::move(proj)));
  Mat3 R;
  R.col(0) = (rect.u.x() * e1 + rect.u.y() * e2).normalized();
  R.col(2) = d;
  R.col(1) = d.cross(R.col(0));
  return {R, rect.area * (tmax - tmin)};
}

// Among the 24 relabelings of the box axes, the one closest to the identity: the same box,
// written with the smallest rotation.
Mat3 canonicalBoxRotation(const Mat3& R) {
  Mat3 best = R;
  double best_trace = -kInf;
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (const auto& perm : perms)
    for (int signs = 0; signs < 8; ++signs) {
      Mat3 P = Mat3::Zero();
      for (int i = 0; i < 3; ++i) P(perm[i], i) = (signs >> i & 1) ? -1.0 : 1.0;
      if (P.determinant() < 0) continue;
      const Mat3 cand = R * P;
      if (cand.trace() > best_trace + 1e-12) best_trace = cand.trace(), best = cand;
    }
  return best;
}

Box finishBox(const std::vector<Vec3>& points, const Mat3& rotation) {
  const Mat3 R = canonicalBoxRotation(rotation);
  Vec3 lo = Vec3::Constant(kInf), hi = Vec3::Constant(-kInf);
  for (const Vec3& p : points) {
    const Vec3 l = R.transpose() * p;
    lo = lo.cwiseMin(l);
    hi = hi.cwiseMax(l);
  }
  Pose pose = Pose::Identity();
  pose.linear() = R;
  pose.translation() = R * (0.5 * (lo + hi));
  return encloseBox(points, pose);
}

}  // namespace

namespace fit_detail {

Cylinder cylinderAlongHull(const std::vector<Vec3>& hull, const Vec3& axis) {
  MBM_ASSERT(!hull.empty() && axis.norm() > 0);
  return finishCylinder(hull, hull, axis.normalized());
}

Capsule capsuleAlongHull(const std::vector<Vec3>& hull, const Vec3& axis) {
  MBM_ASSERT(!hull.empty() && axis.norm() > 0);
  const CapsuleState s = refineCapsule(hull, capsuleAlong(hull, axis.normalized()), false, pointSetScale(hull));
  return finishCapsule(hull, hull, s);
}

Box boxAlongHull(const std::vector<Vec3>& hull, const Vec3& axis) {
  MBM_ASSERT(!hull.empty() && axis.norm() > 0);
  return finishBox(hull, boxAlong(hull, axis.normalized()).rotation);
}

}  // namespace fit_detail

Cylinder fitCylinder(const std::vector<Vec3>& points) {
  MBM_ASSERT(!points.empty());
  const SearchSet set = searchSet(points);
  const auto& pts = set.points();
  const DirectionCost cost = [&](const Vec3& d) {
    const AxisCircle ac = cylinderAlong(pts, d);
    return std::numbers::pi * ac.radius * ac.radius * ac.length;
  };
  const Vec3 d = searchDirection(pts, set.hull, cost, cost);
  return finishCylinder(points, pts, d);
}

Cylinder fitCylinderAlong(const std::vector<Vec3>& points, const Vec3& axis) {
  MBM_ASSERT(!points.empty() && axis.norm() > 0);
  const SearchSet set = searchSet(points);
  return finishCylinder(points, set.points(), axis.normalized());
}

Capsule fitCapsule(const std::vector<Vec3>& points) {
  MBM_ASSERT(!points.empty());
  const SearchSet set = searchSet(points);
  const auto& pts = set.points();
  const Vec3 d = searchDirection(
      pts, set.hull, [&](const Vec3& d) { return capsuleAlong(pts, d).volume; },
      [&](const Vec3& d) { return capsuleAlong(pts, d, true).volume; });
  const CapsuleState s = refineCapsule(pts, capsuleAlong(pts, d), true, pointSetScale(pts));
  return finishCapsule(points, pts, s);
}

Capsule fitCapsuleAlong(const std::vector<Vec3>& points, const Vec3& axis) {
  MBM_ASSERT(!points.empty() && axis.norm() > 0);
  const SearchSet set = searchSet(points);
  const auto& pts = set.points();
  const CapsuleState s =
      refineCapsule(pts, capsuleAlong(pts, axis.normalized()), false, pointSetScale(pts));
  return finishCapsule(points, pts, s);
}

Box fitBox(const std::vector<Vec3>& points) {
  MBM_ASSERT(!points.empty());
  const SearchSet set = searchSet(points);
  const auto& pts = set.points();
  const DirectionCost cost = [&](const Vec3& d) { return boxAlong(pts, d).volume; };
  const Vec3 d = searchDirection(pts, set.hull, cost, cost);
  return finishBox(points, boxAlong(pts, d).rotation);
}

Box fitBoxAlong(const std::vector<Vec3>& points, const Vec3& axis) {
  MBM_ASSERT(!points.empty() && axis.norm() > 0);
  const SearchSet set = searchSet(points);
  return finishBox(points, boxAlong(set.points(), axis.normalized()).rotation);
}

namespace {

// The axis of largest second moment of the solid hull (a cone's is its axis, whatever the
// density of the vertices on its base).
Vec3 solidPrincipalAxis(const ConvexHull& hull) {
  Vec3 o = Vec3::Zero();
  for (const Vec3& v : hull.vertices) o += v;
  o /= static_cast<double>(hull.vertices.size());
  double mass = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  for (const auto& t : hull.triangles) {
    // Tetrahedron (o, a, b, c) in coordinates relative to o.
    const Vec3 a = hull.vertices[t[0]] - o, b = hull.vertices[t[1]] - o,
               c = hull.vertices[t[2]] - o;
    const double v = a.dot(b.cross(c)) / 6.0;
    const Vec3 sum = a + b + c;
    mass += v;
    first += v * sum / 4.0;
    second += v / 20.0 *
              (a * a.transpose() + b * b.transpose() + c * c.transpose() + sum * sum.transpose());
  }
  if (!(mass > 0)) return principalAxes(hull.vertices).col(0);
  const Vec3 mean = first / mass;
  const Mat3 cov = second / mass - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Mat3> solver(cov);
  return solver.eigenvectors().col(2);
}

PrimitiveFit fitSingle(const std::vector<Vec3>& points, const FitOptions& o) {
  PrimitiveFit best;
  best.cost = kInf;
  const ConvexHull hull = o.weight.uniform() ? ConvexHull{} : convexHull(points);
  const auto consider = [&](const Primitive& p) {
    const double c = fitCost({p}, hull, o.weight);
    if (c < best.cost) best = {{p}, volume(p), c};
  };
  if (o.allow_sphere) consider(fitSphere(points));
  if (o.allow_capsule) consider(fitCapsule(points));
  if (o.allow_cylinder) consider(fitCylinder(points));
  if (o.allow_box) consider(fitBox(points));
  for (const Vec3& axis : o.preferred_axes) {
    if (o.allow_capsule) consider(fitCapsuleAlong(points, axis));
    if (o.allow_cylinder) consider(fitCylinderAlong(points, axis));
    if (o.allow_box) consider(fitBoxAlong(points, axis));
  }
  return best;
}

}  // namespace

PrimitiveFit fitBest(const std::vector<Vec3>& points, const FitOptions& options) {
  MBM_ASSERT(!points.empty());
  MBM_ASSERT(options.allow_sphere || options.allow_capsule || options.allow_cylinder ||
             options.allow_box);
  PrimitiveFit best = fitSingle(points, options);
  if (!options.allow_split || points.size() < 2) return best;

  const ConvexHull hull = convexHull(points);
  if (hull.triangles.empty()) return best;  // flat or collinear: no solid to split
  // Split across the solid's long axis (not the points' principal axis, which follows where
  // the points are dense) and across the long axis of the best single primitive.
  std::vector<Vec3> axes{solidPrincipalAxis(hull)};
  const Primitive& single = best.primitives[0];
  if (const auto* c = std::get_if<Capsule>(&single)) axes.push_back(c->pose.linear().col(2));
  if (const auto* c = std::get_if<Cylinder>(&single)) axes.push_back(c->pose.linear().col(2));
  if (const auto* b = std::get_if<Box>(&single)) {
    Eigen::Index i = 0;
    b->size.maxCoeff(&i);
    axes.push_back(b->pose.linear().col(i));
  }
  if (axes.size() == 2 && std::abs(axes[0].dot(axes[1])) > std::cos(0.01)) axes.pop_back();
  PrimitiveFit best_split;
  best_split.cost = kInf;
  for (const Vec3& axis : axes) {
    double tmin = kInf, tmax = -kInf;
    for (const Vec3& p : hull.vertices) {
      tmin = std::min(tmin, p.dot(axis));
      tmax = std::max(tmax, p.dot(axis));
    }
    for (const double f : options.split_fractions) {
      const double cut = tmin + f * (tmax - tmin);
      // Both pieces get the hull's cross-section at the cut, so together they hold the hull.
      const std::vector<Vec3> lower = clipHull(hull, axis, cut);
      const std::vector<Vec3> upper = clipHull(hull, -axis, -cut);
      if (lower.empty() || upper.empty()) continue;
      const PrimitiveFit a = fitSingle(lower, options), b = fitSingle(upper, options);
      const std::vector<Primitive> pieces{a.primitives[0], b.primitives[0]};
      const double cost = options.weight.uniform() ? a.cost + b.cost : fitCost(pieces, hull, options.weight);
      if (cost < best_split.cost) best_split = {pieces, a.volume + b.volume, cost};
    }
  }
  if (best_split.cost < options.split_gain * best.cost) return best_split;
  return best;
}

}  // namespace mbm
