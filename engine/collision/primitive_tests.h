// Internal: exact distance and overlap tests between primitive shapes, for the culling of the
// general pair walk and the primitive fast path (primitive_path.h). Header-only so that the
// fast path's inner loop inlines them; no allocation, no virtual calls.
#pragma once

#include "mesh_bvh.h"  // Obb, segmentSegmentDistanceSquared

#include <mbm/math.h>

#include <algorithm>
#include <cmath>

namespace mbm::detail {

/// Separating-axis test of two oriented boxes (Gottschalk et al., OBBTree): false when one of
/// the 15 axes separates them. Exact up to a slack of 1e-12 per axis (near-parallel edges).
/// Ra, Rb: the boxes' axes as columns; ha, hb: half extents.
inline bool boxesOverlap(const Vec3& ca, const Mat3& Ra, const Vec3& ha, const Vec3& cb, const Mat3& Rb,
                         const Vec3& hb) {
  // A's three face axes first, each with its row of R = Ra^T Rb only: most separated pairs
  // are told apart there, before the rest of R is computed.
  const Vec3 d = cb - ca;
  Mat3 R, AR;
  Vec3 t;
  for (int i = 0; i < 3; ++i) {
    t[i] = Ra.col(i).dot(d);
    for (int j = 0; j < 3; ++j) {
      R(i, j) = Ra.col(i).dot(Rb.col(j));
      AR(i, j) = std::abs(R(i, j)) + 1e-12;
    }
    if (std::abs(t[i]) > ha[i] + hb[0] * AR(i, 0) + hb[1] * AR(i, 1) + hb[2] * AR(i, 2)) return false;
  }
  for (int j = 0; j < 3; ++j)
    if (std::abs(t.dot(R.col(j))) > ha.dot(AR.col(j)) + hb[j]) return false;
  for (int i = 0; i < 3; ++i) {
    const int i1 = (i + 1) % 3, i2 = (i + 2) % 3;
    for (int j = 0; j < 3; ++j) {
      const int j1 = (j + 1) % 3, j2 = (j + 2) % 3;
      const double ra = ha[i1] * AR(i2, j) + ha[i2] * AR(i1, j);
      const double rb = hb[j1] * AR(i, j2) + hb[j2] * AR(i, j1);
      if (std::abs(t[i2] * R(i1, j) - t[i1] * R(i2, j)) > ra + rb) return false;
    }
  }
  return true;
}

inline bool obbOverlap(const Obb& a, const Obb& b) {
  return boxesOverlap(a.center, a.axes, a.half, b.center, b.axes, b.half);
}

/// Whether a sphere (centre c, radius r) reaches an axis-aligned box [lo, hi] (infinite
/// boxes always).
inline bool sphereReachesBox(const Vec3& c, double r, const Vec3& lo, const Vec3& hi) {
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double below = lo[k] - c[k], above = c[k] - hi[k];
    const double d = below > 0 ? below : (above > 0 ? above : 0.0);
    d2 += d * d;
  }
  return d2 <= r * r;
}

/// Squared distance from p to the axis-aligned box of half extents h centred at the origin
/// (0 inside).
inline double pointBoxDistanceSquared(const Vec3& p, const Vec3& h) {
  double d2 = 0.0;
  for (int k = 0; k < 3; ++k) {
    const double e = std::abs(p[k]) - h[k];
    if (e > 0) d2 += e * e;
  }
  return d2;
}

/// Squared distance from segment a-b to the axis-aligned box of half extents h centred at
/// the origin (0 when they meet). Exact: the squared distance along the segment,
/// f(t) = sum_k max(|a_k + t d_k| - h_k, 0)^2, is convex and piecewise quadratic, so its slope
/// is continuous, non-decreasing and linear between the (at most six) parameters where the
/// segment crosses a face plane; the minimum lies where the slope changes sign.
inline double segmentBoxDistanceSquared(const Vec3& a, const Vec3& b, const Vec3& h) {
  const Vec3 d = b - a;
  auto slope = [&](double t) {  // f'(t) / 2
    double g = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double x = a[k] + t * d[k];
      g += d[k] * (x - std::clamp(x, -h[k], h[k]));
    }
    return g;
  };
  double lo = 0.0, g_lo = slope(0.0);
  if (g_lo >= 0) return pointBoxDistanceSquared(a, h);
  double hi = 1.0, g_hi = slope(1.0);
  if (g_hi <= 0) return pointBoxDistanceSquared(b, h);
  // The slope is monotone: the minimum lies between the last crossing with a negative slope
  // and the first with a non-negative one (no sorting needed).
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0) continue;
    for (const double face : {-h[k], h[k]}) {
      const double t = (face - a[k]) / d[k];
      if (!(t > lo && t < hi)) continue;
      const double g = slope(t);
      if (g < 0) {
        lo = t;
        g_lo = g;
      } else {
        hi = t;
        g_hi = g;
      }
    }
  }
  const double t = lo + (hi - lo) * (g_lo / (g_lo - g_hi));
  return pointBoxDistanceSquared(a + t * d, h);
}

/// Signed distance from p to a cylinder of radius r and half length hl along z, centred at
/// the origin (negative inside). Plain square roots, not std::hypot (several times slower):
/// the distance grid evaluates it for every cell.
inline double pointCylinderDistance(const Vec3& p, double r, double hl) {
  const double dr = std::sqrt(p.x() * p.x() + p.y() * p.y()) - r, dz = std::abs(p.z()) - hl;
  const double er = std::max(dr, 0.0), ez = std::max(dz, 0.0);
  return std::sqrt(er * er + ez * ez) + std::min(std::max(dr, dz), 0.0);
}

}  // namespace mbm::detail
