// Internal: a static bounding-volume tree over a triangle mesh, and the exact triangle tests
// its queries end in. Built once per mesh, immutable afterwards and so shared between threads;
// every query keeps its state on the stack and allocates nothing.
//
// The tree is binary, its nodes axis-aligned boxes in the mesh frame, split by a binned
// surface-area heuristic down to at most kLeafTriangles triangles per leaf, stored depth-first
// in one array (first child next to its parent). Queries:
//  - mesh vs mesh: both trees descended together while both nodes are inner ones, a node pair
//    being two oriented boxes (each tree's boxes are axis-aligned in its own frame) tested on
//    their face axes; once one side is a leaf, its triangles go down the other tree alone,
//    each tested exactly against the boxes there (separating axes); leaf pairs end in the
//    exact triangle-triangle test (Möller 1997), or the exact triangle-triangle distance when
//    a clearance is asked for;
//  - a convex shape vs the mesh: the shape's oriented bounds against the node boxes; the
//    caller tests the triangles at the leaves (see anyInBox);
//  - point in a closed mesh: the parity of a ray's crossings, the ray culled by the tree.
//
// Units are the mesh's (metres); "frame A" is this tree's mesh frame. Boxes are tested with
// an absolute slack of kNodeSlack, which covers rounding for coordinates up to ~1e5 m.
#pragma once

#include <mbm/geometry.h>
#include <mbm/math.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

namespace mbm::detail {

// ---------------------------------------------------------------------------------------------
// Exact triangle primitives. Triangles are given by their three corners; the tests treat them
// as closed sets (touching counts).

/// Whether triangles p and q share a point. Möller's interval test; a corner within 1e-12 m
/// (relative to the plane normal's length) of the other triangle's plane counts as on it, and
/// triangles whose corners all lie on each other's planes go to an exact 2-D test.
bool trianglesIntersect(const Vec3& p0, const Vec3& p1, const Vec3& p2, const Vec3& q0,
                        const Vec3& q1, const Vec3& q2);
inline bool trianglesIntersect(const Vec3* p, const Vec3* q) {
  return trianglesIntersect(p[0], p[1], p[2], q[0], q[1], q[2]);
}

/// Euclidean distance between triangles p and q (m): 0 when they intersect, else the least of
/// the 6 corner-to-triangle and 9 edge-to-edge distances.
double triangleDistance(const Vec3* p, const Vec3* q);

/// The point of triangle abc nearest to p (Ericson, Real-Time Collision Detection 5.1.5);
/// degenerate triangles fall back to their edges.
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

/// Squared distance between segments p0-p1 and q0-q1 (Ericson 5.1.9).
double segmentSegmentDistanceSquared(const Vec3& p0, const Vec3& p1, const Vec3& q0,
                                     const Vec3& q1);

/// Whether triangle abc meets the axis-aligned box of half extents `half` centred at the
/// origin: the 13-axis separating-axis test (Akenine-Möller 2001).
bool triangleBoxOverlap(const Vec3& half, const Vec3& a, const Vec3& b, const Vec3& c);

/// Distance t > 0 along the ray origin + t * dir at which it crosses triangle abc
/// (Möller-Trumbore), or a negative number when it does not.
double rayTriangle(const Vec3& origin, const Vec3& dir, const Vec3& a, const Vec3& b,
                   const Vec3& c);

// ---------------------------------------------------------------------------------------------

/// An oriented box: centre, axes (the columns of a rotation), half extents along them.
struct Obb {
  Vec3 center = Vec3::Zero();
  Mat3 axes = Mat3::Identity();
  Vec3 half = Vec3::Zero();
};

/// Whether triangle abc meets an oriented box; exact (triangleBoxOverlap in the box frame).
bool triangleObbOverlap(const Obb& box, const Vec3& a, const Vec3& b, const Vec3& c);

/// triangleBoxOverlap for one triangle against many axis-aligned boxes: what depends on the
/// triangle alone (its bounds, normal, and its corners' projections on the nine edge axes) is
/// computed once.
class TriangleBoxTester {
 public:
  void prepare(const Vec3& a, const Vec3& b, const Vec3& c) {
    lo_ = a.cwiseMin(b).cwiseMin(c);
    hi_ = a.cwiseMax(b).cwiseMax(c);
    n_ = (b - a).cross(c - a);
    abs_n_ = n_.cwiseAbs();
    nd_ = n_.dot(a);
    const Vec3 v[3] = {a, b, c};
    for (int i = 0; i < 3; ++i) {
      e_[i] = v[(i + 1) % 3] - v[i];
      abs_e_[i] = e_[i].cwiseAbs();
      for (int k = 0; k < 3; ++k) {
        // The edge's own corners project to the same value; the third one may differ.
        const double p0 = project(k, e_[i], v[i]), p2 = project(k, e_[i], v[(i + 2) % 3]);
        min_[i][k] = std::min(p0, p2);
        max_[i][k] = std::max(p0, p2);
      }
    }
  }

  /// Whether the triangle meets the box of half extents h centred at c.
  bool overlaps(const Vec3& c, const Vec3& h) const {
    for (int k = 0; k < 3; ++k)
      if (lo_[k] > c[k] + h[k] || hi_[k] < c[k] - h[k]) return false;
    if (std::abs(nd_ - n_.dot(c)) > h.dot(abs_n_)) return false;
    for (int i = 0; i < 3; ++i) {
      const Vec3& e = e_[i];
      const Vec3& ae = abs_e_[i];
      const double r[3] = {h.y() * ae.z() + h.z() * ae.y(), h.x() * ae.z() + h.z() * ae.x(),
                           h.x() * ae.y() + h.y() * ae.x()};
      for (int k = 0; k < 3; ++k) {
        const double pc = project(k, e, c);
        if (min_[i][k] - pc > r[k] || max_[i][k] - pc < -r[k]) return false;
      }
    }
    return true;
  }

 private:
  // v on the axis (unit_k x e).
  static double project(int k, const Vec3& e, const Vec3& v) {
    switch (k) {
      case 0: return e.y() * v.z() - e.z() * v.y();
      case 1: return e.z() * v.x() - e.x() * v.z();
      default: return e.x() * v.y() - e.y() * v.x();
    }
  }

  Vec3 lo_, hi_, n_, abs_n_;
  double nd_ = 0.0;
  Vec3 e_[3], abs_e_[3];
  double min_[3][3], max_[3][3];  // [edge][axis]
};

/// A static AABB tree over the triangles of a mesh.
class MeshBvh {
 public:
  static constexpr int kLeafTriangles = 4;  // at most 32: the traversals keep bit masks
  /// Entries of a query's traversal stack; a query that would need more recurses instead.
  static constexpr int kStackSize = 96;
  /// Node boxes are grown by this much (m) so that rounding never loses a touching triangle.
  static constexpr double kNodeSlack = 1e-9;

  struct Node {
    Vec3 center = Vec3::Zero();  // box centre and half extents, mesh frame
    Vec3 half = Vec3::Zero();
    std::int32_t first = 0;  // leaf: first triangle; inner node: index of the second child
    std::int32_t count = 0;  // leaf: triangle count (1..kLeafTriangles); inner node: 0 (the
                             // first child directly follows its parent)
    bool leaf() const { return count > 0; }
  };

  /// Builds the tree over `triangles` (indices into `vertices`). Triangles are stored in leaf
  /// order; originalIndex maps back.
  MeshBvh(const std::vector<Vec3>& vertices,
          const std::vector<std::array<std::uint32_t, 3>>& triangles);
  explicit MeshBvh(const Mesh& mesh) : MeshBvh(mesh.vertices, mesh.triangles) {}

  std::size_t triangleCount() const { return corners_.size() / 3; }
  std::size_t nodeCount() const { return nodes_.size(); }
  /// Levels of the tree (1 for a single leaf, 0 when empty).
  int depth() const { return depth_; }
  /// Corners of stored triangle i (leaf order), three consecutive points.
  const Vec3* triangle(int i) const { return &corners_[static_cast<std::size_t>(3 * i)]; }
  /// Index in the mesh of stored triangle i.
  int originalIndex(int i) const { return original_[static_cast<std::size_t>(i)]; }
  /// Exact bounds of the triangles (mesh frame); both zero for an empty mesh.
  const Vec3& lower() const { return lo_; }
  const Vec3& upper() const { return hi_; }
  const std::vector<Node>& nodes() const { return nodes_; }

  /// Whether the mesh `b`, posed in this mesh's frame by x_a = R x_b + t, comes closer than
  /// `threshold` (m): with threshold 0, whether any two triangles intersect (exact test),
  /// with threshold > 0 whether any two are closer than it. Stops at the first such pair.
  bool intersects(const MeshBvh& b, const Mat3& R, const Vec3& t, double threshold) const;

  /// Calls leaf(pa, qb, ia, ib) for pairs of a triangle of this mesh (stored index ia, corners
  /// pa, frame A) and one of `b` (ib, corners qb moved into frame A by x_a = R x_b + t): every
  /// pair the boxes cannot rule out coming within `grow` (m), so at least every pair that
  /// does; until leaf returns true; returns whether it did. `Stack`: entries of the traversal
  /// stacks (tests make it small to exercise the fallback).
  template <int Stack = kStackSize, class Leaf>
  bool anyPair(const MeshBvh& b, const Mat3& R, const Vec3& t, double grow, Leaf&& leaf) const;

  /// Calls leaf(i) for every stored triangle i in a leaf whose box meets `box` (frame A),
  /// until leaf returns true; returns whether it did.
  template <int Stack = kStackSize, class Leaf>
  bool anyInBox(const Obb& box, Leaf&& leaf) const;

  /// Number of triangles the ray origin + t * dir, t > 0, crosses (frame A); `nearest` gets
  /// the smallest such t (or +inf). dir need not be unit length; t is in its units.
  int rayCrossings(const Vec3& origin, const Vec3& dir, double& nearest) const;

  /// Whether p (frame A) lies inside the mesh, by the parity of a ray's crossings: meaningful
  /// for closed meshes only. `depth` gets the distance along the ray to the nearest crossing
  /// (m), an upper bound of p's distance to the surface.
  bool contains(const Vec3& p, double& depth) const;

 private:
  // Whether box A (axis-aligned, half extents ha) and box B (axes R, absolute values AbsR,
  // half extents hb) whose centres are T apart (frame A) overlap, as far as the six face axes
  // tell (the nine edge-edge axes of the full separating-axis test are left out: they cost
  // more than the few pairs they would cull, which the triangle tests below catch anyway).
  // Conservative: no axis may separate them by more than `slack`.
  static bool boxesOverlap(const Vec3& ha, const Vec3& T, const Mat3& R, const Mat3& AbsR,
                           const Vec3& hb, double slack);

  struct PairFrame {
    Mat3 R, Rt, AbsR;  // b's frame in this one's, its transpose and absolute values
    Vec3 t;
    double slack;
  };
  template <int Stack, class Leaf>
  bool descendPairs(const MeshBvh& b, const PairFrame& f, int a0, int b0, Leaf& leaf) const;
  template <int Stack, class Leaf>
  bool leafVsTree(const MeshBvh& b, const PairFrame& f, int a_leaf, int b0, unsigned mask,
                  Leaf& leaf) const;
  template <int Stack, class Leaf>
  bool treeVsLeaf(const MeshBvh& b, const PairFrame& f, int a0, int b_leaf, unsigned mask,
                  Leaf& leaf) const;
  template <int Stack, class Leaf>
  bool descendBox(const Obb& box, const Mat3& AbsR, int n0, Leaf& leaf) const;

  int build(std::vector<int>& order, const std::vector<Vec3>& lo, const std::vector<Vec3>& hi,
            const std::vector<Vec3>& centroid, int begin, int end, int level);

  std::vector<Node> nodes_;
  std::vector<Vec3> corners_;       // 3 per triangle, leaf order
  std::vector<std::int32_t> original_;
  Vec3 lo_ = Vec3::Zero(), hi_ = Vec3::Zero();
  int depth_ = 0;
};

// ---------------------------------------------------------------------------------------------
// Traversals (templates: the leaf tests are the callers').

inline bool MeshBvh::boxesOverlap(const Vec3& ha, const Vec3& T, const Mat3& R, const Mat3& AbsR,
                                  const Vec3& hb, double slack) {
  for (int i = 0; i < 3; ++i)
    if (std::abs(T[i]) > ha[i] + AbsR(i, 0) * hb[0] + AbsR(i, 1) * hb[1] + AbsR(i, 2) * hb[2] + slack)
      return false;
  for (int j = 0; j < 3; ++j)
    if (std::abs(R(0, j) * T[0] + R(1, j) * T[1] + R(2, j) * T[2]) >
        AbsR(0, j) * ha[0] + AbsR(1, j) * ha[1] + AbsR(2, j) * ha[2] + hb[j] + slack)
      return false;
  return true;
}

template <int Stack, class Leaf>
bool MeshBvh::anyPair(const MeshBvh& b, const Mat3& R, const Vec3& t, double grow,
                      Leaf&& leaf) const {
  if (nodes_.empty() || b.nodes_.empty()) return false;
  PairFrame f;
  f.R = R;
  f.Rt = R.transpose();
  f.AbsR = R.cwiseAbs();
  f.t = t;
  f.slack = std::max(grow, 0.0) + 2 * kNodeSlack;
  return descendPairs<Stack>(b, f, 0, 0, leaf);
}

// Both trees together while both nodes are inner ones: box against box. Once one side is a
// leaf, its few triangles go down the other tree alone (leafVsTree, treeVsLeaf), tested
// exactly against each box there: a large triangle's box says little about where the
// triangle is, and near a big flat face most of the other mesh's boxes meet the box but not
// the triangle.
template <int Stack, class Leaf>
bool MeshBvh::descendPairs(const MeshBvh& b, const PairFrame& f, int a0, int b0,
                           Leaf& leaf) const {
  struct Item {
    std::int32_t a, b;
  };
  Item stack[Stack];
  int top = 0;
  stack[top++] = {a0, b0};
  while (top > 0) {
    const Item it = stack[--top];
    const Node& na = nodes_[static_cast<std::size_t>(it.a)];
    const Node& nb = b.nodes_[static_cast<std::size_t>(it.b)];
    const Vec3 T = f.R * nb.center + f.t - na.center;
    if (!boxesOverlap(na.half, T, f.R, f.AbsR, nb.half, f.slack)) continue;
    if (na.leaf()) {
      if (leafVsTree<Stack>(b, f, it.a, it.b, (1u << na.count) - 1, leaf)) return true;
      continue;
    }
    if (nb.leaf()) {
      if (treeVsLeaf<Stack>(b, f, it.a, it.b, (1u << nb.count) - 1, leaf)) return true;
      continue;
    }
    // Split the bigger box.
    Item c0, c1;
    if (na.half.sum() >= nb.half.sum()) {
      c0 = {it.a + 1, it.b};
      c1 = {na.first, it.b};
    } else {
      c0 = {it.a, it.b + 1};
      c1 = {it.a, nb.first};
    }
    if (top + 2 > Stack) {  // deeper than the stack holds (not for trees this builder makes)
      if (descendPairs<Stack>(b, f, c0.a, c0.b, leaf) || descendPairs<Stack>(b, f, c1.a, c1.b, leaf))
        return true;
      continue;
    }
    stack[top++] = c1;
    stack[top++] = c0;
  }
  return false;
}

// The triangles of leaf a_leaf (those in `mask`) down b's tree from node b0, in b's frame.
template <int Stack, class Leaf>
bool MeshBvh::leafVsTree(const MeshBvh& b, const PairFrame& f, int a_leaf, int b0, unsigned mask,
                         Leaf& leaf) const {
  const Node& na = nodes_[static_cast<std::size_t>(a_leaf)];
  TriangleBoxTester pb[kLeafTriangles];  // the leaf's triangles in b's frame
  for (int i = 0; i < na.count; ++i) {
    const Vec3* p = triangle(na.first + i);
    pb[i].prepare(f.Rt * (p[0] - f.t), f.Rt * (p[1] - f.t), f.Rt * (p[2] - f.t));
  }
  struct Item {
    std::int32_t node;
    unsigned mask;
  };
  Item stack[Stack];
  int top = 0;
  stack[top++] = {b0, mask};
  while (top > 0) {
    const Item it = stack[--top];
    const Node& nb = b.nodes_[static_cast<std::size_t>(it.node)];
    const Vec3 half = nb.half + Vec3::Constant(f.slack);
    unsigned m = 0;
    for (int i = 0; i < na.count; ++i)
      if ((it.mask >> i & 1u) && pb[i].overlaps(nb.center, half)) m |= 1u << i;
    if (m == 0) continue;
    if (nb.leaf()) {
      for (int jb = nb.first; jb < nb.first + nb.count; ++jb) {
        const Vec3* q = b.triangle(jb);
        const Vec3 qa[3] = {f.R * q[0] + f.t, f.R * q[1] + f.t, f.R * q[2] + f.t};
        for (int i = 0; i < na.count; ++i)
          if ((m >> i & 1u) && leaf(triangle(na.first + i), static_cast<const Vec3*>(qa), na.first + i, jb))
            return true;
      }
      continue;
    }
    if (top + 2 > Stack) {
      if (leafVsTree<Stack>(b, f, a_leaf, it.node + 1, m, leaf) ||
          leafVsTree<Stack>(b, f, a_leaf, nb.first, m, leaf))
        return true;
      continue;
    }
    stack[top++] = {nb.first, m};
    stack[top++] = {it.node + 1, m};
  }
  return false;
}

// The triangles of b's leaf b_leaf (those in `mask`) down this tree from node a0, in frame A.
template <int Stack, class Leaf>
bool MeshBvh::treeVsLeaf(const MeshBvh& b, const PairFrame& f, int a0, int b_leaf, unsigned mask,
                         Leaf& leaf) const {
  const Node& nb = b.nodes_[static_cast<std::size_t>(b_leaf)];
  Vec3 qa[kLeafTriangles][3];  // the leaf's triangles in frame A
  TriangleBoxTester tester[kLeafTriangles];
  for (int j = 0; j < nb.count; ++j) {
    const Vec3* q = b.triangle(nb.first + j);
    for (int k = 0; k < 3; ++k) qa[j][k] = f.R * q[k] + f.t;
    tester[j].prepare(qa[j][0], qa[j][1], qa[j][2]);
  }
  struct Item {
    std::int32_t node;
    unsigned mask;
  };
  Item stack[Stack];
  int top = 0;
  stack[top++] = {a0, mask};
  while (top > 0) {
    const Item it = stack[--top];
    const Node& na = nodes_[static_cast<std::size_t>(it.node)];
    const Vec3 half = na.half + Vec3::Constant(f.slack);
    unsigned m = 0;
    for (int j = 0; j < nb.count; ++j)
      if ((it.mask >> j & 1u) && tester[j].overlaps(na.center, half)) m |= 1u << j;
    if (m == 0) continue;
    if (na.leaf()) {
      for (int j = 0; j < nb.count; ++j) {
        if (!(m >> j & 1u)) continue;
        for (int ia = na.first; ia < na.first + na.count; ++ia)
          if (leaf(triangle(ia), static_cast<const Vec3*>(qa[j]), ia, nb.first + j)) return true;
      }
      continue;
    }
    if (top + 2 > Stack) {
      if (treeVsLeaf<Stack>(b, f, it.node + 1, b_leaf, m, leaf) ||
          treeVsLeaf<Stack>(b, f, na.first, b_leaf, m, leaf))
        return true;
      continue;
    }
    stack[top++] = {na.first, m};
    stack[top++] = {it.node + 1, m};
  }
  return false;
}

template <int Stack, class Leaf>
bool MeshBvh::anyInBox(const Obb& box, Leaf&& leaf) const {
  if (nodes_.empty()) return false;
  const Mat3 AbsR = box.axes.cwiseAbs();
  return descendBox<Stack>(box, AbsR, 0, leaf);
}

template <int Stack, class Leaf>
bool MeshBvh::descendBox(const Obb& box, const Mat3& AbsR, int n0, Leaf& leaf) const {
  std::int32_t stack[Stack];
  int top = 0;
  stack[top++] = n0;
  while (top > 0) {
    const int n = stack[--top];
    const Node& node = nodes_[static_cast<std::size_t>(n)];
    if (!boxesOverlap(node.half, box.center - node.center, box.axes, AbsR, box.half, kNodeSlack))
      continue;
    if (node.leaf()) {
      for (int i = node.first; i < node.first + node.count; ++i)
        if (leaf(i)) return true;
      continue;
    }
    if (top + 2 > Stack) {
      if (descendBox<Stack>(box, AbsR, n + 1, leaf) || descendBox<Stack>(box, AbsR, node.first, leaf))
        return true;
      continue;
    }
    stack[top++] = node.first;
    stack[top++] = n + 1;
  }
  return false;
}

}  // namespace mbm::detail
