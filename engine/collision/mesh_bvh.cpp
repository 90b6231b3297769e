#include "mesh_bvh.h"

#include <mbm/error.h>

#include <limits>
#include <numeric>

namespace mbm::detail {

namespace {

// A corner this close to a plane (m) counts as on it; see trianglesIntersect.
constexpr double kPlaneTolerance = 1e-12;
// A triangle whose edges make an angle with a sine below this is a segment (or a point).
constexpr double kDegenerateSine = 1e-12;

double sq(double x) { return x * x; }

bool degenerate(const Vec3& e1, const Vec3& e2, const Vec3& n) {
  return n.squaredNorm() <= sq(kDegenerateSine) * e1.squaredNorm() * e2.squaredNorm();
}

// Signed distances (times |n|) of three points to the plane through o with normal n, those
// within the tolerance set to 0. Returns false when all three lie strictly on one side.
bool planeSides(const Vec3& n, const Vec3& o, const Vec3* v, double* d) {
  const double tol2 = sq(kPlaneTolerance) * n.squaredNorm();
  for (int k = 0; k < 3; ++k) {
    d[k] = n.dot(v[k] - o);
    if (d[k] * d[k] <= tol2) d[k] = 0.0;
  }
  return !((d[0] > 0 && d[1] > 0 && d[2] > 0) || (d[0] < 0 && d[1] < 0 && d[2] < 0));
}

// ---- 2-D tests for coplanar triangles, in the plane that drops the axis `drop`.

struct P2 {
  double x, y;
};

double orient2(const P2& a, const P2& b, const P2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// c collinear with a-b: whether it lies within the segment.
bool withinSegment2(const P2& a, const P2& b, const P2& c) {
  return std::min(a.x, b.x) <= c.x && c.x <= std::max(a.x, b.x) && std::min(a.y, b.y) <= c.y &&
         c.y <= std::max(a.y, b.y);
}

bool segmentsIntersect2(const P2& a, const P2& b, const P2& c, const P2& d) {
  const double d1 = orient2(c, d, a), d2 = orient2(c, d, b);
  const double d3 = orient2(a, b, c), d4 = orient2(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  return (d1 == 0 && withinSegment2(c, d, a)) || (d2 == 0 && withinSegment2(c, d, b)) ||
         (d3 == 0 && withinSegment2(a, b, c)) || (d4 == 0 && withinSegment2(a, b, d));
}

bool insideTriangle2(const P2& p, const P2& a, const P2& b, const P2& c) {
  const double s0 = orient2(a, b, p), s1 = orient2(b, c, p), s2 = orient2(c, a, p);
  return (s0 >= 0 && s1 >= 0 && s2 >= 0) || (s0 <= 0 && s1 <= 0 && s2 <= 0);
}

// Whether polygons p (np = 2: a segment, 3: a triangle) and q (likewise), lying in the plane
// of normal n, meet: some edges cross, or one contains a corner of the other.
bool coplanarIntersect(const Vec3& n, const Vec3* p, int np, const Vec3* q, int nq) {
  const Vec3 an = n.cwiseAbs();
  const int drop = an.x() >= an.y() ? (an.x() >= an.z() ? 0 : 2) : (an.y() >= an.z() ? 1 : 2);
  const int i0 = drop == 0 ? 1 : 0, i1 = drop == 2 ? 1 : 2;
  P2 a[3], b[3];
  for (int k = 0; k < np; ++k) a[k] = {p[k][i0], p[k][i1]};
  for (int k = 0; k < nq; ++k) b[k] = {q[k][i0], q[k][i1]};
  const int ea = np == 3 ? 3 : 1, eb = nq == 3 ? 3 : 1;
  for (int i = 0; i < ea; ++i)
    for (int j = 0; j < eb; ++j)
      if (segmentsIntersect2(a[i], a[(i + 1) % np], b[j], b[(j + 1) % nq])) return true;
  if (nq == 3 && insideTriangle2(a[0], b[0], b[1], b[2])) return true;
  if (np == 3 && insideTriangle2(b[0], a[0], a[1], a[2])) return true;
  return false;
}

// Whether segment s0-s1 meets the non-degenerate triangle q of normal n.
bool segmentTriangleIntersect(const Vec3& s0, const Vec3& s1, const Vec3* q, const Vec3& n) {
  const double tol2 = sq(kPlaneTolerance) * n.squaredNorm();
  double d0 = n.dot(s0 - q[0]), d1 = n.dot(s1 - q[0]);
  if (d0 * d0 <= tol2) d0 = 0.0;
  if (d1 * d1 <= tol2) d1 = 0.0;
  if ((d0 > 0 && d1 > 0) || (d0 < 0 && d1 < 0)) return false;
  if (d0 == 0 && d1 == 0) {
    const Vec3 s[2] = {s0, s1};
    return coplanarIntersect(n, s, 2, q, 3);
  }
  const Vec3 x = d0 == 0 ? s0 : (d1 == 0 ? s1 : Vec3(s0 + (s1 - s0) * (d0 / (d0 - d1))));
  const double w0 = n.dot((q[1] - q[0]).cross(x - q[0]));
  const double w1 = n.dot((q[2] - q[1]).cross(x - q[1]));
  const double w2 = n.dot((q[0] - q[2]).cross(x - q[2]));
  return w0 >= 0 && w1 >= 0 && w2 >= 0;
}

// Triangles of which one or both are degenerate (segments or points): as their edges.
bool degenerateIntersect(const Vec3* p, const Vec3& np, bool p_degenerate, const Vec3* q,
                         const Vec3& nq, bool q_degenerate) {
  if (p_degenerate && q_degenerate) {
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        if (segmentSegmentDistanceSquared(p[i], p[(i + 1) % 3], q[j], q[(j + 1) % 3]) <=
            sq(kPlaneTolerance))
          return true;
    return false;
  }
  const Vec3* seg = p_degenerate ? p : q;
  const Vec3* tri = p_degenerate ? q : p;
  const Vec3& n = p_degenerate ? nq : np;
  for (int i = 0; i < 3; ++i)
    if (segmentTriangleIntersect(seg[i], seg[(i + 1) % 3], tri, n)) return true;
  return false;
}

// Where triangle (vv: corners projected on the planes' common line, d: their plane
// distances) crosses the other's plane, as an interval [a, b] on that line. The corner alone
// on its side is passed first.
void crossing(double vv0, double vv1, double vv2, double d0, double d1, double d2, double& a,
              double& b) {
  a = vv0 + (vv1 - vv0) * d0 / (d0 - d1);
  b = vv0 + (vv2 - vv0) * d0 / (d0 - d2);
}

void interval(const double* vv, const double* d, double& a, double& b) {
  if (d[0] * d[1] > 0)
    crossing(vv[2], vv[0], vv[1], d[2], d[0], d[1], a, b);
  else if (d[0] * d[2] > 0)
    crossing(vv[1], vv[0], vv[2], d[1], d[0], d[2], a, b);
  else if (d[1] * d[2] > 0 || d[0] != 0)
    crossing(vv[0], vv[1], vv[2], d[0], d[1], d[2], a, b);
  else if (d[1] != 0)
    crossing(vv[1], vv[0], vv[2], d[1], d[0], d[2], a, b);
  else
    crossing(vv[2], vv[0], vv[1], d[2], d[0], d[1], a, b);
  if (a > b) std::swap(a, b);
}

Vec3 closestPointOnSegment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double l2 = ab.squaredNorm();
  if (!(l2 > 0)) return a;
  return a + ab * std::clamp((p - a).dot(ab) / l2, 0.0, 1.0);
}

}  // namespace

bool trianglesIntersect(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& q0,
                        const Vec3& q1, const Vec3& q2) {
  const Vec3 p[3] = {p0, p1, p2}, q[3] = {q0, q1, q2};
  const Vec3 ep1 = p1 - p0, ep2 = p2 - p0, eq1 = q1 - q0, eq2 = q2 - q0;
  const Vec3 np = ep1.cross(ep2), nq = eq1.cross(eq2);
  const bool p_degenerate = degenerate(ep1, ep2, np), q_degenerate = degenerate(eq1, eq2, nq);
  if (p_degenerate || q_degenerate) return degenerateIntersect(p, np, p_degenerate, q, nq, q_degenerate);
  double dp[3], dq[3];
  if (!planeSides(nq, q0, p, dp)) return false;  // p wholly on one side of q's plane
  if (!planeSides(np, p0, q, dq)) return false;
  if (dp[0] == 0 && dp[1] == 0 && dp[2] == 0) return coplanarIntersect(nq, p, 3, q, 3);
  if (dq[0] == 0 && dq[1] == 0 && dq[2] == 0) return coplanarIntersect(np, p, 3, q, 3);
  // Both triangles cross the line where their planes meet; they intersect when the two
  // crossing intervals on that line overlap. Project on the line's dominant axis.
  const Vec3 line = np.cross(nq).cwiseAbs();
  const int k = line.x() >= line.y() ? (line.x() >= line.z() ? 0 : 2) : (line.y() >= line.z() ? 1 : 2);
  const double vp[3] = {p0[k], p1[k], p2[k]}, vq[3] = {q0[k], q1[k], q2[k]};
  double a0, a1, b0, b1;
  interval(vp, dp, a0, a1);
  interval(vq, dq, b0, b1);
  return !(a1 < b0 || b1 < a0);
}

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = ab.dot(ap), d2 = ac.dot(ap);
  if (d1 <= 0 && d2 <= 0) return a;
  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp), d4 = ac.dot(bp);
  if (d3 >= 0 && d4 <= d3) return b;
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return a + ab * (d1 / (d1 - d3));
  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp), d6 = ac.dot(cp);
  if (d6 >= 0 && d5 <= d6) return c;
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return a + ac * (d2 / (d2 - d6));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)));
  const double sum = va + vb + vc;
  if (!(sum > 0)) {  // degenerate: the nearest of the edges
    const Vec3 e[3] = {closestPointOnSegment(p, a, b), closestPointOnSegment(p, b, c),
                       closestPointOnSegment(p, c, a)};
    int best = 0;
    for (int i = 1; i < 3; ++i)
      if ((e[i] - p).squaredNorm() < (e[best] - p).squaredNorm()) best = i;
    return e[best];
  }
  return a + ab * (vb / sum) + ac * (vc / sum);
}

double segmentSegmentDistanceSquared(const Vec3& p0, const Vec3& p1, const Vec3& q0,
                                     const Vec3& q1) {
  constexpr double kTiny = 1e-300;
  const Vec3 d1 = p1 - p0, d2 = q1 - q0, r = p0 - q0;
  const double a = d1.squaredNorm(), e = d2.squaredNorm(), f = d2.dot(r);
  double s = 0.0, t = 0.0;
  if (a <= kTiny && e <= kTiny) {
    // both points
  } else if (a <= kTiny) {
    t = std::clamp(f / e, 0.0, 1.0);
  } else {
    const double c = d1.dot(r);
    if (e <= kTiny) {
      s = std::clamp(-c / a, 0.0, 1.0);
    } else {
      const double b = d1.dot(d2), denom = a * e - b * b;
      s = denom > 0 ? std::clamp((b * f - c * e) / denom, 0.0, 1.0) : 0.0;
      t = (b * s + f) / e;
      if (t < 0) {
        t = 0;
        s = std::clamp(-c / a, 0.0, 1.0);
      } else if (t > 1) {
        t = 1;
        s = std::clamp((b - c) / a, 0.0, 1.0);
      }
    }
  }
  return (p0 + d1 * s - q0 - d2 * t).squaredNorm();
}

double triangleDistance(const Vec3* p, const Vec3* q) {
  if (trianglesIntersect(p, q)) return 0.0;
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i < 3; ++i) {
    best = std::min(best, (closestPointOnTriangle(p[i], q[0], q[1], q[2]) - p[i]).squaredNorm());
    best = std::min(best, (closestPointOnTriangle(q[i], p[0], p[1], p[2]) - q[i]).squaredNorm());
    for (int j = 0; j < 3; ++j)
      best = std::min(best, segmentSegmentDistanceSquared(p[i], p[(i + 1) % 3], q[j], q[(j + 1) % 3]));
  }
  return std::sqrt(best);
}

bool triangleBoxOverlap(const Vec3& h, const Vec3& a, const Vec3& b, const Vec3& c) {
  // The box's face normals: the triangle's bounds against the box.
  for (int k = 0; k < 3; ++k) {
    if (std::max({a[k], b[k], c[k]}) < -h[k] || std::min({a[k], b[k], c[k]}) > h[k]) return false;
  }
  // The triangle's normal.
  const Vec3 e[3] = {b - a, c - b, a - c};
  const Vec3 n = e[0].cross(c - a);
  if (std::abs(n.dot(a)) > h.dot(n.cwiseAbs())) return false;
  // The nine cross products of a box axis and a triangle edge.
  for (int i = 0; i < 3; ++i) {
    const Vec3& f = e[i];
    const Vec3 axes[3] = {Vec3(0, -f.z(), f.y()), Vec3(f.z(), 0, -f.x()), Vec3(-f.y(), f.x(), 0)};
    for (const Vec3& l : axes) {
      const double pa = l.dot(a), pb = l.dot(b), pc = l.dot(c);
      const double r = h.dot(l.cwiseAbs());
      if (std::min({pa, pb, pc}) > r || std::max({pa, pb, pc}) < -r) return false;
    }
  }
  return true;
}

bool triangleObbOverlap(const Obb& box, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Mat3 Rt = box.axes.transpose();
  return triangleBoxOverlap(box.half, Rt * (a - box.center), Rt * (b - box.center), Rt * (c - box.center));
}

double rayTriangle(const Vec3& origin, const Vec3& dir, const Vec3& a, const Vec3& b,
                   const Vec3& c) {
  const Vec3 e1 = b - a, e2 = c - a;
  const Vec3 pv = dir.cross(e2);
  const double det = e1.dot(pv);
  if (det == 0) return -1.0;  // parallel to the plane
  const double inv = 1.0 / det;
  const Vec3 tv = origin - a;
  const double u = tv.dot(pv) * inv;
  if (u < 0 || u > 1) return -1.0;
  const Vec3 qv = tv.cross(e1);
  const double v = dir.dot(qv) * inv;
  if (v < 0 || u + v > 1) return -1.0;
  const double t = e2.dot(qv) * inv;
  return t > 0 ? t : -1.0;
}

// ---------------------------------------------------------------------------------------------

MeshBvh::MeshBvh(const std::vector<Vec3>& vertices,
                 const std::vector<std::array<std::uint32_t, 3>>& triangles) {
  const int n = static_cast<int>(triangles.size());
  if (n == 0) return;
  std::vector<int> order(static_cast<std::size_t>(n));
  std::iota(order.begin(), order.end(), 0);
  std::vector<Vec3> lo(order.size()), hi(order.size()), centroid(order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    const auto& t = triangles[i];
    for (auto v : t) MBM_ASSERT(v < vertices.size());
    const Vec3 &a = vertices[t[0]], &b = vertices[t[1]], &c = vertices[t[2]];
    lo[i] = a.cwiseMin(b).cwiseMin(c);
    hi[i] = a.cwiseMax(b).cwiseMax(c);
    centroid[i] = 0.5 * (lo[i] + hi[i]);
  }
  nodes_.reserve(order.size() * 2);
  build(order, lo, hi, centroid, 0, n, 1);
  nodes_.shrink_to_fit();
  corners_.reserve(order.size() * 3);
  original_.reserve(order.size());
  lo_ = Vec3::Constant(std::numeric_limits<double>::infinity());
  hi_ = -lo_;
  for (int k : order) {
    const auto& t = triangles[static_cast<std::size_t>(k)];
    for (auto v : t) {
      corners_.push_back(vertices[v]);
      lo_ = lo_.cwiseMin(vertices[v]);
      hi_ = hi_.cwiseMax(vertices[v]);
    }
    original_.push_back(k);
  }
}

int MeshBvh::build(std::vector<int>& order, const std::vector<Vec3>& lo,
                   const std::vector<Vec3>& hi, const std::vector<Vec3>& centroid, int begin,
                   int end, int level) {
  static_assert(kLeafTriangles >= 1 && kLeafTriangles <= 32);
  constexpr int kBins = 16;
  constexpr int kMaxSahLevel = 40;  // below it, median splits bound the depth by log2(n)
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(Node{});
  depth_ = std::max(depth_, level);
  Vec3 blo = Vec3::Constant(std::numeric_limits<double>::infinity()), bhi = -blo;
  Vec3 clo = blo, chi = bhi;
  for (int i = begin; i < end; ++i) {
    const auto k = static_cast<std::size_t>(order[static_cast<std::size_t>(i)]);
    blo = blo.cwiseMin(lo[k]);
    bhi = bhi.cwiseMax(hi[k]);
    clo = clo.cwiseMin(centroid[k]);
    chi = chi.cwiseMax(centroid[k]);
  }
  {
    Node& node = nodes_[static_cast<std::size_t>(index)];
    node.center = 0.5 * (blo + bhi);
    node.half = 0.5 * (bhi - blo);
  }
  const int count = end - begin;
  if (count <= kLeafTriangles) {
    nodes_[static_cast<std::size_t>(index)].first = begin;
    nodes_[static_cast<std::size_t>(index)].count = count;
    return index;
  }

  // Binned surface-area heuristic over the three axes.
  auto area = [](const Vec3& l, const Vec3& h) {
    const Vec3 d = (h - l).cwiseMax(0.0);
    return d.x() * d.y() + d.y() * d.z() + d.z() * d.x();
  };
  auto binOf = [&](std::size_t k, int axis, double scale) {
    return std::min(kBins - 1, static_cast<int>((centroid[k][axis] - clo[axis]) * scale));
  };
  double best_cost = std::numeric_limits<double>::infinity();
  int best_axis = -1, best_split = 0;
  if (level <= kMaxSahLevel) {
    for (int axis = 0; axis < 3; ++axis) {
      const double extent = chi[axis] - clo[axis];
      if (!(extent > 0)) continue;
      const double scale = kBins / extent;
      Vec3 bl[kBins], bh[kBins];
      int bn[kBins] = {};
      for (int b = 0; b < kBins; ++b) {
        bl[b] = Vec3::Constant(std::numeric_limits<double>::infinity());
        bh[b] = -bl[b];
      }
      for (int i = begin; i < end; ++i) {
        const auto k = static_cast<std::size_t>(order[static_cast<std::size_t>(i)]);
        const int b = binOf(k, axis, scale);
        ++bn[b];
        bl[b] = bl[b].cwiseMin(lo[k]);
        bh[b] = bh[b].cwiseMax(hi[k]);
      }
      double right_area[kBins];
      int right_count[kBins];
      Vec3 rl = bl[kBins - 1], rh = bh[kBins - 1];
      int rn = 0;
      for (int b = kBins - 1; b > 0; --b) {
        rl = rl.cwiseMin(bl[b]);
        rh = rh.cwiseMax(bh[b]);
        rn += bn[b];
        right_area[b] = area(rl, rh);
        right_count[b] = rn;
      }
      Vec3 ll = bl[0], lh = bh[0];
      int ln = 0;
      for (int b = 0; b + 1 < kBins; ++b) {
        ll = ll.cwiseMin(bl[b]);
        lh = lh.cwiseMax(bh[b]);
        ln += bn[b];
        if (ln == 0 || right_count[b + 1] == 0) continue;
        const double cost = ln * area(ll, lh) + right_count[b + 1] * right_area[b + 1];
        if (cost < best_cost) {
          best_cost = cost;
          best_axis = axis;
          best_split = b;
        }
      }
    }
  }
  auto first = order.begin() + begin, last = order.begin() + end;
  int mid;
  if (best_axis >= 0) {
    const double scale = kBins / (chi[best_axis] - clo[best_axis]);
    mid = static_cast<int>(std::partition(first, last, [&](int k) {
                             return binOf(static_cast<std::size_t>(k), best_axis, scale) <= best_split;
                           }) - order.begin());
  } else {  // all centroids at one point, or too deep: halve at the median of the widest axis
    const Vec3 ext = chi - clo;
    const int axis = ext.x() >= ext.y() ? (ext.x() >= ext.z() ? 0 : 2) : (ext.y() >= ext.z() ? 1 : 2);
    mid = begin + count / 2;
    std::nth_element(first, order.begin() + mid, last, [&](int x, int y) {
      return centroid[static_cast<std::size_t>(x)][axis] < centroid[static_cast<std::size_t>(y)][axis];
    });
  }
  MBM_ASSERT(mid > begin && mid < end);
  build(order, lo, hi, centroid, begin, mid, level + 1);  // index + 1
  const int right = build(order, lo, hi, centroid, mid, end, level + 1);
  nodes_[static_cast<std::size_t>(index)].first = right;
  nodes_[static_cast<std::size_t>(index)].count = 0;
  return index;
}

bool MeshBvh::intersects(const MeshBvh& b, const Mat3& R, const Vec3& t, double threshold) const {
  if (threshold <= 0)
    return anyPair(b, R, t, 0.0, [](const Vec3* p, const Vec3* q, int, int) { return trianglesIntersect(p, q); });
  return anyPair(b, R, t, threshold, [threshold](const Vec3* p, const Vec3* q, int, int) {
    // Cheap rejections first: the triangles' bounds, then each one's plane.
    for (int k = 0; k < 3; ++k) {
      if (std::min({p[0][k], p[1][k], p[2][k]}) - threshold > std::max({q[0][k], q[1][k], q[2][k]})) return false;
      if (std::min({q[0][k], q[1][k], q[2][k]}) - threshold > std::max({p[0][k], p[1][k], p[2][k]})) return false;
    }
    for (int side = 0; side < 2; ++side) {
      const Vec3* u = side ? q : p;
      const Vec3* v = side ? p : q;
      const Vec3 n = (u[1] - u[0]).cross(u[2] - u[0]);
      const double reach = threshold * n.norm();
      const double d0 = n.dot(v[0] - u[0]), d1 = n.dot(v[1] - u[0]), d2 = n.dot(v[2] - u[0]);
      if ((d0 >= reach && d1 >= reach && d2 >= reach) || (d0 <= -reach && d1 <= -reach && d2 <= -reach))
        return false;
    }
    return triangleDistance(p, q) < threshold;
  });
}

int MeshBvh::rayCrossings(const Vec3& origin, const Vec3& dir, double& nearest) const {
  nearest = std::numeric_limits<double>::infinity();
  if (nodes_.empty()) return 0;
  Vec3 inv;
  for (int k = 0; k < 3; ++k) inv[k] = dir[k] != 0 ? 1.0 / dir[k] : 0.0;
  auto hitsBox = [&](const Node& node) {
    double t0 = 0.0, t1 = std::numeric_limits<double>::infinity();
    for (int k = 0; k < 3; ++k) {
      const double lo = node.center[k] - node.half[k] - kNodeSlack;
      const double hi = node.center[k] + node.half[k] + kNodeSlack;
      if (dir[k] == 0) {
        if (origin[k] < lo || origin[k] > hi) return false;
        continue;
      }
      double a = (lo - origin[k]) * inv[k], b = (hi - origin[k]) * inv[k];
      if (a > b) std::swap(a, b);
      t0 = std::max(t0, a);
      t1 = std::min(t1, b);
      if (t0 > t1) return false;
    }
    return true;
  };
  int crossings = 0;
  // Depth-first with an explicit stack; a single descent needs at most depth_ entries, and
  // the build bounds the depth far below kStackSize (asserted: no fallback needed here).
  MBM_ASSERT(depth_ < kStackSize);
  std::int32_t stack[kStackSize];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const int n = stack[--top];
    const Node& node = nodes_[static_cast<std::size_t>(n)];
    if (!hitsBox(node)) continue;
    if (node.leaf()) {
      for (int i = node.first; i < node.first + node.count; ++i) {
        const Vec3* t = triangle(i);
        const double s = rayTriangle(origin, dir, t[0], t[1], t[2]);
        if (s > 0) {
          ++crossings;
          nearest = std::min(nearest, s);
        }
      }
      continue;
    }
    stack[top++] = node.first;
    stack[top++] = n + 1;
  }
  return crossings;
}

bool MeshBvh::contains(const Vec3& p, double& depth) const {
  depth = 0.0;
  if (nodes_.empty()) return false;
  for (int k = 0; k < 3; ++k)
    if (p[k] < lo_[k] || p[k] > hi_[k]) return false;
  // An irrational-looking direction, so that the ray almost surely misses edges and corners.
  static const Vec3 kDir = Vec3(0.8137, 0.4392, 0.3806).normalized();
  double nearest = 0.0;
  const int n = rayCrossings(p, kDir, nearest);
  if (n % 2 == 0) return false;
  depth = nearest;
  return true;
}

}  // namespace mbm::detail
