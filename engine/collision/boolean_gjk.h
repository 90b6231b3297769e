// Internal: a boolean GJK (do two convex sets intersect?) over any support mapping, shared by
// the Bullet path (shapes.cpp: Bullet shapes) and the primitive fast path (analytic supports).
#pragma once

namespace mbm::detail {

/// Works on the Minkowski difference A - B given by `support(d)` (the point of A - B furthest
/// along d, any radii and padding included) and stops as soon as a support point proves a
/// separating plane or a simplex encloses the origin, which for a yes/no question is several
/// times cheaper than computing the distance. `resolved` is false when it ran out of
/// iterations (near-degenerate touching cases); the caller then asks an exact method. V is a
/// 3-vector type with dot() and cross() (btVector3, Eigen::Vector3d).
template <class V, class Support>
class BooleanGjk {
 public:
  /// start: the first search direction (non-zero), e.g. from B's centre to A's.
  BooleanGjk(const Support& support, const V& start, const V& fallback_direction)
      : support_(support), start_(start), first_(fallback_direction) {}

  bool intersect(bool& resolved) {
    resolved = true;
    V d = start_;
    if (d.dot(d) < 1e-18) d = first_;
    V p = support_(d);
    simplex_[0] = p;
    n_ = 1;
    d = -p;
    for (int iter = 0; iter < 64; ++iter) {
      if (d.dot(d) < 1e-24) return true;  // the origin lies on the simplex: touching
      p = support_(d);
      if (p.dot(d) < 0) {  // nothing of A - B reaches past the origin along d
        separating_ = d;
        return false;
      }
      simplex_[n_++] = p;
      if (evolve(d)) return true;
    }
    resolved = false;
    return false;
  }

  /// After intersect() returned false (resolved): a direction d along which every point of A
  /// lies below every point of B (a . d < b . d): a separating axis.
  const V& separatingDirection() const { return separating_; }

 private:
  // Reduces the simplex (newest point last) to the feature nearest the origin and picks the
  // next search direction; true when the origin is enclosed.
  bool evolve(V& d) {
    const V a = simplex_[n_ - 1];
    const V ao = -a;
    if (n_ == 2) {
      const V ab = simplex_[0] - a;
      if (ab.dot(ao) > 0) {
        d = ab.cross(ao).cross(ab);
      } else {
        simplex_[0] = a;
        n_ = 1;
        d = ao;
      }
      return false;
    }
    if (n_ == 3) return triangle(d);
    // Tetrahedron a (newest), b, c, dd: test the three faces that contain a.
    const V b = simplex_[2], c = simplex_[1], e = simplex_[0];
    const V ab = b - a, ac = c - a, ae = e - a;
    V abc = ab.cross(ac), ace = ac.cross(ae), aeb = ae.cross(ab);
    // Orient each face normal away from the opposite vertex.
    if (abc.dot(ae) > 0) abc = -abc;
    if (ace.dot(ab) > 0) ace = -ace;
    if (aeb.dot(ac) > 0) aeb = -aeb;
    if (abc.dot(ao) > 0) {
      simplex_[0] = c, simplex_[1] = b, simplex_[2] = a, n_ = 3;
      return triangle(d);
    }
    if (ace.dot(ao) > 0) {
      simplex_[0] = e, simplex_[1] = c, simplex_[2] = a, n_ = 3;
      return triangle(d);
    }
    if (aeb.dot(ao) > 0) {
      simplex_[0] = b, simplex_[1] = e, simplex_[2] = a, n_ = 3;
      return triangle(d);
    }
    return true;
  }

  bool triangle(V& d) {
    const V a = simplex_[2], b = simplex_[1], c = simplex_[0];
    const V ab = b - a, ac = c - a, ao = -a;
    const V abc = ab.cross(ac);
    if (abc.cross(ac).dot(ao) > 0) {
      if (ac.dot(ao) > 0) {
        simplex_[0] = c, simplex_[1] = a, n_ = 2;
        d = ac.cross(ao).cross(ac);
        return false;
      }
      return edgeAB(a, b, ab, ao, d);
    }
    if (ab.cross(abc).dot(ao) > 0) return edgeAB(a, b, ab, ao, d);
    if (abc.dot(ao) > 0) {
      d = abc;
    } else {  // keep the winding consistent: origin on the other side
      simplex_[0] = b, simplex_[1] = c;
      d = -abc;
    }
    return false;
  }

  bool edgeAB(const V& a, const V& b, const V& ab, const V& ao,
              V& d) {
    if (ab.dot(ao) > 0) {
      simplex_[0] = b, simplex_[1] = a, n_ = 2;
      d = ab.cross(ao).cross(ab);
    } else {
      simplex_[0] = a, n_ = 1;
      d = ao;
    }
    return false;
  }

  const Support& support_;
  V start_, first_, separating_;
  V simplex_[4];
  int n_ = 0;
};

}  // namespace mbm::detail
