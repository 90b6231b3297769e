// Internal helpers of the primitive fitting: planar geometry, frames, 1-D minimisation.
#pragma once

#include <mbm/math.h>
#include <mbm/primitive_fit.h>

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <random>
#include <vector>

namespace mbm::fit_detail {

using Vec2 = Eigen::Vector2d;

/// Fisher-Yates shuffle driven by std::mt19937, whose output (unlike std::shuffle's use of
/// it) is fixed by the standard: the same input gives the same order on every platform.
template <class T>
void shuffleFixed(std::vector<T>& v, std::uint32_t seed) {
  std::mt19937 rng(seed);
  for (std::size_t i = v.size(); i > 1; --i) {
    const std::size_t j = rng() % i;
    std::swap(v[i - 1], v[j]);
  }
}

struct Circle {
  Vec2 center = Vec2::Zero();
  double radius = 0.0;
};

/// Smallest enclosing circle (Welzl, iterative); the radius is the exact maximum distance
/// from the returned centre. `points` must not be empty.
Circle minEnclosingCircle(std::vector<Vec2> points);

/// Convex hull of planar points, counter-clockwise, without collinear points.
std::vector<Vec2> convexHull2D(std::vector<Vec2> points);

/// Minimum-area enclosing rectangle of a convex polygon: unit edge direction `u` (the
/// rectangle's first axis) and its area.
struct Rect {
  Vec2 u = Vec2::UnitX();
  double area = 0.0;
};
Rect minAreaRect(const std::vector<Vec2>& hull);

/// Two unit vectors completing `d` (unit) to a right-handed orthonormal basis (e1, e2, d).
void tangentBasis(const Vec3& d, Vec3& e1, Vec3& e2);

/// `d` flipped so that its largest-magnitude component is positive (capsule and cylinder
/// axes have no sign; this makes written frames readable).
Vec3 canonicalAxis(const Vec3& d);

/// The rotation of smallest angle taking local z onto the unit vector `d`.
Mat3 rotationWithZ(const Vec3& d);

/// Argument minimising f over [lo, hi]: a grid of `grid` intervals, then golden-section
/// search around the best grid point until the bracket is below rel_tol * (hi - lo)
/// (f need not be unimodal over the whole interval).
double minimize1D(const std::function<double(double)>& f, double lo, double hi, int grid = 16,
                  double rel_tol = 1e-10);

/// Principal axes of the points (columns, by decreasing variance) and their centroid.
Mat3 principalAxes(const std::vector<Vec3>& points, Vec3* centroid = nullptr);

/// Largest distance between points and their bounding-box centre; at least 1e-300.
double pointSetScale(const std::vector<Vec3>& points);

/// fitCylinderAlong(), fitCapsuleAlong() and fitBoxAlong() for points that are the vertices
/// of their convex hull already (they skip computing it).
Cylinder cylinderAlongHull(const std::vector<Vec3>& hull, const Vec3& axis);
Capsule capsuleAlongHull(const std::vector<Vec3>& hull, const Vec3& axis);
Box boxAlongHull(const std::vector<Vec3>& hull, const Vec3& axis);

/// Points on a primitive's surface (in its points' frame): a grid of about n by n per face
/// or per side and cap.
std::vector<Vec3> surfaceSamples(const Primitive& p, int n = 24);

/// The face planes of a convex hull, computed once for many distance queries.
class HullPlanes {
 public:
  explicit HullPlanes(const ConvexHull& hull);
  /// Distance from p to the hull, from outside (0 inside): the largest signed distance to its
  /// face planes (exact where the nearest feature is a face, a lower bound otherwise).
  double distance(const Vec3& p) const;

 private:
  std::vector<Vec3> points_, normals_;  // a vertex of each face, its unnormalised normal
  std::vector<double> lengths_;         // the normal's length
};

/// Relative padding added to fitted dimensions against floating-point round-off.
inline constexpr double kRoundOffPad = 1e-12;

}  // namespace mbm::fit_detail
