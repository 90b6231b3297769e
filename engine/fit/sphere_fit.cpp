// Enclosing sphere models of robot links (sphere_model.h): each link's collision geometry as
// convex solids, parted by a grid of cells into convex pieces (a cell clipped by a solid's
// planes), the cells grouped, each group given the smallest sphere holding its pieces.
//
// Why it encloses: every point of a solid lies in some cell of the grid (the grid covers the
// solids' bounds), so in that cell's piece of the solid (a cell is dropped only when a plane of
// a polytope holding the solid puts the whole cell outside, or clipping leaves nothing); every
// kept cell is in one group, and the group's sphere holds every vertex of its pieces, so the
// pieces themselves (a ball holding points holds their convex hull). A piece of a round solid
// also lies within the solid's farthest-point distance of the centre, whichever is less.
// Radii are measured so, grown by SphereFitOptions::grow and rounded outwards.
#include "fit_detail.h"

#include <mbm/error.h>
#include <mbm/primitive_fit.h>
#include <mbm/sphere_model.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <exception>
#include <mutex>
#include <numbers>
#include <thread>
#include <unordered_map>

namespace mbm {

using namespace fit_detail;

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// Tangent planes of round shapes: about a cylinder's or cone's axis (the polygon's corners
// stand 1 / cos(pi / 128) - 1 = 0.03 % of the radius off the surface), and a Fibonacci spread
// of directions for a sphere (about 0.1 %). Final radii are bounded by the exact shapes as
// well (Solid::farthest), so this slack only matters where a sphere ends inside a shape.
constexpr int kRoundSides = 128;
constexpr int kSphereDirections = 2000;

// n . x <= d, |n| = 1.
struct HalfSpace {
  Vec3 n = Vec3::UnitZ();
  double d = 0.0;
};

// One collision geometry in the link frame: a polytope holding it (exactly it for boxes and
// mesh hulls), the bounds of the geometry itself, and for round shapes the shape (for exact
// farthest-point distances).
struct Solid {
  enum class Kind { Polytope, Ball, Cylinder, Cone };
  Kind kind = Kind::Polytope;
  std::vector<HalfSpace> planes;
  Vec3 lo = Vec3::Zero(), hi = Vec3::Zero();
  Vec3 centre = Vec3::Zero();  // ball centre; cylinder or cone centre
  Vec3 axis = Vec3::UnitZ();   // cylinder or cone axis (apex along +axis)
  double radius = 0.0, half_length = 0.0;

  // Largest distance from p to a point of the geometry itself (+inf for polytopes, whose
  // pieces are exact).
  double farthest(const Vec3& p) const {
    const auto rim = [&](const Vec3& m) {  // farthest point of the circle about `axis` at m
      const Vec3 w = p - m;
      const double z = axis.dot(w);
      const double side = (w - z * axis).norm() + radius;
      return std::sqrt(z * z + side * side);
    };
    switch (kind) {
      case Kind::Polytope: return kInf;
      case Kind::Ball: return (p - centre).norm() + radius;
      case Kind::Cylinder: return std::max(rim(centre + half_length * axis), rim(centre - half_length * axis));
      case Kind::Cone: return std::max((p - (centre + half_length * axis)).norm(), rim(centre - half_length * axis));
    }
    return kInf;
  }
};

void tangentCircle(Solid& s, const Pose& origin, double height_for_normal) {
  // Planes tangent about the axis: n = cos t e1 + sin t e2 (+ radius / height a for a cone).
  const Mat3& R = origin.linear();
  for (int j = 0; j < kRoundSides; ++j) {
    const double t = 2.0 * std::numbers::pi * j / kRoundSides;
    const Vec3 u = std::cos(t) * R.col(0) + std::sin(t) * R.col(1);
    HalfSpace h;
    if (s.kind == Solid::Kind::Cylinder) {
      h.n = u;
      h.d = u.dot(s.centre) + s.radius;
    } else {  // cone: through the apex and the base rim point along u
      h.n = (height_for_normal * u + s.radius * s.axis).normalized();
      h.d = h.n.dot(s.centre + s.half_length * s.axis);
    }
    s.planes.push_back(h);
  }
}

// The convex solid of one collision geometry, in the link frame; false when it holds nothing
// (an empty mesh).
bool makeSolid(const LinkGeometry& g, const std::string& where, Solid& s) {
  const Shape& shape = g.shape;
  const Pose& o = g.origin;
  const Mat3& R = o.linear();
  const Vec3 t = o.translation();
  const auto& d = shape.dimensions;
  const auto need = [&](std::size_t n) {
    if (d.size() < n) throw InputError(where, "", "a " + to_string(shape.type) + " needs " + std::to_string(n) + " dimensions");
  };
  switch (shape.type) {
    case Shape::Type::Box: {
      need(3);
      const Vec3 half(d[0] / 2, d[1] / 2, d[2] / 2);
      Vec3 ext = Vec3::Zero();
      for (int k = 0; k < 3; ++k) {
        const Vec3 n = R.col(k);
        s.planes.push_back({n, n.dot(t) + half[k]});
        s.planes.push_back({-n, -n.dot(t) + half[k]});
        ext += n.cwiseAbs() * half[k];
      }
      s.lo = t - ext;
      s.hi = t + ext;
      return true;
    }
    case Shape::Type::Sphere: {
      need(1);
      s.kind = Solid::Kind::Ball;
      s.centre = t;
      s.radius = d[0];
      const double golden = std::numbers::pi * (3.0 - std::sqrt(5.0));
      for (int i = 0; i < kSphereDirections; ++i) {
        const double z = 1.0 - (2.0 * i + 1.0) / kSphereDirections;
        const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
        const Vec3 u(r * std::cos(golden * i), r * std::sin(golden * i), z);
        s.planes.push_back({u, u.dot(t) + s.radius});
      }
      for (int k = 0; k < 3; ++k) {
        s.planes.push_back({Vec3::Unit(k), t[k] + s.radius});
        s.planes.push_back({-Vec3::Unit(k), -t[k] + s.radius});
      }
      s.lo = t - Vec3::Constant(s.radius);
      s.hi = t + Vec3::Constant(s.radius);
      return true;
    }
    case Shape::Type::Cylinder:
    case Shape::Type::Cone: {
      need(2);
      const bool cone = shape.type == Shape::Type::Cone;
      s.kind = cone ? Solid::Kind::Cone : Solid::Kind::Cylinder;
      s.centre = t;
      s.axis = R.col(2);
      s.half_length = d[0] / 2;
      s.radius = d[1];
      s.planes.push_back({-s.axis, -s.axis.dot(t) + s.half_length});
      if (!cone) s.planes.push_back({s.axis, s.axis.dot(t) + s.half_length});
      tangentCircle(s, o, d[0]);
      // A circle of radius r about unit axis a reaches r sqrt(1 - a_k^2) along axis k.
      const Vec3 disc = s.radius * (Vec3::Ones() - s.axis.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
      const Vec3 top = t + s.half_length * s.axis, bottom = t - s.half_length * s.axis;
      s.lo = (bottom - disc).cwiseMin(cone ? top : Vec3(top - disc));
      s.hi = (bottom + disc).cwiseMax(cone ? top : Vec3(top + disc));
      return true;
    }
    case Shape::Type::Mesh: {
      MBM_ASSERT(shape.mesh != nullptr);
      if (shape.mesh->vertices.empty()) return false;
      std::vector<Vec3> points;
      points.reserve(shape.mesh->vertices.size());
      for (const Vec3& v : shape.mesh->vertices) points.push_back(o * v);
      ConvexHull hull = convexHull(points);
      if (hull.triangles.empty()) {
        // Flat or tiny: thickened by 1 um each way, which holds it and has a volume.
        std::vector<Vec3> thick;
        for (const Vec3& p : points) {
          thick.push_back(p);
          for (int k = 0; k < 3; ++k)
            for (double sgn : {-1.0, 1.0}) thick.push_back(p + sgn * 1e-6 * Vec3::Unit(k));
        }
        hull = convexHull(thick);
        MBM_ASSERT(!hull.triangles.empty());
      }
      s.lo = s.hi = hull.vertices[0];
      for (const Vec3& v : hull.vertices) {
        s.lo = s.lo.cwiseMin(v);
        s.hi = s.hi.cwiseMax(v);
      }
      const double scale = std::max((s.hi - s.lo).norm(), 1e-9);
      for (const auto& tri : hull.triangles) {
        const Vec3& a = hull.vertices[tri[0]];
        Vec3 n = (hull.vertices[tri[1]] - a).cross(hull.vertices[tri[2]] - a);
        // A sliver's normal is noise; leaving its plane out only makes the polytope larger.
        if (!(n.norm() > 1e-12 * scale * scale)) continue;
        n.normalize();
        double off = n.dot(a);
        for (const Vec3& v : hull.vertices) off = std::max(off, n.dot(v));  // every vertex inside
        s.planes.push_back({n, off});
      }
      return true;
    }
    case Shape::Type::Plane:
      throw InputError(where, "", "a plane has no enclosing sphere (expected boxes, spheres, cylinders, cones or meshes)");
  }
  return false;
}

double geometryVolume(const LinkGeometry& g) {
  const auto& d = g.shape.dimensions;
  switch (g.shape.type) {
    case Shape::Type::Box: return d.size() >= 3 ? d[0] * d[1] * d[2] : 0.0;
    case Shape::Type::Sphere: return d.size() >= 1 ? 4.0 / 3.0 * std::numbers::pi * d[0] * d[0] * d[0] : 0.0;
    case Shape::Type::Cylinder: return d.size() >= 2 ? std::numbers::pi * d[1] * d[1] * d[0] : 0.0;
    case Shape::Type::Cone: return d.size() >= 2 ? std::numbers::pi * d[1] * d[1] * d[0] / 3.0 : 0.0;
    case Shape::Type::Mesh: return g.shape.mesh && !g.shape.mesh->vertices.empty() ? volume(convexHull(g.shape.mesh->vertices)) : 0.0;
    case Shape::Type::Plane: return 0.0;
  }
  return 0.0;
}

// ---- a cell clipped by planes -----------------------------------------------------------

// A convex polytope: vertices and faces (cycles of vertex indices, either orientation).
struct Poly {
  std::vector<Vec3> v;
  std::vector<std::vector<int>> faces;
};

Poly boxPoly(const Vec3& lo, const Vec3& hi) {
  Poly p;
  for (int i = 0; i < 8; ++i) p.v.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  p.faces = {{0, 2, 3, 1}, {4, 5, 7, 6}, {0, 1, 5, 4}, {2, 6, 7, 3}, {0, 4, 6, 2}, {1, 3, 7, 5}};
  return p;
}

// Keeps the part of p with n . x <= d. Vertices within eps of the plane count as on it (kept),
// so nothing within eps outside is lost.
void clip(Poly& p, const HalfSpace& h, double eps) {
  const std::size_t nv = p.v.size();
  std::vector<double> s(nv);
  bool out = false, in = false;
  for (std::size_t i = 0; i < nv; ++i) {
    s[i] = h.n.dot(p.v[i]) - h.d;
    out = out || s[i] > eps;
    in = in || s[i] <= eps;
  }
  if (!out) return;
  if (!in) {
    p = {};
    return;
  }
  Poly q;
  std::vector<int> kept(nv, -1);
  std::vector<char> on;  // per vertex of q: on the plane
  const auto keep = [&](int i) {
    if (kept[static_cast<std::size_t>(i)] < 0) {
      kept[static_cast<std::size_t>(i)] = static_cast<int>(q.v.size());
      q.v.push_back(p.v[static_cast<std::size_t>(i)]);
      on.push_back(s[static_cast<std::size_t>(i)] >= -eps);
    }
    return kept[static_cast<std::size_t>(i)];
  };
  std::vector<std::array<int, 3>> cuts;  // (lower vertex, upper vertex, new vertex)
  const auto cut = [&](int a, int b) {
    const int lo = std::min(a, b), hi = std::max(a, b);
    for (const auto& c : cuts)
      if (c[0] == lo && c[1] == hi) return c[2];
    const double sa = s[static_cast<std::size_t>(lo)], sb = s[static_cast<std::size_t>(hi)];
    const Vec3& va = p.v[static_cast<std::size_t>(lo)];
    const Vec3& vb = p.v[static_cast<std::size_t>(hi)];
    q.v.push_back(va + (vb - va) * (sa / (sa - sb)));
    on.push_back(1);
    cuts.push_back({lo, hi, static_cast<int>(q.v.size()) - 1});
    return cuts.back()[2];
  };
  for (const auto& f : p.faces) {
    std::vector<int> g;
    const std::size_t m = f.size();
    for (std::size_t k = 0; k < m; ++k) {
      const int a = f[k], b = f[(k + 1) % m];
      const double sa = s[static_cast<std::size_t>(a)], sb = s[static_cast<std::size_t>(b)];
      if (sa <= eps) g.push_back(keep(a));
      if ((sa < -eps && sb > eps) || (sa > eps && sb < -eps)) g.push_back(cut(a, b));
    }
    g.erase(std::unique(g.begin(), g.end()), g.end());
    while (g.size() > 1 && g.front() == g.back()) g.pop_back();
    if (g.size() >= 3) q.faces.push_back(std::move(g));
  }
  // The cap: the vertices on the plane, in angular order about their centroid.
  std::vector<int> cap;
  for (std::size_t i = 0; i < q.v.size(); ++i)
    if (on[i]) cap.push_back(static_cast<int>(i));
  if (cap.size() >= 3) {
    Vec3 e1, e2;
    tangentBasis(h.n, e1, e2);
    Vec3 c = Vec3::Zero();
    for (int i : cap) c += q.v[static_cast<std::size_t>(i)];
    c /= static_cast<double>(cap.size());
    std::vector<std::pair<double, int>> order;
    for (int i : cap) {
      const Vec3 w = q.v[static_cast<std::size_t>(i)] - c;
      order.emplace_back(std::atan2(w.dot(e2), w.dot(e1)), i);
    }
    std::sort(order.begin(), order.end());
    cap.clear();
    for (const auto& [angle, i] : order) cap.push_back(i);
    q.faces.push_back(std::move(cap));
  }
  p = std::move(q);
}

// ---- cells ------------------------------------------------------------------------------

// The part of one solid inside one cell: the vertices of (polytope of the solid) ∩ cell.
struct Piece {
  int solid = 0;
  bool full = false;  // the whole cell (points: its corners)
  std::vector<Vec3> points;
};

struct Cell {
  std::array<int, 3> index{};  // in the grid
  std::vector<Piece> pieces;
  std::vector<Vec3> support;      // its pieces' vertices farthest along 26 directions (grouping)
  Vec3 centroid = Vec3::Zero();  // of its largest piece (for grouping)
  double weight = 0.0;           // volume of its largest piece
  bool full = false;             // some exact solid fills it
};

struct Grid {
  Vec3 lo = Vec3::Zero();
  double h = 1.0;
  std::array<int, 3> n{1, 1, 1};
  std::vector<int> cell_of;  // grid index -> index into cells, -1 when no solid reaches it

  Vec3 corner(int i, int j, int k) const { return lo + h * Vec3(i, j, k); }
  std::size_t flat(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(n[1]) + static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(n[0]) +
           static_cast<std::size_t>(i);
  }
  int cellAt(int i, int j, int k) const {
    if (i < 0 || j < 0 || k < 0 || i >= n[0] || j >= n[1] || k >= n[2]) return -1;
    return cell_of[flat(i, j, k)];
  }
};

struct LinkCells {
  Grid grid;
  std::vector<Cell> cells;
  std::vector<Solid> solids;
};

Cell& cellFor(LinkCells& lc, int i, int j, int k) {
  int& c = lc.grid.cell_of[lc.grid.flat(i, j, k)];
  if (c < 0) {
    c = static_cast<int>(lc.cells.size());
    lc.cells.emplace_back();
    lc.cells.back().index = {i, j, k};
  }
  return lc.cells[static_cast<std::size_t>(c)];
}

std::vector<Vec3> boxCorners(const Vec3& lo, const Vec3& hi) {
  std::vector<Vec3> c;
  for (int i = 0; i < 8; ++i) c.emplace_back(i & 1 ? hi.x() : lo.x(), i & 2 ? hi.y() : lo.y(), i & 4 ? hi.z() : lo.z());
  return c;
}

// Visits the grid block [a, b) (cell indices) for one solid: drops it when a plane puts it
// wholly outside, fills it when no plane cuts it, else splits it; a single cell cut by planes
// is clipped by them. Planes that do not cut a block do not cut its sub-blocks either.
void classify(LinkCells& lc, int solid, std::array<int, 3> a, std::array<int, 3> b, const std::vector<int>& planes,
              double eps) {
  const Grid& g = lc.grid;
  const Solid& s = lc.solids[static_cast<std::size_t>(solid)];
  const Vec3 lo = g.corner(a[0], a[1], a[2]), hi = g.corner(b[0], b[1], b[2]);
  const Vec3 c = 0.5 * (lo + hi), e = 0.5 * (hi - lo);
  std::vector<int> cutting;
  for (int i : planes) {
    const HalfSpace& p = s.planes[static_cast<std::size_t>(i)];
    const double m = p.n.dot(c) - p.d, r = p.n.cwiseAbs().dot(e);
    if (m - r > eps) return;  // every corner outside
    if (m + r > 0) cutting.push_back(i);
  }
  const bool single = b[0] - a[0] == 1 && b[1] - a[1] == 1 && b[2] - a[2] == 1;
  if (cutting.empty()) {
    for (int k = a[2]; k < b[2]; ++k)
      for (int j = a[1]; j < b[1]; ++j)
        for (int i = a[0]; i < b[0]; ++i) {
          Piece piece;
          piece.solid = solid;
          piece.full = true;
          piece.points = boxCorners(g.corner(i, j, k), g.corner(i + 1, j + 1, k + 1));
          cellFor(lc, i, j, k).pieces.push_back(std::move(piece));
        }
    return;
  }
  if (single) {
    Poly p = boxPoly(lo, hi);
    for (int i : cutting) {
      clip(p, s.planes[static_cast<std::size_t>(i)], eps);
      if (p.v.empty()) return;
    }
    Piece piece;
    piece.solid = solid;
    piece.points = std::move(p.v);
    cellFor(lc, a[0], a[1], a[2]).pieces.push_back(std::move(piece));
    return;
  }
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (b[k] - a[k] > b[axis] - a[axis]) axis = k;
  const int mid = (a[axis] + b[axis]) / 2;
  std::array<int, 3> b1 = b, a2 = a;
  b1[axis] = mid;
  a2[axis] = mid;
  classify(lc, solid, a, b1, cutting, eps);
  classify(lc, solid, a2, b, cutting, eps);
}

LinkCells linkCells(std::vector<Solid> solids, int resolution) {
  LinkCells lc;
  lc.solids = std::move(solids);
  Vec3 lo = lc.solids[0].lo, hi = lc.solids[0].hi;
  for (const Solid& s : lc.solids) {
    lo = lo.cwiseMin(s.lo);
    hi = hi.cwiseMax(s.hi);
  }
  const double size = std::max((hi - lo).maxCoeff(), 1e-9);
  const double pad = 1e-9 * size + 1e-12;  // the grid must hold the bounds, round-off included
  lo -= Vec3::Constant(pad);
  hi += Vec3::Constant(pad);
  Grid& g = lc.grid;
  g.h = (hi - lo).maxCoeff() / resolution;
  for (int k = 0; k < 3; ++k) g.n[k] = std::max(1, static_cast<int>(std::ceil((hi[k] - lo[k]) / g.h - 1e-9)));
  g.lo = 0.5 * (lo + hi) - 0.5 * g.h * Vec3(g.n[0], g.n[1], g.n[2]);  // centred over the bounds
  g.cell_of.assign(static_cast<std::size_t>(g.n[0]) * static_cast<std::size_t>(g.n[1]) * static_cast<std::size_t>(g.n[2]), -1);
  const double eps = 1e-12 * (g.lo.cwiseAbs().maxCoeff() + size);
  for (std::size_t s = 0; s < lc.solids.size(); ++s) {
    std::vector<int> all(lc.solids[s].planes.size());
    for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
    classify(lc, static_cast<int>(s), {0, 0, 0}, g.n, all, eps);
  }
  for (Cell& c : lc.cells) {
    // A cell filled by an exact solid holds the other pieces in it: its corners are enough.
    for (const Piece& p : c.pieces)
      if (p.full && lc.solids[static_cast<std::size_t>(p.solid)].kind == Solid::Kind::Polytope) {
        Piece keep = p;
        c.pieces = {keep};
        c.full = true;
        break;
      }
    double best = -1.0;
    for (const Piece& p : c.pieces) {
      Vec3 lo2 = p.points[0], hi2 = p.points[0], mean = Vec3::Zero();
      for (const Vec3& v : p.points) {
        lo2 = lo2.cwiseMin(v);
        hi2 = hi2.cwiseMax(v);
        mean += v;
      }
      // The piece's volume only weighs cells for grouping: its box is close enough.
      const double w = (hi2 - lo2).prod();
      if (w > best) {
        best = w;
        c.centroid = mean / static_cast<double>(p.points.size());
      }
    }
    c.weight = std::max(best, 1e-9 * g.h * g.h * g.h);
    // A group's ball is fitted to these (a cell's few extremes stand for its many vertices;
    // final radii are measured from them all).
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          if (dx == 0 && dy == 0 && dz == 0) continue;
          const Vec3 dir(dx, dy, dz);
          const Vec3* far = nullptr;
          double fd = -kInf;
          for (const Piece& p : c.pieces)
            for (const Vec3& v : p.points)
              if (dir.dot(v) > fd) {
                fd = dir.dot(v);
                far = &v;
              }
          if (std::find(c.support.begin(), c.support.end(), *far) == c.support.end()) c.support.push_back(*far);
        }
  }
  return lc;
}

// ---- smallest enclosing balls -----------------------------------------------------------

struct Ball {
  Vec3 c = Vec3::Zero();
  double r = -1.0;  // < 0: empty
};

bool outsideBall(const Ball& b, const Vec3& p) { return (p - b.c).squaredNorm() > b.r * b.r * (1.0 + 1e-12) + 1e-300; }

Ball ball2(const Vec3& a, const Vec3& b) { return {0.5 * (a + b), 0.5 * (a - b).norm()}; }

Ball ball3(const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a, ac = c - a, n = ab.cross(ac);
  const double n2 = n.squaredNorm(), l2 = std::max(ab.squaredNorm(), ac.squaredNorm());
  if (n2 <= 1e-24 * l2 * l2) {  // collinear: the farthest pair
    Ball best = ball2(a, b);
    for (const Ball& x : {ball2(a, c), ball2(b, c)})
      if (x.r > best.r) best = x;
    return best;
  }
  const Vec3 off = (ac.squaredNorm() * n.cross(ab) + ab.squaredNorm() * ac.cross(n)) / (2.0 * n2);
  return {a + off, off.norm()};
}

Ball ball4(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  Mat3 A;
  A.row(0) = 2.0 * (b - a);
  A.row(1) = 2.0 * (c - a);
  A.row(2) = 2.0 * (d - a);
  const double scale = std::max({(b - a).norm(), (c - a).norm(), (d - a).norm()});
  if (std::abs(A.determinant()) > 1e-12 * 8.0 * scale * scale * scale) {
    const Vec3 off = A.partialPivLu().solve(Vec3((b - a).squaredNorm(), (c - a).squaredNorm(), (d - a).squaredNorm()));
    return {a + off, off.norm()};
  }
  // Coplanar: the smallest three-point ball holding the fourth point.
  const std::array<Vec3, 4> p{a, b, c, d};
  Ball best, largest;
  for (int skip = 0; skip < 4; ++skip) {
    std::array<Vec3, 3> q;
    for (int i = 0, k = 0; i < 4; ++i)
      if (i != skip) q[static_cast<std::size_t>(k++)] = p[static_cast<std::size_t>(i)];
    const Ball x = ball3(q[0], q[1], q[2]);
    if (x.r > largest.r) largest = x;
    if (!outsideBall(x, p[static_cast<std::size_t>(skip)]) && (best.r < 0 || x.r < best.r)) best = x;
  }
  return best.r >= 0 ? best : largest;
}

// The smallest ball holding the points (Welzl's algorithm, iterative, in a fixed shuffled
// order), its radius recomputed as the largest distance from its centre.
Ball minBall(std::vector<Vec3> pts) {
  if (pts.empty()) return {};
  shuffleFixed(pts, 0x5fe1u);
  Ball ball{pts[0], 0.0};
  for (std::size_t i = 1; i < pts.size(); ++i) {
    if (!outsideBall(ball, pts[i])) continue;
    ball = {pts[i], 0.0};
    for (std::size_t j = 0; j < i; ++j) {
      if (!outsideBall(ball, pts[j])) continue;
      ball = ball2(pts[i], pts[j]);
      for (std::size_t k = 0; k < j; ++k) {
        if (!outsideBall(ball, pts[k])) continue;
        ball = ball3(pts[i], pts[j], pts[k]);
        for (std::size_t l = 0; l < k; ++l)
          if (outsideBall(ball, pts[l])) ball = ball4(pts[i], pts[j], pts[k], pts[l]);
      }
    }
  }
  double r2 = 0.0;
  for (const Vec3& p : pts) r2 = std::max(r2, (p - ball.c).squaredNorm());
  ball.r = std::sqrt(r2);
  return ball;
}

// ---- volume of a union of balls ---------------------------------------------------------

// Points of a cubic lattice (spacing 2 / m, offset half a spacing) inside the unit ball.
std::vector<Vec3> unitBallLattice(int m) {
  std::vector<Vec3> out;
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < m; ++j)
      for (int k = 0; k < m; ++k) {
        const Vec3 p = (Vec3(i, j, k) + Vec3::Constant(0.5)) * (2.0 / m) - Vec3::Ones();
        if (p.squaredNorm() <= 1.0) out.push_back(p);
      }
  return out;
}

// Sum over balls of each ball's volume times the share of its lattice points in no ball
// before it. Deterministic: a fixed lattice.
double unionVolume(const std::vector<Ball>& balls, const std::vector<Vec3>& lattice) {
  double total = 0.0;
  for (std::size_t i = 0; i < balls.size(); ++i) {
    const Ball& b = balls[i];
    if (b.r <= 0) continue;
    std::size_t fresh = 0;
    for (const Vec3& u : lattice) {
      const Vec3 p = b.c + b.r * u;
      bool seen = false;
      for (std::size_t j = 0; j < i && !seen; ++j) seen = (p - balls[j].c).squaredNorm() <= balls[j].r * balls[j].r;
      if (!seen) ++fresh;
    }
    total += 4.0 / 3.0 * std::numbers::pi * b.r * b.r * b.r * static_cast<double>(fresh) / static_cast<double>(lattice.size());
  }
  return total;
}

// ---- grouping cells ---------------------------------------------------------------------

struct Grouping {
  std::vector<int> group;   // per cell
  std::vector<Ball> balls;  // per group
  double volume = kInf;
};

class Grouper {
 public:
  Grouper(const LinkCells& lc) : lc_(lc), lattice_(unitBallLattice(14)) {}

  std::size_t cellCount() const { return lc_.cells.size(); }

  // Balls of every group and the volume of their union; empty groups are removed.
  // Balls are remembered by their groups' members (tries share most groups): a hash of the
  // member list; a collision could only give a poorer centre, as final radii are measured.
  void finish(Grouping& g) const {
    compact(g);
    const std::size_t n = groups(g);
    std::vector<std::uint64_t> key(n, 0xcbf29ce484222325ull);
    for (std::size_t i = 0; i < g.group.size(); ++i) {
      std::uint64_t& h = key[static_cast<std::size_t>(g.group[i])];
      h = (h ^ (i + 1)) * 0x100000001b3ull;
      h ^= h >> 29;
    }
    g.balls.assign(n, Ball{});
    std::vector<std::vector<Vec3>> points(n);
    std::vector<char> known(n, 0);
    for (std::size_t k = 0; k < n; ++k)
      if (const auto it = balls_.find(key[k]); it != balls_.end()) {
        g.balls[k] = it->second;
        known[k] = 1;
      }
    for (std::size_t i = 0; i < lc_.cells.size(); ++i)
      if (!known[static_cast<std::size_t>(g.group[i])]) addPoints(g, i, points[static_cast<std::size_t>(g.group[i])]);
    for (std::size_t k = 0; k < n; ++k)
      if (!known[k]) balls_[key[k]] = g.balls[k] = minBall(std::move(points[k]));
    g.volume = unionVolume(g.balls, lattice_);
  }

  // Group k cut in two across its cells' principal axis, then 2-means within it.
  void split(Grouping& g, int k) const {
    std::vector<std::size_t> members;
    for (std::size_t i = 0; i < g.group.size(); ++i)
      if (g.group[i] == k) members.push_back(i);
    if (members.size() < 2) return;
    const int fresh = static_cast<int>(groups(g));
    Vec3 mean = Vec3::Zero();
    double w = 0.0;
    for (std::size_t i : members) {
      mean += cell(i).weight * cell(i).centroid;
      w += cell(i).weight;
    }
    mean /= w;
    Mat3 cov = Mat3::Zero();
    for (std::size_t i : members) {
      const Vec3 d = cell(i).centroid - mean;
      cov += cell(i).weight * d * d.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(cov);
    const Vec3 axis = eig.eigenvectors().col(2);
    for (std::size_t i : members)
      if (axis.dot(cell(i).centroid - mean) > 0) g.group[i] = fresh;
    // 2-means on the two halves.
    for (int it = 0; it < 6; ++it) {
      Vec3 m[2] = {Vec3::Zero(), Vec3::Zero()};
      double mw[2] = {0.0, 0.0};
      for (std::size_t i : members) {
        const int s = g.group[i] == fresh;
        m[s] += cell(i).weight * cell(i).centroid;
        mw[s] += cell(i).weight;
      }
      if (mw[0] <= 0 || mw[1] <= 0) break;
      m[0] /= mw[0];
      m[1] /= mw[1];
      bool changed = false;
      for (std::size_t i : members) {
        const int s = (cell(i).centroid - m[1]).squaredNorm() < (cell(i).centroid - m[0]).squaredNorm();
        const int to = s ? fresh : k;
        changed = changed || to != g.group[i];
        g.group[i] = to;
      }
      if (!changed) break;
    }
  }

  // Lloyd's iterations over all groups (weighted cell centroids).
  void lloyd(Grouping& g, int iterations) const {
    for (int it = 0; it < iterations; ++it) {
      const std::size_t n = groups(g);
      std::vector<Vec3> m(n, Vec3::Zero());
      std::vector<double> mw(n, 0.0);
      for (std::size_t i = 0; i < g.group.size(); ++i) {
        m[static_cast<std::size_t>(g.group[i])] += cell(i).weight * cell(i).centroid;
        mw[static_cast<std::size_t>(g.group[i])] += cell(i).weight;
      }
      for (std::size_t k = 0; k < n; ++k)
        if (mw[k] > 0) m[k] /= mw[k];
      bool changed = false;
      for (std::size_t i = 0; i < g.group.size(); ++i) {
        int best = g.group[i];
        double bd = (cell(i).centroid - m[static_cast<std::size_t>(best)]).squaredNorm();
        for (std::size_t k = 0; k < n; ++k) {
          if (mw[k] <= 0) continue;
          const double d = (cell(i).centroid - m[k]).squaredNorm();
          if (d < bd) {
            bd = d;
            best = static_cast<int>(k);
          }
        }
        changed = changed || best != g.group[i];
        g.group[i] = best;
      }
      compact(g);
      if (!changed) break;
    }
  }

  // Each cell to the ball it is relatively deepest in (distance / radius), balls refitted;
  // the best grouping seen is kept.
  void relative(Grouping& g, int iterations) const {
    finish(g);
    Grouping best = g;
    for (int it = 0; it < iterations; ++it) {
      bool changed = false;
      for (std::size_t i = 0; i < g.group.size(); ++i) {
        int to = g.group[i];
        double bd = kInf;
        for (std::size_t k = 0; k < g.balls.size(); ++k) {
          const Ball& b = g.balls[k];
          const double d = (cell(i).centroid - b.c).norm() / std::max(b.r, 1e-12);
          if (d < bd) {
            bd = d;
            to = static_cast<int>(k);
          }
        }
        changed = changed || to != g.group[i];
        g.group[i] = to;
      }
      if (!changed) break;
      finish(g);
      if (g.volume < best.volume) best = g;
    }
    g = std::move(best);
  }

  // Each cell to the largest ball that holds it whole (its own always does), balls refitted:
  // every group stays inside its old ball, so no ball grows; balls left empty go.
  void contain(Grouping& g, int iterations) const {
    for (int it = 0; it < iterations; ++it) {
      std::vector<std::size_t> order(g.balls.size());
      for (std::size_t k = 0; k < order.size(); ++k) order[k] = k;
      std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return g.balls[a].r > g.balls[b].r; });
      bool changed = false;
      for (std::size_t i = 0; i < g.group.size(); ++i) {
        for (std::size_t k : order) {
          if (static_cast<int>(k) == g.group[i]) break;  // its own ball comes first among the rest
          if (holds(g.balls[k], i)) {
            g.group[i] = static_cast<int>(k);
            changed = true;
            break;
          }
        }
      }
      if (!changed) break;
      const double before = g.volume;
      finish(g);
      if (g.volume > before * (1.0 - 1e-4)) break;
    }
  }

  // The exact radius about each ball's centre: per piece the nearer of its farthest vertex and
  // the solid's farthest point (for round solids).
  double exactRadius(const Grouping& g, std::size_t k) const {
    const Vec3& c = g.balls[k].c;
    double r = 0.0;
    for (std::size_t i = 0; i < lc_.cells.size(); ++i) {
      if (g.group[i] != static_cast<int>(k)) continue;
      for (const Piece& p : cell(i).pieces) {
        double far = 0.0;
        for (const Vec3& v : p.points) far = std::max(far, (v - c).norm());
        r = std::max(r, std::min(far, lc_.solids[static_cast<std::size_t>(p.solid)].farthest(c)));
      }
    }
    return r;
  }

 private:
  const Cell& cell(std::size_t i) const { return lc_.cells[i]; }

  static std::size_t groups(const Grouping& g) {
    int n = 0;
    for (int k : g.group) n = std::max(n, k + 1);
    return static_cast<std::size_t>(n);
  }

  static void compact(Grouping& g) {
    std::vector<int> renumber(groups(g), -1);
    int n = 0;
    for (int& k : g.group) {
      if (renumber[static_cast<std::size_t>(k)] < 0) renumber[static_cast<std::size_t>(k)] = n++;
      k = renumber[static_cast<std::size_t>(k)];
    }
  }

  bool holds(const Ball& b, std::size_t i) const {
    for (const Piece& p : cell(i).pieces)
      for (const Vec3& v : p.points)
        if (outsideBall(b, v)) return false;
    return true;
  }

  // The points of cell i that can touch its group's ball: a filled cell's corners that are not
  // inside a block of 2 x 2 x 2 filled cells of the same group (those lie inside the hull of the
  // rest), and every piece's vertices otherwise.
  void addPoints(const Grouping& g, std::size_t i, std::vector<Vec3>& out) const {
    const Cell& c = cell(i);
    if (!c.full) {
      out.insert(out.end(), c.support.begin(), c.support.end());
      return;
    }
    const auto& [x, y, z] = c.index;
    for (int corner = 0; corner < 8; ++corner) {
      const int vx = x + (corner & 1), vy = y + ((corner >> 1) & 1), vz = z + ((corner >> 2) & 1);
      bool inner = true;
      for (int nb = 0; nb < 8 && inner; ++nb) {
        const int other = lc_.grid.cellAt(vx - 1 + (nb & 1), vy - 1 + ((nb >> 1) & 1), vz - 1 + ((nb >> 2) & 1));
        inner = other >= 0 && lc_.cells[static_cast<std::size_t>(other)].full && g.group[static_cast<std::size_t>(other)] == g.group[i];
      }
      if (!inner) out.push_back(lc_.grid.corner(vx, vy, vz));
    }
  }

  const LinkCells& lc_;
  std::vector<Vec3> lattice_;
  mutable std::unordered_map<std::uint64_t, Ball> balls_;
};

// Points spread over a geometry (link frame), for the principal axes of a link.
void spreadPoints(const LinkGeometry& g, std::vector<Vec3>& out) {
  const Shape& s = g.shape;
  const auto& d = s.dimensions;
  const auto add = [&](const Vec3& p) { out.push_back(g.origin * p); };
  switch (s.type) {
    case Shape::Type::Box:
      if (d.size() >= 3)
        for (const Vec3& c : boxCorners(-0.5 * Vec3(d[0], d[1], d[2]), 0.5 * Vec3(d[0], d[1], d[2]))) add(c);
      break;
    case Shape::Type::Sphere:
      if (d.size() >= 1)
        for (int k = 0; k < 3; ++k)
          for (double sgn : {-1.0, 1.0}) add(sgn * d[0] * Vec3::Unit(k));
      break;
    case Shape::Type::Cylinder:
    case Shape::Type::Cone:
      if (d.size() >= 2)
        for (int j = 0; j < 8; ++j) {
          const double t = std::numbers::pi * j / 4;
          const Vec3 rim(d[1] * std::cos(t), d[1] * std::sin(t), 0.0);
          add(rim - Vec3(0, 0, d[0] / 2));
          add(s.type == Shape::Type::Cone ? Vec3(0, 0, d[0] / 2) : Vec3(rim + Vec3(0, 0, d[0] / 2)));
        }
      break;
    case Shape::Type::Mesh:
      if (s.mesh)
        for (const Vec3& v : s.mesh->vertices) add(v);
      break;
    case Shape::Type::Plane: break;
  }
}

// A frame for the grid: the link frame, or its geometry's principal axes about its centroid
// (a tilted arm link is parted across its own axis then, not in steps).
Pose principalFrame(const LinkModel& l) {
  Pose f = Pose::Identity();
  std::vector<Vec3> points;
  for (const LinkGeometry& g : l.collision) spreadPoints(g, points);
  if (points.size() < 2) return f;
  Vec3 centroid;
  Mat3 axes = principalAxes(points, &centroid);
  if (axes.determinant() < 0) axes.col(2) = -axes.col(2);
  f.linear() = axes;
  f.translation() = centroid;
  return f;
}

struct Fitted {
  Pose frame = Pose::Identity();  // grid frame in the link frame
  std::vector<Ball> balls;        // in the grid frame, exact radii
  double volume = kInf;
};

// Groups the cells of one grid (in `frame`) and returns the chosen balls.
Fitted fitInFrame(const RobotModel& model, const LinkModel& l, const Pose& frame, const SphereFitOptions& options) {
  Fitted out;
  out.frame = frame;
  const Pose to_grid = frame.inverse();
  std::vector<Solid> solids;
  for (std::size_t i = 0; i < l.collision.size(); ++i) {
    const std::string where = "robot " + model.name() + ": link " + l.name + ": collision[" + std::to_string(i) + "]";
    LinkGeometry g = l.collision[i];
    g.origin = to_grid * g.origin;
    Solid s;
    if (makeSolid(g, where, s)) solids.push_back(std::move(s));
  }
  if (solids.empty()) return out;
  const LinkCells lc = linkCells(std::move(solids), std::max(options.resolution, 1));
  if (lc.cells.empty()) {  // no cell kept (clipping tolerances keep even flat shapes): the bounds' ball
    const Vec3 lo = lc.grid.corner(0, 0, 0), hi = lc.grid.corner(lc.grid.n[0], lc.grid.n[1], lc.grid.n[2]);
    out.balls.push_back({0.5 * (lo + hi), 0.5 * (hi - lo).norm()});
    out.volume = 4.0 / 3.0 * std::numbers::pi * std::pow(out.balls[0].r, 3);
    return out;
  }
  const Grouper grouper(lc);

  Grouping current;
  current.group.assign(lc.cells.size(), 0);
  grouper.finish(current);
  Grouping best = current;
  const int most = std::max(options.max_spheres, 1);
  for (int k = 2; k <= most; ++k) {
    if (grouper.cellCount() < static_cast<std::size_t>(k)) break;
    // Split one of the largest balls' groups (a few tries), regroup, keep the best try.
    std::vector<std::size_t> order(current.balls.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return current.balls[a].r > current.balls[b].r; });
    Grouping next;
    // Each try regrouped (Lloyd's, then by relative depth in the balls) or not (the other
    // groups as they were: more spheres then never cost more than fewer).
    for (std::size_t t = 0; t < order.size() && t < 3; ++t)
      for (const bool regroup : {true, false}) {
        Grouping g = current;
        grouper.split(g, static_cast<int>(order[t]));
        if (regroup) {
          grouper.lloyd(g, 8);
          grouper.relative(g, 6);
        } else {
          grouper.finish(g);
        }
        grouper.contain(g, 6);
        if (g.volume < next.volume) next = std::move(g);
      }
    if (next.balls.size() <= current.balls.size() && next.volume >= current.volume) break;  // no way to part it further
    current = std::move(next);
    // Kept while each sphere added saves min_gain of the volume (on average since the last kept
    // one: a second split can pay where the first did not, as for an L-shaped link).
    const int added = static_cast<int>(current.balls.size()) - static_cast<int>(best.balls.size());
    if (added > 0 && current.volume <= best.volume * std::pow(1.0 - options.min_gain, added)) best = current;
    else if (added >= 2 || current.balls.size() >= static_cast<std::size_t>(most)) break;
  }
  for (std::size_t k = 0; k < best.balls.size(); ++k) out.balls.push_back({best.balls[k].c, grouper.exactRadius(best, k)});
  out.volume = best.volume;
  return out;
}

LinkSpheres fitLink(const RobotModel& model, int link, const SphereFitOptions& options) {
  LinkSpheres out;
  const LinkModel& l = model.link(link);
  for (const LinkGeometry& g : l.collision) out.geometry_volume += geometryVolume(g);
  // The link frame's grid, and the principal axes' where they are not the link's axes.
  Fitted best = fitInFrame(model, l, Pose::Identity(), options);
  const Pose principal = principalFrame(l);
  const Mat3& axes = principal.linear();
  const bool aligned = axes.cwiseAbs().colwise().maxCoeff().minCoeff() > std::cos(10.0 * std::numbers::pi / 180.0);
  if (!aligned) {
    Fitted f = fitInFrame(model, l, principal, options);
    if (f.volume < best.volume) best = std::move(f);
  }

  // Grown; centres and radii rounded to micrometres without losing enclosure (k / 1e6 is the
  // double nearest to the decimal, so files show short numbers that read back exactly).
  constexpr double kPerMetre = 1e6;
  std::vector<Ball> final_balls;
  for (const Ball& b : best.balls) {
    const Vec3 c = best.frame * b.c;
    const double need = b.r * (1.0 + 1e-12) + std::max(options.grow, 0.0);
    Vec3 rc;
    for (int a = 0; a < 3; ++a) {
      rc[a] = std::round(c[a] * kPerMetre) / kPerMetre;
      if (rc[a] == 0.0) rc[a] = 0.0;  // no -0
    }
    const double target = need + (rc - c).norm();
    double k = std::ceil(target * kPerMetre);
    while (k / kPerMetre < target) k += 1.0;
    out.spheres.push_back({rc, k / kPerMetre});
    final_balls.push_back({rc, k / kPerMetre});
  }
  // Figures to 1 mm^3.
  out.sphere_volume = std::round(unionVolume(final_balls, unitBallLattice(40)) * 1e9) / 1e9;
  out.geometry_volume = std::round(out.geometry_volume * 1e9) / 1e9;
  return out;
}

}  // namespace

std::size_t SphereModel::sphereCount() const {
  std::size_t n = 0;
  for (const LinkSpheres& l : links) n += l.spheres.size();
  return n;
}

SphereModel fitSphereModel(const RobotModel& model, const SphereFitOptions& options,
                           const std::function<void(const std::string& link)>& progress) {
  SphereModel out;
  out.robot = model.name();
  out.fingerprint = collisionFingerprint(model);
  const std::size_t n = model.links().size();
  for (const LinkModel& l : model.links()) out.link_names.push_back(l.name);
  out.links.resize(n);
  // Links are independent: a few threads take them in order (progress reports them in that
  // order, one call at a time); the result does not depend on the threads.
  std::mutex mutex;
  std::size_t next = 0;
  std::exception_ptr error;
  const auto work = [&]() {
    try {
      for (;;) {
        std::size_t i;
        {
          const std::lock_guard<std::mutex> lock(mutex);
          while (next < n && model.link(static_cast<int>(next)).collision.empty()) ++next;
          if (next >= n || error) return;
          i = next++;
          if (progress) progress(model.link(static_cast<int>(i)).name);
        }
        out.links[i] = fitLink(model, static_cast<int>(i), options);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(mutex);
      if (!error) error = std::current_exception();
    }
  };
  const unsigned threads = std::clamp(std::thread::hardware_concurrency(), 1u, 4u);
  std::vector<std::thread> pool;
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
  return out;
}

}  // namespace mbm
