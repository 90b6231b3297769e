#include "primitive_path.h"

#include "boolean_gjk.h"
#include "primitive_tests.h"
#include "self_table.h"
#include "world_impl.h"

#include <mbm/kinematics.h>

#include <algorithm>
#ifdef __SSE2__
#include <emmintrin.h>
#endif
#include <cmath>
#include <limits>

namespace mbm::detail {

namespace {

constexpr int kSphere = static_cast<int>(Geom::Primitive::Sphere);
constexpr int kCapsule = static_cast<int>(Geom::Primitive::Capsule);
constexpr int kBox = static_cast<int>(Geom::Primitive::Box);
constexpr int kCylinder = static_cast<int>(Geom::Primitive::Cylinder);

inline double sq(double x) { return x * x; }

// The segment of half length hl along the z axis of a primitive at centre c, rotation R.
inline void axisSegment(const Vec3& c, const Mat3& R, double hl, Vec3& p0, Vec3& p1) {
  const Vec3 e = hl * R.col(2);
  p0 = c - e;
  p1 = c + e;
}

// Whether segment p0-p1 grown by r reaches the box (centre cb, axes Rb, half extents h).
inline bool segmentReachesBox(const Vec3& p0, const Vec3& p1, double r, const Vec3& cb, const Mat3& Rb,
                              const Vec3& h) {
  const Vec3 a = Rb.transpose() * (p0 - cb), b = Rb.transpose() * (p1 - cb);
  for (int k = 0; k < 3; ++k)
    if (std::min(a[k], b[k]) > h[k] + r || std::max(a[k], b[k]) < -h[k] - r) return false;
  return segmentBoxDistanceSquared(a, b, h) <= r * r;
}

inline bool segmentsWithin(const Vec3& p0, const Vec3& p1, const Vec3& q0, const Vec3& q1, double reach) {
  return segmentSegmentDistanceSquared(p0, p1, q0, q1) <= reach * reach;
}

// Bullet's answer for a pair the boolean GJK below leaves unsettled (grazing contacts).
bool bulletHit(const PrimGeom& a, const Vec3& ca, const Mat3& Ra, const PrimGeom& b, const Vec3& cb,
               const Mat3& Rb, double pad, std::uint64_t& fallbacks) {
  ++fallbacks;
  Pose pa = Pose::Identity(), pb = Pose::Identity();
  pa.linear() = Ra;
  pa.translation() = ca;
  pb.linear() = Rb;
  pb.translation() = cb;
  return testPair(*a.geom, toBt(pa), *b.geom, toBt(pb), pad, false).hit;
}

// The point of a primitive's core (sphere: its centre, capsule: its segment; boxes and
// cylinders are their own core) furthest along world direction d.
inline Vec3 coreSupport(const PrimGeom& g, const Vec3& c, const Mat3& R, const Vec3& d) {
  if (g.kind == kSphere) return c;
  const Vec3 l = R.transpose() * d;
  const double z = l.z() >= 0 ? g.half_length : -g.half_length;
  if (g.kind == kCapsule) return c + z * R.col(2);
  if (g.kind == kBox)
    return c + R * Vec3(l.x() >= 0 ? g.half.x() : -g.half.x(), l.y() >= 0 ? g.half.y() : -g.half.y(),
                        l.z() >= 0 ? g.half.z() : -g.half.z());
  const double radial = std::sqrt(l.x() * l.x() + l.y() * l.y());
  if (radial <= 1e-300) return c + z * R.col(2);
  const double k = g.radius / radial;
  return c + R * Vec3(k * l.x(), k * l.y(), z);
}

inline double coreRadius(const PrimGeom& g) { return g.kind <= kCapsule ? g.radius : 0.0; }

// Boolean GJK on the analytic support mappings; Bullet when it does not settle.
bool gjkHit(const PrimGeom& a, const Vec3& ca, const Mat3& Ra, const PrimGeom& b, const Vec3& cb,
            const Mat3& Rb, double pad, std::uint64_t& fallbacks, Vec3* axis) {
  const double inflate = coreRadius(a) + coreRadius(b) + pad;
  auto support = [&](const Vec3& d) {
    Vec3 s = coreSupport(a, ca, Ra, d) - coreSupport(b, cb, Rb, -d);
    if (inflate > 0) s += d.normalized() * inflate;
    return s;
  };
  bool resolved = false;
  BooleanGjk<Vec3, decltype(support)> gjk(support, cb - ca, Vec3::UnitX());
  const bool hit = gjk.intersect(resolved);
  if (resolved && !hit && axis) *axis = Ra.transpose() * gjk.separatingDirection();
  return resolved ? hit : bulletHit(a, ca, Ra, b, cb, Rb, pad, fallbacks);
}

// A cylinder's axes turned by 45 degrees about its own: its box turned so lies around it too,
// and the two boxes leave only 5 % of the area of a cross-section outside the cylinder.
inline Mat3 turned(const Mat3& R) {
  constexpr double k = 0.70710678118654752440;
  Mat3 T;
  T.col(0) = k * (R.col(0) + R.col(1));
  T.col(1) = k * (R.col(1) - R.col(0));
  T.col(2) = R.col(2);
  return T;
}

// Half the extent along n (any length) of a primitive about its centre.
inline double extent(const PrimGeom& g, const Mat3& R, const Vec3& n) {
  const double z = n.dot(R.col(2));
  switch (g.kind) {
    case kSphere:
      return g.radius * n.norm();
    case kCapsule:
      return g.half_length * std::abs(z) + g.radius * n.norm();
    case kCylinder:
      return g.half_length * std::abs(z) + g.radius * std::sqrt(std::max(n.squaredNorm() - z * z, 0.0));
    default:
      return g.half.x() * std::abs(n.dot(R.col(0))) + g.half.y() * std::abs(n.dot(R.col(1))) + g.half.z() * std::abs(z);
  }
}

// Whether axis n (any length) separates two primitives with room for the padding.
inline bool apartAlong(const PrimGeom& a, const Mat3& Ra, const PrimGeom& b, const Mat3& Rb, const Vec3& d,
                       const Vec3& n, double pad) {
  return std::abs(n.dot(d)) > extent(a, Ra, n) + extent(b, Rb, n) + (pad > 0 ? pad * n.norm() : 0.0);
}

// b is a cylinder; a any primitive. The cylinder lies inside the capsule on its axis with its
// radius and inside its box and that box turned about the axis; it holds the capsule of radius
// min(r, hl) on the shortened axis and the square prism of half width r / sqrt(2). Those
// decide most pairs: the rest go to GJK.
bool cylinderHit(const PrimGeom& a, const Vec3& ca, const Mat3& Ra, const PrimGeom& b, const Vec3& cb,
                 const Mat3& Rb, double pad, std::uint64_t& fallbacks, Vec3* axis) {
  constexpr double kInnerSquare = 0.70710678118654752440;
  // The axis that last separated this pair (in a's frame), when the caller keeps one: pairs
  // that stay close without touching are usually apart along it again.
  if (axis && apartAlong(a, Ra, b, Rb, cb - ca, Ra * *axis, pad)) return false;
  Vec3 q0, q1, qi0, qi1;
  axisSegment(cb, Rb, b.half_length, q0, q1);
  const double rb_in = std::min(b.radius, b.half_length);
  axisSegment(cb, Rb, b.half_length - rb_in, qi0, qi1);
  const Vec3 grown = b.half + Vec3::Constant(pad);
  const Vec3 b_inner(kInnerSquare * b.radius, kInnerSquare * b.radius, b.half_length);
  if (a.kind <= kCapsule) {
    Vec3 p0, p1;
    axisSegment(ca, Ra, a.kind == kCapsule ? a.half_length : 0.0, p0, p1);
    const double reach = a.radius + pad;
    if (!segmentsWithin(p0, p1, q0, q1, reach + b.radius)) return false;
    if (!segmentReachesBox(p0, p1, reach, cb, Rb, b.half)) return false;
    if (!segmentReachesBox(p0, p1, reach, cb, turned(Rb), b.half)) return false;
    if (segmentsWithin(p0, p1, qi0, qi1, reach + rb_in)) return true;
    if (segmentReachesBox(p0, p1, reach, cb, Rb, b_inner)) return true;
  } else if (a.kind == kBox) {
    if (!segmentReachesBox(q0, q1, b.radius + pad, ca, Ra, a.half)) return false;
    if (!boxesOverlap(ca, Ra, a.half, cb, Rb, grown)) return false;
    if (!boxesOverlap(ca, Ra, a.half, cb, turned(Rb), grown)) return false;
    if (segmentReachesBox(qi0, qi1, rb_in + pad, ca, Ra, a.half)) return true;
    if (pad <= 0 && boxesOverlap(ca, Ra, a.half, cb, Rb, b_inner)) return true;
  } else {
    Vec3 p0, p1, pi0, pi1;
    axisSegment(ca, Ra, a.half_length, p0, p1);
    if (!segmentsWithin(p0, p1, q0, q1, a.radius + b.radius + pad)) return false;
    const Mat3 Ta = turned(Ra), Tb = turned(Rb);
    if (!boxesOverlap(ca, Ra, a.half, cb, Rb, grown) || !boxesOverlap(ca, Ta, a.half, cb, Rb, grown) ||
        !boxesOverlap(ca, Ra, a.half, cb, Tb, grown) || !boxesOverlap(ca, Ta, a.half, cb, Tb, grown))
      return false;
    const double ra_in = std::min(a.radius, a.half_length);
    axisSegment(ca, Ra, a.half_length - ra_in, pi0, pi1);
    if (segmentsWithin(pi0, pi1, qi0, qi1, ra_in + rb_in + pad)) return true;
    const Vec3 a_inner(kInnerSquare * a.radius, kInnerSquare * a.radius, a.half_length);
    if (pad <= 0 && boxesOverlap(ca, Ra, a_inner, cb, Rb, b_inner)) return true;
  }
  return gjkHit(a, ca, Ra, b, cb, Rb, pad, fallbacks, axis);
}

// Exact unsigned distance from a world point to a world primitive (0 inside).
double pointDistance(const PrimGeom& g, const Vec3& p) {
  const Vec3 q = g.rot.transpose() * (p - g.pos);
  double d = 0.0;
  switch (g.kind) {
    case kSphere:
      d = q.norm() - g.radius;
      break;
    case kCapsule:
      d = std::sqrt(q.x() * q.x() + q.y() * q.y() + sq(std::max(std::abs(q.z()) - g.half_length, 0.0))) - g.radius;
      break;
    case kBox:
      d = std::sqrt(pointBoxDistanceSquared(q, g.half));
      break;
    default:
      d = pointCylinderDistance(q, g.radius, g.half_length);
      break;
  }
  return std::max(d, 0.0);
}

}  // namespace

/// Lower bounds of the distance to the world's geometry on a grid of cells around it: a
/// sphere whose centre lies in a cell reaches no world geometry when its radius plus its
/// centre's distance from the cell's centre is below the bound stored for the cell (the
/// distance to a set changes no faster than the point moves).
struct PrimitivePath::Grid {
  static constexpr int kMaxCells = 24;  // per axis: at most 24^3 floats (54 KiB)
  Vec3 origin = Vec3::Zero();
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();  // bounds of all world geometry
  double cell = 1.0, inv_cell = 1.0;
  int n[3] = {1, 1, 1};
  std::vector<float> bound;  // per cell, x slowest: distance from its centre, rounded down

  /// False when the sphere (c, r) certainly reaches no world geometry.
  bool reaches(const Vec3& c, double r) const {
    // Non-short-circuit operators: the answers at random states are unpredictable branches.
    const Vec3 u = (c - origin) * inv_cell;
    if (!((u.x() >= 0) & (u.y() >= 0) & (u.z() >= 0) & (u.x() < n[0]) & (u.y() < n[1]) & (u.z() < n[2])))
      return sphereReachesBox(c, r, lo, hi);
    const int i = static_cast<int>(u.x()), j = static_cast<int>(u.y()), k = static_cast<int>(u.z());
    const double d = bound[static_cast<std::size_t>((i * n[1] + j) * n[2] + k)];
    const Vec3 centre = origin + cell * Vec3(i + 0.5, j + 0.5, k + 0.5);
    return (d <= r) | ((c - centre).squaredNorm() >= sq(d - r));
  }
};

PrimitivePath::PrimitivePath() = default;
PrimitivePath::~PrimitivePath() = default;

PrimGeom PrimitivePath::describe(const Geom& g) {
  PrimGeom p;
  p.geom = &g;
  p.kind = static_cast<int>(g.primitive);
  p.rot = g.local.linear();
  p.pos = g.local.translation();
  p.rotated = !p.rot.isIdentity(0.0);
  p.radius = g.radius;
  p.half_length = g.half_length;
  switch (g.primitive) {
    case Geom::Primitive::Sphere:
      p.half = Vec3::Constant(g.radius);
      p.bound = g.radius;
      break;
    case Geom::Primitive::Capsule:
      p.half = Vec3(g.radius, g.radius, g.half_length + g.radius);
      p.bound = g.half_length + g.radius;
      break;
    case Geom::Primitive::Box:
      p.half = g.half;
      p.bound = g.half.norm();
      break;
    case Geom::Primitive::Cylinder:
      p.half = Vec3(g.radius, g.radius, g.half_length);
      p.bound = std::hypot(g.radius, g.half_length);
      break;
    case Geom::Primitive::None:
      break;
  }
  return p;
}

std::unique_ptr<const PrimitivePath> PrimitivePath::build(const CollisionWorldImpl& w) {
  if (!w.options.primitive_fast_path) return nullptr;
  for (const auto& g : w.robot_geoms)
    if (g.geom->primitive == Geom::Primitive::None) return nullptr;
  for (const auto& g : w.world_geoms)
    if (g.geom->primitive == Geom::Primitive::None) return nullptr;

  std::unique_ptr<PrimitivePath> path(new PrimitivePath());
  PrimitivePath& p = *path;
  p.w_ = &w;
  p.pad_ = w.options.padding;
  p.robot_.resize(w.robot_geoms.size());
  double max_body = 0.0;
  for (const RobotBody& rb : w.robot_bodies) {
    // Bounding sphere of the geometries' bounding spheres (often tighter than the general
    // path's sphere around their boxes).
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
    for (int g = rb.first; g < rb.last; ++g) {
      PrimGeom& pg = p.robot_[static_cast<std::size_t>(g)];
      pg = describe(*w.robot_geoms[static_cast<std::size_t>(g)].geom);
      pg.link = rb.link;
      lo = lo.cwiseMin(pg.pos - Vec3::Constant(pg.bound));
      hi = hi.cwiseMax(pg.pos + Vec3::Constant(pg.bound));
    }
    RobotBodyBound bb;
    bb.centre = 0.5 * (lo + hi);
    for (int g = rb.first; g < rb.last; ++g) {
      const PrimGeom& pg = p.robot_[static_cast<std::size_t>(g)];
      bb.radius = std::max(bb.radius, (pg.pos - bb.centre).norm() + pg.bound);
    }
    if (bb.radius > rb.sphere_radius) {  // the general path's sphere is the tighter one
      bb.centre = rb.sphere_center;
      bb.radius = rb.sphere_radius;
    }
    max_body = std::max(max_body, bb.radius);
    p.body_bound_.push_back(bb);
    p.body_reach_.push_back(bb.radius + p.pad_);
    p.body_link_.push_back(rb.link);
  }
  for (const auto& g : w.world_geoms) p.world_.push_back(describe(*g.geom));
  if (w.voxel_geom) p.voxel_ = describe(*w.voxel_geom);
  // Self pairs nearest in the kinematic tree first.
  for (const int pi : selfPairsNearestFirst(w)) {
    const BodyPair& bp = w.self_pairs[static_cast<std::size_t>(pi)];
    const double reach = p.body_bound_[static_cast<std::size_t>(bp.a)].radius +
                         p.body_bound_[static_cast<std::size_t>(bp.b)].radius + p.pad_;
    p.self_reach2_.push_back(reach * reach);
    p.self_a_.push_back(bp.a);
    p.self_b_.push_back(bp.b);
    p.self_offset_.push_back(p.self_geom_pairs_);
    const RobotBody& ra = w.robot_bodies[static_cast<std::size_t>(bp.a)];
    const RobotBody& rb = w.robot_bodies[static_cast<std::size_t>(bp.b)];
    p.self_geom_pairs_ += (ra.last - ra.first) * (rb.last - rb.first);
    std::shared_ptr<const SelfTable> table;
    if (!w.bodies[static_cast<std::size_t>(ra.body)].attached && !w.bodies[static_cast<std::size_t>(rb.body)].attached) {
      auto geoms = [&](const RobotBody& r) {
        std::vector<const PrimGeom*> g;
        for (int k = r.first; k < r.last; ++k) g.push_back(&p.robot_[static_cast<std::size_t>(k)]);
        return g;
      };
      table = selfTable(w, ra.link, rb.link, geoms(ra), geoms(rb), p.pad_);
    }
    p.self_table_.push_back(std::move(table));
  }


  if (!p.world_.empty()) {
    auto grid = std::make_unique<Grid>();
    Grid& G = *grid;
    G.lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    G.hi = -G.lo;
    std::vector<Vec3> box_lo, box_hi;  // each world geometry's bounds
    for (const PrimGeom& g : p.world_) {
      const Vec3 h = g.rot.cwiseAbs() * g.half;
      box_lo.push_back(g.pos - h);
      box_hi.push_back(g.pos + h);
      G.lo = G.lo.cwiseMin(g.pos - h);
      G.hi = G.hi.cwiseMax(g.pos + h);
    }
    // Spheres farther than the margin from the world's bounds are culled by those bounds.
    const double margin = max_body + p.pad_ + 1e-3;
    const Vec3 extent = (G.hi - G.lo) + Vec3::Constant(2 * margin);
    G.cell = extent.maxCoeff() / Grid::kMaxCells;
    G.inv_cell = 1.0 / G.cell;
    for (int k = 0; k < 3; ++k) G.n[k] = std::clamp(static_cast<int>(std::ceil(extent[k] / G.cell)), 1, Grid::kMaxCells);
    G.origin = G.lo - Vec3::Constant(margin);
    G.bound.resize(static_cast<std::size_t>(G.n[0] * G.n[1] * G.n[2]));
    for (int i = 0; i < G.n[0]; ++i)
      for (int j = 0; j < G.n[1]; ++j)
        for (int k = 0; k < G.n[2]; ++k) {
          const Vec3 c = G.origin + G.cell * Vec3(i + 0.5, j + 0.5, k + 0.5);
          double d = std::numeric_limits<double>::infinity();
          for (std::size_t k = 0; k < p.world_.size(); ++k) {
            // A geometry whose bounds are farther than the nearest so far cannot be nearer.
            const Vec3 out = (box_lo[k] - c).cwiseMax(c - box_hi[k]).cwiseMax(0.0);
            if (out.squaredNorm() < d * d) d = std::min(d, pointDistance(p.world_[k], c));
          }
          // Rounded down, less a margin for the rounding of the checks' own arithmetic.
          d = std::max(d * (1 - 1e-9) - 1e-9, 0.0);
          float f = static_cast<float>(d);
          if (static_cast<double>(f) > d) f = std::nextafter(f, 0.0f);
          G.bound[static_cast<std::size_t>((i * G.n[1] + j) * G.n[2] + k)] = f;
        }
    p.grid_ = std::move(grid);
  }
  return path;
}

void PrimitivePath::initScratch(PrimitiveScratch& s) const {
  s.pose_stamp.assign(robot_.size(), 0);
  s.centre.assign(robot_.size(), Vec3::Zero());
  s.rot.assign(robot_.size(), Mat3::Identity());
  s.body_xyz.assign(3 * body_bound_.size(), 0.0);
  s.body_stamp.assign(body_bound_.size(), 0);
  s.axes.assign(static_cast<std::size_t>(self_geom_pairs_), Vec3::UnitX());
}

bool PrimitivePath::pairHit(const PrimGeom& a, const Vec3& ca, const Mat3& Ra, const PrimGeom& b, const Vec3& cb,
                            const Mat3& Rb, double pad, std::uint64_t& fallbacks, Vec3* axis) {
  if (a.kind > b.kind) return pairHit(b, cb, Rb, a, ca, Ra, pad, fallbacks, axis);
  switch (b.kind) {
    case kSphere:
      return (ca - cb).squaredNorm() <= sq(a.radius + b.radius + pad);
    case kCapsule: {
      Vec3 p0, p1, q0, q1;
      axisSegment(ca, Ra, a.kind == kCapsule ? a.half_length : 0.0, p0, p1);
      axisSegment(cb, Rb, b.half_length, q0, q1);
      return segmentsWithin(p0, p1, q0, q1, a.radius + b.radius + pad);
    }
    case kBox: {
      if (a.kind <= kCapsule) {
        Vec3 p0, p1;
        axisSegment(ca, Ra, a.kind == kCapsule ? a.half_length : 0.0, p0, p1);
        return segmentReachesBox(p0, p1, a.radius + pad, cb, Rb, b.half);
      }
      // Two boxes: exact without padding; with it, the grown box is a bound and the box
      // itself holds less than the padded box.
      if (!boxesOverlap(ca, Ra, a.half + Vec3::Constant(pad), cb, Rb, b.half)) return false;
      if (pad <= 0 || boxesOverlap(ca, Ra, a.half, cb, Rb, b.half)) return true;
      return gjkHit(a, ca, Ra, b, cb, Rb, pad, fallbacks, nullptr);
    }
    default:
      return cylinderHit(a, ca, Ra, b, cb, Rb, pad, fallbacks, axis);
  }
}

std::uint64_t PrimitivePath::selfSurvivors(std::size_t first, std::size_t count, const double* bx, const double* by,
                                           const double* bz) const {
  // Bit k: self pair first + k within reach of its two body spheres. Two pairs at a time with
  // SSE2 (the same operations as the scalar loop, so the same answers).
  const int* A = self_a_.data() + first;
  const int* B = self_b_.data() + first;
  const double* R2 = self_reach2_.data() + first;
  std::uint64_t mask = 0;
  std::size_t k = 0;
#ifdef __SSE2__
  for (; k + 2 <= count; k += 2) {
    const int a0 = A[k], a1 = A[k + 1], b0 = B[k], b1 = B[k + 1];
    const __m128d dx = _mm_sub_pd(_mm_set_pd(bx[a1], bx[a0]), _mm_set_pd(bx[b1], bx[b0]));
    const __m128d dy = _mm_sub_pd(_mm_set_pd(by[a1], by[a0]), _mm_set_pd(by[b1], by[b0]));
    const __m128d dz = _mm_sub_pd(_mm_set_pd(bz[a1], bz[a0]), _mm_set_pd(bz[b1], bz[b0]));
    const __m128d d2 = _mm_add_pd(_mm_add_pd(_mm_mul_pd(dx, dx), _mm_mul_pd(dy, dy)), _mm_mul_pd(dz, dz));
    const int hits = _mm_movemask_pd(_mm_cmple_pd(d2, _mm_loadu_pd(R2 + k)));
    mask |= static_cast<std::uint64_t>(hits) << k;
  }
#endif
  for (; k < count; ++k) {
    const double dx = bx[A[k]] - bx[B[k]], dy = by[A[k]] - by[B[k]], dz = bz[A[k]] - bz[B[k]];
    mask |= static_cast<std::uint64_t>(dx * dx + dy * dy + dz * dz <= R2[k]) << k;
  }
  return mask;
}

std::uint64_t PrimitivePath::worldSurvivors(std::size_t first, std::size_t count, const double* bx, const double* by,
                                            const double* bz) const {
  // Bit k: body first + k may reach world geometry (Grid::reaches on its bounding sphere), two
  // bodies at a time with SSE2.
  const Grid& G = *grid_;
  std::uint64_t mask = 0;
  std::size_t k = 0;
#ifdef __SSE2__
  const __m128d zero = _mm_setzero_pd(), inv = _mm_set1_pd(G.inv_cell), cell = _mm_set1_pd(G.cell);
  __m128d n[3], top[3], origin[3], centre0[3], lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    n[a] = _mm_set1_pd(G.n[a]);
    top[a] = _mm_set1_pd(G.n[a] - 1);
    origin[a] = _mm_set1_pd(G.origin[a]);
    centre0[a] = _mm_set1_pd(G.origin[a] + 0.5 * G.cell);  // cell 0's centre
    lo[a] = _mm_set1_pd(G.lo[a]);
    hi[a] = _mm_set1_pd(G.hi[a]);
  }
  const double* reach = body_reach_.data() + first;
  for (; k + 2 <= count; k += 2) {
    const std::size_t b = first + k;
    const __m128d c[3] = {_mm_loadu_pd(bx + b), _mm_loadu_pd(by + b), _mm_loadu_pd(bz + b)};
    const __m128d r = _mm_loadu_pd(reach + k);
    __m128d inside = _mm_castsi128_pd(_mm_set1_epi32(-1));
    __m128d cellf[3], box2 = zero, dist2 = zero;
    for (int a = 0; a < 3; ++a) {
      const __m128d u = _mm_mul_pd(_mm_sub_pd(c[a], origin[a]), inv);
      inside = _mm_and_pd(inside, _mm_and_pd(_mm_cmpge_pd(u, zero), _mm_cmplt_pd(u, n[a])));
      // The cell (clamped, for the lanes outside the grid, whose answer comes from the box).
      cellf[a] = _mm_cvtepi32_pd(_mm_cvttpd_epi32(_mm_min_pd(_mm_max_pd(u, zero), top[a])));
      const __m128d e = _mm_sub_pd(c[a], _mm_add_pd(centre0[a], _mm_mul_pd(cell, cellf[a])));
      dist2 = _mm_add_pd(dist2, _mm_mul_pd(e, e));
      // Outside the grid: the distance to the world's bounds.
      const __m128d d = _mm_max_pd(_mm_max_pd(_mm_sub_pd(lo[a], c[a]), _mm_sub_pd(c[a], hi[a])), zero);
      box2 = _mm_add_pd(box2, _mm_mul_pd(d, d));
    }
    const __m128d index = _mm_add_pd(_mm_mul_pd(_mm_add_pd(_mm_mul_pd(cellf[0], n[1]), cellf[1]), n[2]), cellf[2]);
    const __m128i ii = _mm_cvttpd_epi32(index);
    const int i0 = _mm_cvtsi128_si32(ii), i1 = _mm_cvtsi128_si32(_mm_shuffle_epi32(ii, 1));
    const __m128d d = _mm_set_pd(G.bound[static_cast<std::size_t>(i1)], G.bound[static_cast<std::size_t>(i0)]);
    const __m128d gap = _mm_sub_pd(d, r);
    const __m128d grid_reach = _mm_or_pd(_mm_cmple_pd(d, r), _mm_cmpge_pd(dist2, _mm_mul_pd(gap, gap)));
    const __m128d box_reach = _mm_cmple_pd(box2, _mm_mul_pd(r, r));
    const __m128d hit = _mm_or_pd(_mm_and_pd(inside, grid_reach), _mm_andnot_pd(inside, box_reach));
    mask |= static_cast<std::uint64_t>(_mm_movemask_pd(hit)) << k;
  }
#endif
  for (; k < count; ++k) {
    const std::size_t b = first + k;
    mask |= static_cast<std::uint64_t>(G.reaches(Vec3(bx[b], by[b], bz[b]), body_reach_[b])) << k;
  }
  return mask;
}

bool PrimitivePath::inCollision(const KinematicState& state, PrimitiveScratch& s) const {
  const CollisionWorldImpl& w = *w_;
  const std::uint64_t now = ++s.now;
  const double pad = pad_;
  const std::size_t bodies = body_bound_.size();
  // Centres of the body spheres and of the geometries: plain loops over raw arrays (through
  // the vectors, the compiler reloads every size and pointer after each store).
  const Pose* poses = state.linkPoses().data();
  double* bx = s.body_xyz.data();  // body centres as x, y, z arrays, for the pair masks
  double* by = bx + bodies;
  double* bz = by + bodies;
  const RobotBodyBound* bound = body_bound_.data();
  const int* body_link = body_link_.data();
  for (std::size_t b = 0; b < bodies; ++b) {
    const double* M = poses[body_link[b]].matrix().data();
    const Vec3& c = bound[b].centre;
    const double x = M[0] * c.x() + M[4] * c.y() + M[8] * c.z() + M[12];
    const double y = M[1] * c.x() + M[5] * c.y() + M[9] * c.z() + M[13];
    const double z = M[2] * c.x() + M[6] * c.y() + M[10] * c.z() + M[14];
    bx[b] = x;
    by[b] = y;
    bz[b] = z;
  }
  // The geometries' centres, per body when it first survives a culling test.
  const PrimGeom* rg = robot_.data();
  Vec3* centre = s.centre.data();
  std::uint64_t* body_stamp = s.body_stamp.data();
  auto centres = [&](std::size_t body) {
    if (body_stamp[body] == now) return;
    body_stamp[body] = now;
    const RobotBody& rb = w.robot_bodies[body];
    for (auto g = static_cast<std::size_t>(rb.first); g < static_cast<std::size_t>(rb.last); ++g) {
      const double* M = poses[rg[g].link].matrix().data();
      const Vec3& c = rg[g].pos;
      centre[g] = Vec3(M[0] * c.x() + M[4] * c.y() + M[8] * c.z() + M[12],
                       M[1] * c.x() + M[5] * c.y() + M[9] * c.z() + M[13],
                       M[2] * c.x() + M[6] * c.y() + M[10] * c.z() + M[14]);
    }
  };
  // World rotation of robot geometry g, computed once per check when first asked.
  auto rotation = [&](int g) -> const Mat3& {
    const auto i = static_cast<std::size_t>(g);
    if (s.pose_stamp[i] != now) {
      s.pose_stamp[i] = now;
      const Pose& L = state.linkPose(robot_[i].link);
      if (robot_[i].rotated)
        s.rot[i].noalias() = L.linear() * robot_[i].rot;
      else
        s.rot[i] = L.linear();
    }
    return s.rot[i];
  };
  // The first culling test of every body pair (self) or body (world) runs without branches
  // into a mask, 64 at a time (selfSurvivors, worldSurvivors); only the survivors are visited.

  if (w.options.check_self) {
    const double* q = state.positions().data();
    const std::size_t pairs = self_a_.size();
    for (std::size_t first = 0; first < pairs; first += 64) {
      std::uint64_t mask = selfSurvivors(first, std::min<std::size_t>(64, pairs - first), bx, by, bz);
      for (; mask != 0; mask &= mask - 1) {
        const std::size_t pair = first + static_cast<std::size_t>(__builtin_ctzll(mask));
        const SelfTable* table = self_table_[pair].get();
        const int cell = table ? table->cell(q) : -1;
        if (cell >= 0 && table->clears(table->geom_pairs, cell)) continue;
        const auto ia = static_cast<std::size_t>(self_a_[pair]), ib = static_cast<std::size_t>(self_b_[pair]);
        centres(ia);
        centres(ib);
        const Vec3 sb(bx[ib], by[ib], bz[ib]);
        const double rb_reach = body_bound_[ib].radius + pad;
        const RobotBody& ra = w.robot_bodies[ia];
        const RobotBody& rb = w.robot_bodies[ib];
        const int nb = rb.last - rb.first;
        for (int ga = ra.first; ga < ra.last; ++ga) {
          const PrimGeom& pa = robot_[static_cast<std::size_t>(ga)];
          const Vec3& ca = s.centre[static_cast<std::size_t>(ga)];
          if ((ca - sb).squaredNorm() > sq(pa.bound + rb_reach)) continue;
          for (int gb = rb.first; gb < rb.last; ++gb) {
            if (cell >= 0 && table->clears((ga - ra.first) * nb + (gb - rb.first), cell)) continue;
            const PrimGeom& pb = robot_[static_cast<std::size_t>(gb)];
            const Vec3& cb = s.centre[static_cast<std::size_t>(gb)];
            if ((ca - cb).squaredNorm() > sq(pa.bound + pb.bound + pad)) continue;
            const Mat3& Ra = rotation(ga);
            const Mat3& Rb = rotation(gb);
            // A box, or a cylinder's box, against the other's bounding sphere: tighter than two
            // spheres, cheaper than the pair test.
            if (pb.kind >= kBox && pointBoxDistanceSquared(Rb.transpose() * (ca - cb), pb.half) > sq(pa.bound + pad))
              continue;
            if (pa.kind >= kBox && pointBoxDistanceSquared(Ra.transpose() * (cb - ca), pa.half) > sq(pb.bound + pad))
              continue;
            Vec3* axis = &s.axes[static_cast<std::size_t>(self_offset_[pair] + (ga - ra.first) * nb + (gb - rb.first))];
            if (pairHit(pa, ca, Ra, pb, cb, Rb, pad, s.fallbacks, axis)) return true;
          }
        }
      }
    }
  }
  if (w.options.check_world && grid_) {
    const Grid& grid = *grid_;
    for (std::size_t first = 0; first < bodies; first += 64) {
      std::uint64_t mask = worldSurvivors(first, std::min<std::size_t>(64, bodies - first), bx, by, bz);
      for (; mask != 0; mask &= mask - 1) {
        const std::size_t body = first + static_cast<std::size_t>(__builtin_ctzll(mask));
        centres(body);
        const RobotBody& rb = w.robot_bodies[body];
        for (int g = rb.first; g < rb.last; ++g) {
          const PrimGeom& pg = robot_[static_cast<std::size_t>(g)];
          const Vec3& c = s.centre[static_cast<std::size_t>(g)];
          const double reach = pg.bound + pad;
          if (!grid.reaches(c, reach)) continue;
          for (int pi = w.world_pairs_begin[body]; pi < w.world_pairs_begin[body + 1]; ++pi) {
            const WorldBody& wb = w.world_bodies[static_cast<std::size_t>(w.world_pairs[static_cast<std::size_t>(pi)].b)];
            if (!sphereReachesBox(c, reach, wb.lo, wb.hi)) continue;
            for (int og = wb.first; og < wb.last; ++og) {
              const PrimGeom& o = world_[static_cast<std::size_t>(og)];
              if (pointBoxDistanceSquared(o.rot.transpose() * (c - o.pos), o.half) > reach * reach) continue;
              if (pairHit(pg, c, rotation(g), o, o.pos, o.rot, pad, s.fallbacks)) return true;
            }
          }
        }
      }
    }
  }
  if (w.options.check_world && w.octomap) {
    // The octomap's voxels: body spheres, then geometry spheres through the map's distance
    // field, then each voxel the geometry's padded box meets (in the map's frame).
    const VoxelMap& vm = *w.octomap;
    const Vec3 half = Vec3::Constant(vm.half());
    for (std::size_t body = 0; body < bodies; ++body) {
      if (!w.octomap_checked[body]) continue;
      if (!vm.reaches(vm.toMap(Vec3(bx[body], by[body], bz[body])), body_reach_[body])) continue;
      centres(body);
      const RobotBody& rb = w.robot_bodies[body];
      for (int g = rb.first; g < rb.last; ++g) {
        const PrimGeom& pg = robot_[static_cast<std::size_t>(g)];
        const Vec3 c = vm.toMap(s.centre[static_cast<std::size_t>(g)]);
        const double reach = pg.bound + pad;
        if (!vm.reaches(c, reach)) continue;
        // A primitive's centre is inside it: in an occupied cell, it collides.
        if (vm.occupiedAt(c)) return true;
        const Mat3 R = vm.toMap(rotation(g));
        const Vec3 h = R.cwiseAbs() * pg.half + Vec3::Constant(pad);
        if (vm.forEachIn(c - h, c + h, [&](const Vec3& v) {
              if (pointBoxDistanceSquared(c - v, half) > reach * reach) return false;
              return pairHit(pg, c, R, voxel_, v, Mat3::Identity(), pad, s.fallbacks);
            }))
          return true;
      }
    }
  }
  return false;
}

}  // namespace mbm::detail
