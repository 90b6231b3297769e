#include "fit_detail.h"

#include <mbm/error.h>
#include <mbm/paths.h>
#include <mbm/robot_fit.h>

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <map>
#include <set>
#include <sstream>

namespace mbm {

namespace {

// ---- numbers ---------------------------------------------------------------------------------

// Shortest text that reads back as exactly v.
std::string exact(double v) {
  if (v == 0.0) return "0";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

// v rounded to a multiple of `step`, upwards (dimensions: rounding must not shrink a shape).
double roundUp(double v, double step) { return std::ceil(v / step - 1e-9) * step; }
double roundNear(double v, double step) {
  const double r = std::round(v / step) * step;
  return r == 0.0 ? 0.0 : r;  // no "-0"
}

// Primitive numbers: 1e-6 m (the grow margin of ~1 mm covers the rounding by far).
constexpr double kStep = 1e-6;
std::string num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << roundNear(v, kStep);
  return s.str();
}
std::string dim(double v) {
  std::ostringstream s;
  s.precision(12);
  s << roundUp(v, kStep);
  return s.str();
}

std::string xyz(const Vec3& v, std::string (*f)(double)) { return f(v.x()) + " " + f(v.y()) + " " + f(v.z()); }

// Roll, pitch, yaw that give R to round-off: rpyFromRotation, then Gauss-Newton steps on the
// rotation error (near pitch = +-pi/2 the closed form alone loses digits).
Vec3 exactRpy(const Mat3& R) {
  Vec3 rpy = rpyFromRotation(R);
  auto error = [&](const Vec3& a) {
    const Eigen::AngleAxisd e(rotationFromRPY(a.x(), a.y(), a.z()).transpose() * R);
    return Vec3(e.axis() * e.angle());
  };
  for (int it = 0; it < 20; ++it) {
    const Vec3 e = error(rpy);
    if (e.norm() < 1e-16) break;
    Mat3 J;
    for (int k = 0; k < 3; ++k) {
      Vec3 d = rpy;
      d[k] += 1e-7;
      J.col(k) = (e - error(d)) / 1e-7;
    }
    const Vec3 step = J.completeOrthogonalDecomposition().solve(e);
    const Vec3 next = rpy + step;
    if (error(next).norm() >= e.norm()) break;
    rpy = next;
  }
  return rpy;
}

std::string originExact(const Pose& p) {
  const Vec3 rpy = exactRpy(p.linear());
  return "<origin xyz=\"" + xyz(p.translation(), exact) + "\" rpy=\"" + xyz(rpy, exact) + "\"/>";
}
std::string originRounded(const Pose& p) {
  const Vec3 rpy = rpyFromRotation(p.linear());
  return "<origin xyz=\"" + xyz(p.translation(), num) + "\" rpy=\"" + xyz(rpy, num) + "\"/>";
}

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '&') o += "&amp;";
    else if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

// ---- geometry ----------------------------------------------------------------------------------

void grow(Primitive& p, double g) {
  std::visit(
      [g](auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Sphere>) s.radius += g;
        else if constexpr (std::is_same_v<T, Capsule>) s.radius += g;
        else if constexpr (std::is_same_v<T, Cylinder>) {
          s.radius += g;
          s.length += 2 * g;
        } else {
          s.size += Vec3::Constant(2 * g);
        }
      },
      p);
}

// Points on the surface of a shape given in the link frame (meshes: their vertices; other
// shapes: a dense sampling, so their hull is within ~0.5 mm of the shape for robot sizes).
void shapePoints(const LinkGeometry& g, std::vector<Vec3>& out) {
  const Shape& s = g.shape;
  const auto add = [&](const Vec3& p) { out.push_back(g.origin * p); };
  const int n = 48;
  switch (s.type) {
    case Shape::Type::Mesh:
      for (const Vec3& v : s.mesh->vertices) add(v);
      break;
    case Shape::Type::Box: {
      const Vec3 h(s.dimensions[0] / 2, s.dimensions[1] / 2, s.dimensions[2] / 2);
      for (int i = 0; i < 8; ++i) add(Vec3(i & 1 ? h.x() : -h.x(), i & 2 ? h.y() : -h.y(), i & 4 ? h.z() : -h.z()));
      break;
    }
    case Shape::Type::Sphere: {
      const double r = s.dimensions[0];
      for (int i = 0; i <= n; ++i)
        for (int j = 0; j < 2 * n; ++j) {
          const double th = M_PI * i / n, ph = M_PI * j / n;
          add(r * Vec3(std::sin(th) * std::cos(ph), std::sin(th) * std::sin(ph), std::cos(th)));
        }
      break;
    }
    case Shape::Type::Cylinder:
    case Shape::Type::Cone: {
      const double h = s.dimensions[0] / 2, r = s.dimensions[1];
      for (int j = 0; j < 4 * n; ++j) {
        const double ph = M_PI * j / (2 * n);
        add(Vec3(r * std::cos(ph), r * std::sin(ph), -h));
        if (s.type == Shape::Type::Cylinder) add(Vec3(r * std::cos(ph), r * std::sin(ph), h));
      }
      if (s.type == Shape::Type::Cone) add(Vec3(0, 0, h));
      break;
    }
    case Shape::Type::Plane: break;
  }
}

// A link's collision surface in the link frame: triangles where it came from meshes, loose
// points (samples of other shapes) otherwise.
struct Cloud {
  std::vector<Vec3> points;                  // every point, triangle corners included
  std::vector<std::array<std::size_t, 3>> triangles;
  std::vector<Vec3> loose;                   // points not on a triangle
};

// The part of a cloud with n . x <= offset: triangles clipped by the plane (so the cut's
// outline is in it: the primitives of both parts together cover the whole solid).
Cloud clip(const Cloud& c, const Vec3& n, double offset) {
  Cloud out;
  // Kept corners are shared between triangles (one copy each); crossing points are new.
  std::vector<std::size_t> kept(c.points.size(), SIZE_MAX);
  auto corner = [&](std::size_t i) {
    if (kept[i] == SIZE_MAX) {
      kept[i] = out.points.size();
      out.points.push_back(c.points[i]);
    }
    return kept[i];
  };
  auto crossing = [&](const Vec3& p) {
    out.points.push_back(p);
    return out.points.size() - 1;
  };
  for (const auto& t : c.triangles) {
    std::array<std::size_t, 4> poly{};
    std::size_t m = 0;  // Sutherland-Hodgman against one plane: at most 4 corners
    for (int k = 0; k < 3; ++k) {
      const std::size_t i = t[static_cast<std::size_t>(k)], j = t[static_cast<std::size_t>((k + 1) % 3)];
      const Vec3& p = c.points[i];
      const Vec3& q = c.points[j];
      const double dp = n.dot(p) - offset, dq = n.dot(q) - offset;
      if (dp <= 0) poly[m++] = corner(i);
      if ((dp < 0 && dq > 0) || (dp > 0 && dq < 0)) poly[m++] = crossing(p + (q - p) * (dp / (dp - dq)));
    }
    if (m < 3) {
      for (std::size_t k = 0; k < m; ++k) out.loose.push_back(out.points[poly[k]]);
      continue;
    }
    for (std::size_t k = 2; k < m; ++k) out.triangles.push_back({poly[0], poly[k - 1], poly[k]});
  }
  for (const Vec3& p : c.loose)
    if (n.dot(p) <= offset) out.loose.push_back(p), out.points.push_back(p);
  return out;
}

// A quick cost of enclosing one side of a cut, for ranking cuts: the best of the fits along
// the cut axis and the preferred (joint) axes (fitCost: how far they stand off the side near
// the joints counts, so a cut that frees a joint housing from a box ranks well).
double roughCost(const std::vector<Vec3>& side, const Vec3& axis, const FitOptions& options) {
  const ConvexHull hull = convexHull(side);  // once for all the fits
  const std::vector<Vec3>& h = hull.vertices;
  double best = std::numeric_limits<double>::infinity();
  const auto consider = [&](const Primitive& p) { best = std::min(best, fitCost({p}, hull, options.weight)); };
  std::vector<Vec3> axes{axis};
  axes.insert(axes.end(), options.preferred_axes.begin(), options.preferred_axes.end());
  for (const Vec3& a : axes) {
    if (options.allow_box) consider(fit_detail::boxAlongHull(h, a));
    if (options.allow_cylinder) consider(fit_detail::cylinderAlongHull(h, a));
    if (options.allow_capsule) consider(fit_detail::capsuleAlongHull(h, a));
  }
  if (options.allow_sphere) consider(fitSphere(h));
  return best;
}

struct Pieces {
  std::vector<Primitive> primitives;
  double cost = 0.0;  // weighted volume (FitOptions::weight)
};

// Primitives enclosing a link's surface: one, or the best cut into two parts, each part cut
// again while pieces remain. The cut at each level is the one whose parts are cheapest to
// enclose one primitive each; a cut is kept when its parts' primitives (cut further or not)
// are clearly cheaper (split_gain) than one primitive for the whole, so a cut that pays only
// with the next one (a housing at each end of an arm) is found too. Cuts follow the surface,
// not its hull, so concave links (a torso with a notch) get pieces that follow the notch.
Pieces fitPieces(const Cloud& cloud, int pieces, const FitOptions& options) {
  FitOptions single = options;
  single.allow_split = false;
  const PrimitiveFit one = fitBest(cloud.points, single);
  if (pieces < 2) return {one.primitives, one.cost};
  const ConvexHull hull = convexHull(cloud.points);
  if (hull.triangles.empty()) return {one.primitives, one.cost};
  double best_rank = std::numeric_limits<double>::infinity();
  Cloud best_a, best_b;
  std::vector<Vec3> axes{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};  // links follow their frames
  const Mat3 principal = fit_detail::principalAxes(hull.vertices);
  for (int i = 0; i < 3; ++i)
    if (std::abs(principal.col(i).cwiseAbs().maxCoeff() - 1.0) > 1e-6) axes.push_back(principal.col(i));
  for (const Vec3& axis : axes) {
    double lo = 1e300, hi = -1e300;
    for (const Vec3& v : hull.vertices) {
      lo = std::min(lo, axis.dot(v));
      hi = std::max(hi, axis.dot(v));
    }
    if (hi - lo < 1e-6) continue;
    std::vector<double> cuts;
    for (double f : options.split_fractions) cuts.push_back(lo + f * (hi - lo));
    // Cuts where a joint housing ends: a housing is about as wide across the joint axis and
    // the cut axis as the link is there, so it ends that far from the axis along the cut axis.
    for (const StandoffWeight::Line& line : options.weight.lines) {
      const Vec3 u = line.direction.normalized();
      if (std::abs(u.dot(axis)) > 0.5) continue;
      const Vec3 across = u.cross(axis).normalized();
      double width = 0.0;
      for (const Vec3& v : hull.vertices) width = std::max(width, std::abs(across.dot(v - line.point)));
      double radius = 0.0;
      for (const Vec3& v : hull.vertices)
        if (std::abs(axis.dot(v - line.point)) <= width) radius = std::max(radius, std::abs(across.dot(v - line.point)));
      for (double k : {0.5, 0.75, 1.0})
        for (double side : {-1.0, 1.0}) {
          const double at = axis.dot(line.point) + side * k * radius;
          if (at > lo + 0.02 * (hi - lo) && at < hi - 0.02 * (hi - lo)) cuts.push_back(at);
        }
    }
    for (const double at : cuts) {
      Cloud a = clip(cloud, axis, at), b = clip(cloud, -axis, -at);
      if (a.points.size() < 4 || b.points.size() < 4) continue;
      const double rank = roughCost(a.points, axis, options) + roughCost(b.points, axis, options);
      if (rank < best_rank) {
        best_rank = rank;
        best_a = std::move(a);
        best_b = std::move(b);
      }
    }
  }
  if (best_a.points.empty()) return {one.primitives, one.cost};
  // Pieces left for each part: the first gets the odd one.
  const int left = pieces - 2;
  Pieces out = fitPieces(best_a, 1 + (left + 1) / 2, options);
  const Pieces rest = fitPieces(best_b, 1 + left / 2, options);
  out.primitives.insert(out.primitives.end(), rest.primitives.begin(), rest.primitives.end());
  // Both compared on the whole piece's hull: how far the parts' primitives stand off it.
  out.cost = fitCost(out.primitives, hull, options.weight);
  if (out.cost >= options.split_gain * one.cost) return {one.primitives, one.cost};
  return out;
}

// The moving joints next to a link, as lines in the link frame (at the zero state): its
// parent joint and its child joints, looking through fixed joints to the nearest moving ones
// (a flange fixed to a wrist meets the wrist joint's neighbours). Revolute and continuous
// joints only: a slider's neighbours move along it, not around a line.
std::vector<StandoffWeight::Line> jointLines(const RobotModel& model, int link) {
  // Link poses at the zero state relative to the root.
  std::vector<Pose> pose(model.links().size(), Pose::Identity());
  for (std::size_t l = 0; l < model.links().size(); ++l) {
    const int j = model.links()[l].parent_joint;
    if (j >= 0) pose[l] = pose[static_cast<std::size_t>(model.joint(j).parent_link)] * model.joint(j).origin;
  }
  // The link's rigid group: links joined to it by fixed joints.
  std::set<int> group{link};
  for (bool grew = true; grew;) {
    grew = false;
    for (const JointModel& j : model.joints())
      if (j.type == JointModel::Type::Fixed && group.count(j.parent_link) != group.count(j.child_link)) {
        group.insert(j.parent_link);
        group.insert(j.child_link);
        grew = true;
      }
  }
  const Pose to_link = pose[static_cast<std::size_t>(link)].inverse();
  std::vector<StandoffWeight::Line> lines;
  for (const JointModel& j : model.joints()) {
    if (j.type != JointModel::Type::Revolute && j.type != JointModel::Type::Continuous) continue;
    if (!group.count(j.parent_link) && !group.count(j.child_link)) continue;
    const Pose frame = to_link * pose[static_cast<std::size_t>(j.parent_link)] * j.origin;
    lines.push_back({frame.translation(), frame.linear() * j.axis});
  }
  return lines;
}

// ---- joint housings ----------------------------------------------------------------------------
// A joint housing is a cylinder about the joint's axis, and it meets the rest of the link
// through fillets that planes across the link cannot part from it: a box over housing and
// fillets has corners that reach out into the space the neighbours sweep (the UR5's upper arm
// meets its base plate in most states that way). So a cylinder on the joint's axis line is
// also tried for the part of the surface within some radius of the line, the rest fitted as
// before.

// Squared distance of p from the line through `point` along the unit vector u.
double lineDistance2(const Vec3& point, const Vec3& u, const Vec3& p) {
  const Vec3 w = p - point;
  const double t = w.dot(u);
  return std::max(0.0, w.squaredNorm() - t * t);
}

// The parts of a cloud inside and outside the infinite cylinder of radius r about a line.
// Triangles that cross the cylinder are split until their edges are below `fine`, so that
// their clipped outlines follow the curved boundary closely (the crossing points go to both
// parts, so the two parts' primitives together cover the surface).
struct CylinderCut {
  Cloud inside, outside;
};

CylinderCut clipCylinder(const Cloud& c, const StandoffWeight::Line& line, double r, double fine) {
  const Vec3 u = line.direction.normalized();
  const auto in = [&](const Vec3& p) { return lineDistance2(line.point, u, p) <= r * r; };
  const auto crossing = [&](Vec3 a, Vec3 b) {  // in(a) != in(b): the point between them on the cylinder
    if (!in(a)) std::swap(a, b);
    for (int i = 0; i < 60; ++i) {
      const Vec3 m = 0.5 * (a + b);
      (in(m) ? a : b) = m;
    }
    return a;
  };
  // One part: corners, and points made by splitting, are shared between the triangles that
  // meet there (a midpoint is computed with the same bits from both sides).
  struct Part {
    Cloud cloud;
    std::map<std::array<double, 3>, std::size_t> made;
    std::size_t add(const Vec3& p) {
      const auto [it, fresh] = made.try_emplace({p.x(), p.y(), p.z()}, cloud.points.size());
      if (fresh) cloud.points.push_back(p);
      return it->second;
    }
    void triangle(const std::array<Vec3, 3>& w) { cloud.triangles.push_back({add(w[0]), add(w[1]), add(w[2])}); }
  };
  std::array<Part, 2> parts;  // inside, outside
  // A triangle lies inside when its corners do (the cylinder is convex), and on one side when
  // its points' distances from the line, which are within its circumradius of the centroid's
  // (distance is 1-Lipschitz), cannot reach r.
  std::vector<std::array<Vec3, 3>> work;
  for (const auto& t : c.triangles) {
    work.push_back({c.points[t[0]], c.points[t[1]], c.points[t[2]]});
    while (!work.empty()) {
      const std::array<Vec3, 3> w = work.back();
      work.pop_back();
      if (in(w[0]) && in(w[1]) && in(w[2])) {
        parts[0].triangle(w);
        continue;
      }
      const Vec3 g = (w[0] + w[1] + w[2]) / 3.0;
      const double spread = std::max({(w[0] - g).norm(), (w[1] - g).norm(), (w[2] - g).norm()});
      if (std::abs(std::sqrt(lineDistance2(line.point, u, g)) - r) > spread) {
        parts[in(g) ? 0 : 1].triangle(w);
        continue;
      }
      const double edge = std::max({(w[1] - w[0]).norm(), (w[2] - w[1]).norm(), (w[0] - w[2]).norm()});
      if (edge > fine) {
        const Vec3 m01 = 0.5 * (w[0] + w[1]), m12 = 0.5 * (w[1] + w[2]), m20 = 0.5 * (w[2] + w[0]);
        work.push_back({w[0], m01, m20});
        work.push_back({m01, w[1], m12});
        work.push_back({m20, m12, w[2]});
        work.push_back({m01, m12, m20});
        continue;
      }
      for (int side = 0; side < 2; ++side) {  // Sutherland-Hodgman against the cylinder, each side
        Part& part = parts[static_cast<std::size_t>(side)];
        const auto keep = [&](const Vec3& p) { return in(p) == (side == 0); };
        std::array<std::size_t, 4> poly{};
        std::size_t m = 0;
        for (int k = 0; k < 3; ++k) {
          const Vec3& a = w[static_cast<std::size_t>(k)];
          const Vec3& b = w[static_cast<std::size_t>((k + 1) % 3)];
          if (keep(a)) poly[m++] = part.add(a);
          if (keep(a) != keep(b)) poly[m++] = part.add(crossing(a, b));
        }
        if (m < 3) {
          for (std::size_t k = 0; k < m; ++k) part.cloud.loose.push_back(part.cloud.points[poly[k]]);
          continue;
        }
        for (std::size_t k = 2; k < m; ++k) part.cloud.triangles.push_back({poly[0], poly[k - 1], poly[k]});
      }
    }
  }
  for (const Vec3& p : c.loose) {
    Cloud& part = parts[in(p) ? 0 : 1].cloud;
    part.loose.push_back(p);
    part.points.push_back(p);
  }
  return {std::move(parts[0].cloud), std::move(parts[1].cloud)};
}

// The cylinder with its axis on the line that encloses the points, of the least length.
Cylinder housingCylinder(const std::vector<Vec3>& points, const StandoffWeight::Line& line) {
  const Vec3 u = fit_detail::canonicalAxis(line.direction.normalized());
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const Vec3& p : points) {
    const double t = (p - line.point).dot(u);
    lo = std::min(lo, t);
    hi = std::max(hi, t);
  }
  Pose pose = Pose::Identity();
  pose.linear() = fit_detail::rotationWithZ(u);
  pose.translation() = line.point + 0.5 * (lo + hi) * u;
  return encloseCylinder(points, pose);
}

// Radii a housing about the line may have: where the surface's vertices gather at one distance
// from the line (a housing's rims and edges lie on its cylinder), the four densest such
// distances below 0.6 of the farthest vertex's.
std::vector<double> housingRadii(const Cloud& c, const StandoffWeight::Line& line) {
  const Vec3 u = line.direction.normalized();
  std::vector<double> d;
  for (const Vec3& p : c.points) d.push_back(std::sqrt(lineDistance2(line.point, u, p)));
  if (d.empty()) return {};
  const double far = *std::max_element(d.begin(), d.end());
  constexpr double kBin = 0.001;
  const auto bins = static_cast<std::size_t>(0.6 * far / kBin) + 1;
  if (bins < 4) return {};
  std::vector<int> count(bins, 0);
  for (double x : d)
    if (x < 0.6 * far) ++count[static_cast<std::size_t>(x / kBin)];
  std::vector<std::size_t> order(bins);
  for (std::size_t i = 0; i < bins; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return count[a] > count[b]; });
  std::vector<double> radii;
  for (std::size_t i : order) {
    if (radii.size() == 4 || count[i] < 4) break;
    // The bin's upper edge and a little: all of it inside, vertices on a bin edge too.
    const double r = (static_cast<double>(i + 1) + 1e-3) * kBin;
    if (r < 0.1 * far) continue;  // an axle, not a housing
    if (std::none_of(radii.begin(), radii.end(), [&](double q) { return std::abs(q - r) < 2.5 * kBin; }))
      radii.push_back(r);
  }
  return radii;
}

// fitPieces(), or housings on some of the joint lines (greedily, one at a time, while each
// lowers the cost) with the rest of the surface fitted by fitPieces() with the pieces left.
// `hull`: the cloud's convex hull.
Pieces fitWithHousings(const Cloud& cloud, const ConvexHull& hull, int pieces, const FitOptions& options) {
  Pieces best = fitPieces(cloud, pieces, options);
  if (hull.triangles.empty() || options.weight.uniform()) return best;
  // Crossing triangles are split to edges whose chords on the cylinder are within 0.1 % of
  // the link's size of the arc (sagitta e^2 / 8r).
  const double tolerance = 0.001 * fit_detail::pointSetScale(hull.vertices);
  std::vector<Primitive> housings;
  Cloud rest = cloud;
  std::vector<bool> used(options.weight.lines.size(), false);
  std::vector<std::vector<double>> radii;  // per line, of the whole cloud: the same every round
  for (const StandoffWeight::Line& line : options.weight.lines) radii.push_back(housingRadii(cloud, line));
  while (static_cast<int>(housings.size()) + 1 < pieces) {
    bool improved = false;
    std::size_t best_line = 0;
    Cloud best_rest;
    Primitive best_housing;
    for (std::size_t l = 0; l < options.weight.lines.size(); ++l) {
      if (used[l]) continue;
      const StandoffWeight::Line& line = options.weight.lines[l];
      for (const double r : radii[l]) {
        CylinderCut cut = clipCylinder(rest, line, r, std::sqrt(8.0 * r * tolerance));
        const Cloud& inner = cut.inside;
        Cloud& outer = cut.outside;
        if (inner.points.size() < 4) continue;
        std::vector<Primitive> prims = housings;
        prims.push_back(housingCylinder(inner.points, line));
        if (outer.points.size() >= 4) {
          const Pieces p = fitPieces(outer, pieces - static_cast<int>(prims.size()), options);
          prims.insert(prims.end(), p.primitives.begin(), p.primitives.end());
        } else if (!outer.points.empty()) {
          FitOptions single = options;
          single.allow_split = false;
          prims.push_back(fitBest(outer.points, single).primitives[0]);
        }
        const double cost = fitCost(prims, hull, options.weight);
        if (cost < best.cost) {
          best = {prims, cost};
          improved = true;
          best_line = l;
          best_rest = std::move(outer);
          best_housing = prims[housings.size()];
        }
      }
    }
    if (!improved || best_rest.points.size() < 4) break;
    used[best_line] = true;
    housings.push_back(best_housing);
    rest = std::move(best_rest);
  }
  return best;
}

}  // namespace

LinkFit fitLinkPrimitives(const RobotModel& model, int link_index, const RobotFitOptions& options) {
  const LinkModel& link = model.link(link_index);
  LinkFit lf;
  lf.link = link.name;
  if (link.collision.empty()) return lf;
  const bool all_primitive = std::all_of(link.collision.begin(), link.collision.end(),
                                         [](const LinkGeometry& g) { return g.shape.type != Shape::Type::Mesh; });
  if (all_primitive) {
    lf.kept = true;
    lf.kept_geometry = link.collision;
    return lf;
  }
  Cloud cloud;
  for (const LinkGeometry& g : link.collision) {
    if (g.shape.type == Shape::Type::Mesh) {
      const std::size_t base = cloud.points.size();
      for (const Vec3& v : g.shape.mesh->vertices) cloud.points.push_back(g.origin * v);
      for (const auto& t : g.shape.mesh->triangles) cloud.triangles.push_back({base + t[0], base + t[1], base + t[2]});
    } else {
      std::vector<Vec3> pts;
      shapePoints(g, pts);
      cloud.loose.insert(cloud.loose.end(), pts.begin(), pts.end());
      cloud.points.insert(cloud.points.end(), pts.begin(), pts.end());
    }
  }
  const std::vector<Vec3>& points = cloud.points;
  lf.vertices = points.size();
  const ConvexHull hull = convexHull(points);
  lf.hull_volume = volume(hull);
  FitOptions fo = options.fit;
  if (options.joint_weight > 0) {
    fo.weight.lines = jointLines(model, link_index);
    fo.weight.extra = options.joint_weight;
    fo.weight.reach = options.joint_reach * fit_detail::pointSetScale(hull.vertices);
    for (const StandoffWeight::Line& l : fo.weight.lines) {
      const Vec3 d = l.direction.normalized();
      if (std::none_of(fo.preferred_axes.begin(), fo.preferred_axes.end(),
                       [&](const Vec3& a) { return std::abs(a.dot(d)) > 1.0 - 1e-9; }))
        fo.preferred_axes.push_back(d);
    }
  }
  lf.primitives = (options.housings ? fitWithHousings(cloud, hull, std::max(1, options.max_pieces), fo)
                                    : fitPieces(cloud, std::max(1, options.max_pieces), fo))
                      .primitives;
  for (Primitive& p : lf.primitives) grow(p, options.grow);
  lf.volume = totalVolume(lf.primitives);
  // Margin: over the union's surface (samples inside another primitive are not surface).
  const fit_detail::HullPlanes planes(hull);
  for (std::size_t i = 0; i < lf.primitives.size(); ++i)
    for (const Vec3& s : fit_detail::surfaceSamples(lf.primitives[i])) {
      bool covered = false;
      for (std::size_t j = 0; j < lf.primitives.size() && !covered; ++j) {
        if (j != i) covered = inside(s, lf.primitives[j], -1e-9);
      }
      if (!covered && !hull.triangles.empty()) lf.margin = std::max(lf.margin, planes.distance(s));
    }
  return lf;
}

RobotFit fitRobotPrimitives(const RobotModel& model, const RobotFitOptions& options, const FitProgress& progress) {
  const auto has_mesh = [](const LinkModel& link) {
    return std::any_of(link.collision.begin(), link.collision.end(),
                       [](const LinkGeometry& g) { return g.shape.type == Shape::Type::Mesh; });
  };
  const std::size_t total = static_cast<std::size_t>(std::count_if(model.links().begin(), model.links().end(), has_mesh));
  std::size_t done = 0;
  RobotFit fit;
  for (std::size_t l = 0; l < model.links().size(); ++l) {
    const bool mesh = has_mesh(model.links()[l]);
    if (mesh && progress) progress(model.links()[l].name, done, total);
    fit.links.push_back(fitLinkPrimitives(model, static_cast<int>(l), options));
    done += mesh ? 1 : 0;
  }
  return fit;
}

namespace {

std::string colourOf(const LinkModel& link) {
  std::array<float, 4> c{0.7f, 0.7f, 0.7f, 1.0f};
  if (!link.visual.empty()) c = link.visual.front().rgba;
  std::ostringstream s;
  s.precision(4);
  s << c[0] << " " << c[1] << " " << c[2] << " " << c[3];
  return s.str();
}

// The URDF elements of one fitted primitive (a capsule: cylinder + two end spheres).
void writePrimitive(std::ostringstream& o, const Primitive& p, const char* tag, const std::string& material) {
  auto element = [&](const Pose& pose, const std::string& geometry) {
    o << "    <" << tag << ">\n      " << originRounded(pose) << "\n      <geometry>" << geometry << "</geometry>\n";
    if (!material.empty()) o << "      " << material << "\n";
    o << "    </" << tag << ">\n";
  };
  std::visit(
      [&](const auto& s) {
        using T = std::decay_t<decltype(s)>;
        if constexpr (std::is_same_v<T, Sphere>) {
          element(s.pose, "<sphere radius=\"" + dim(s.radius) + "\"/>");
        } else if constexpr (std::is_same_v<T, Box>) {
          element(s.pose, "<box size=\"" + xyz(s.size, dim) + "\"/>");
        } else if constexpr (std::is_same_v<T, Cylinder>) {
          element(s.pose, "<cylinder length=\"" + dim(s.length) + "\" radius=\"" + dim(s.radius) + "\"/>");
        } else {
          // The end spheres sit exactly on the written cylinder's cap centres.
          const double length = roundUp(s.length, kStep), radius = roundUp(s.radius, kStep);
          Pose rounded = s.pose;
          rounded.translation() = Vec3(roundNear(s.pose.translation().x(), kStep), roundNear(s.pose.translation().y(), kStep),
                                       roundNear(s.pose.translation().z(), kStep));
          const Vec3 rpy = rpyFromRotation(s.pose.linear());
          rounded.linear() = rotationFromRPY(roundNear(rpy.x(), kStep), roundNear(rpy.y(), kStep), roundNear(rpy.z(), kStep));
          element(rounded, "<cylinder length=\"" + dim(length) + "\" radius=\"" + dim(radius) + "\"/>");
          for (double sgn : {-1.0, 1.0}) {
            Pose end = Pose::Identity();
            end.translation() = rounded * Vec3(0, 0, sgn * length / 2);
            o << "    <" << tag << ">\n      <origin xyz=\"" << xyz(end.translation(), exact)
              << "\" rpy=\"0 0 0\"/>\n      <geometry><sphere radius=\"" << dim(radius) << "\"/></geometry>\n";
            if (!material.empty()) o << "      " << material << "\n";
            o << "    </" << tag << ">\n";
          }
        }
      },
      p);
}

void writeKept(std::ostringstream& o, const LinkGeometry& g, const char* tag, const std::string& material) {
  const Shape& s = g.shape;
  std::string geometry;
  switch (s.type) {
    case Shape::Type::Box:
      geometry = "<box size=\"" + exact(s.dimensions[0]) + " " + exact(s.dimensions[1]) + " " + exact(s.dimensions[2]) + "\"/>";
      break;
    case Shape::Type::Sphere: geometry = "<sphere radius=\"" + exact(s.dimensions[0]) + "\"/>"; break;
    case Shape::Type::Cylinder:
      geometry = "<cylinder length=\"" + exact(s.dimensions[0]) + "\" radius=\"" + exact(s.dimensions[1]) + "\"/>";
      break;
    default: return;  // cones and planes have no URDF form
  }
  o << "    <" << tag << ">\n      " << originExact(g.origin) << "\n      <geometry>" << geometry << "</geometry>\n";
  if (!material.empty()) o << "      " << material << "\n";
  o << "    </" << tag << ">\n";
}

const char* jointType(JointModel::Type t) {
  switch (t) {
    case JointModel::Type::Revolute: return "revolute";
    case JointModel::Type::Continuous: return "continuous";
    case JointModel::Type::Prismatic: return "prismatic";
    case JointModel::Type::Fixed: return "fixed";
  }
  return "fixed";
}

std::string commentBlock(const std::string& comment) {
  if (comment.empty()) return "";
  std::string c = comment;
  for (std::size_t at = c.find("--"); at != std::string::npos; at = c.find("--")) c.replace(at, 2, "- -");
  return "<!-- " + c + " -->\n";
}

}  // namespace

std::string fittedUrdf(const RobotModel& model, const RobotFit& fit, const RobotFitOptions& options,
                       const std::string& comment) {
  MBM_ASSERT(fit.links.size() == model.links().size());
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n" << commentBlock(comment) << "<robot name=\"" << escape(model.name()) << "\">\n";
  for (std::size_t i = 0; i < model.links().size(); ++i) {
    const LinkModel& link = model.links()[i];
    const LinkFit& lf = fit.links[i];
    o << "  <link name=\"" << escape(link.name) << "\">\n";
    const std::string material =
        "<material name=\"" + escape(link.name) + "_colour\"><color rgba=\"" + colourOf(link) + "\"/></material>";
    for (const char* tag : {"visual", "collision"}) {
      const bool visual = tag[0] == 'v';
      if (visual && !options.primitive_visuals) continue;
      for (const LinkGeometry& g : lf.kept_geometry) writeKept(o, g, tag, visual ? material : "");
      for (const Primitive& p : lf.primitives) writePrimitive(o, p, tag, visual ? material : "");
    }
    o << "  </link>\n";
  }
  for (const JointModel& j : model.joints()) {
    o << "  <joint name=\"" << escape(j.name) << "\" type=\"" << jointType(j.type) << "\">\n";
    o << "    <parent link=\"" << escape(model.link(j.parent_link).name) << "\"/>\n";
    o << "    <child link=\"" << escape(model.link(j.child_link).name) << "\"/>\n";
    o << "    " << originExact(j.origin) << "\n";
    if (j.type != JointModel::Type::Fixed) {
      o << "    <axis xyz=\"" << xyz(j.axis, exact) << "\"/>\n";
      o << "    <limit";
      if (j.type != JointModel::Type::Continuous) o << " lower=\"" << exact(j.lower) << "\" upper=\"" << exact(j.upper) << "\"";
      o << " effort=\"" << exact(j.max_effort) << "\" velocity=\"" << exact(j.max_velocity) << "\"/>\n";
      if (j.mimic_source >= 0)
        o << "    <mimic joint=\"" << escape(model.joint(j.mimic_source).name) << "\" multiplier=\""
          << exact(j.mimic_multiplier) << "\" offset=\"" << exact(j.mimic_offset) << "\"/>\n";
    }
    o << "  </joint>\n";
  }
  o << "</robot>\n";
  return o.str();
}

std::string modelSrdf(const RobotModel& model, const std::string& comment, const std::vector<DisabledPair>& extra) {
  std::ostringstream o;
  o << "<?xml version=\"1.0\"?>\n" << commentBlock(comment) << "<robot name=\"" << escape(model.name()) << "\">\n";
  const VirtualJoint& vj = model.virtualJoint();
  if (!vj.child_link.empty())
    o << "  <virtual_joint name=\"" << escape(vj.name) << "\" type=\"" << escape(vj.type) << "\" parent_frame=\""
      << escape(vj.parent_frame) << "\" child_link=\"" << escape(vj.child_link) << "\"/>\n";
  for (const GroupModel& g : model.groups()) {
    o << "  <group name=\"" << escape(g.name) << "\">\n";
    if (!g.subgroups.empty()) {
      std::set<int> covered;
      for (const std::string& sub : g.subgroups) {
        o << "    <group name=\"" << escape(sub) << "\"/>\n";
        if (const GroupModel* s = model.findGroup(sub)) covered.insert(s->joints.begin(), s->joints.end());
      }
      for (int j : g.joints)
        if (!covered.count(j)) o << "    <joint name=\"" << escape(model.joint(j).name) << "\"/>\n";
    } else if (!g.chain_base.empty() && g.tips.size() == 1) {
      o << "    <chain base_link=\"" << escape(g.chain_base) << "\" tip_link=\"" << escape(model.link(g.tips[0]).name)
        << "\"/>\n";
    } else {
      for (int l : g.links) o << "    <link name=\"" << escape(model.link(l).name) << "\"/>\n";
      for (int j : g.joints) o << "    <joint name=\"" << escape(model.joint(j).name) << "\"/>\n";
    }
    o << "  </group>\n";
  }
  for (const GroupState& s : model.groupStates()) {
    o << "  <group_state name=\"" << escape(s.name) << "\" group=\"" << escape(s.group) << "\">\n";
    for (const auto& [joint, value] : s.values)
      o << "    <joint name=\"" << escape(joint) << "\" value=\"" << exact(value) << "\"/>\n";
    o << "  </group_state>\n";
  }
  for (const EndEffector& e : model.endEffectors()) {
    o << "  <end_effector name=\"" << escape(e.name) << "\" parent_link=\"" << escape(e.parent_link) << "\" group=\""
      << escape(e.group) << "\"";
    if (!e.parent_group.empty()) o << " parent_group=\"" << escape(e.parent_group) << "\"";
    o << "/>\n";
  }
  for (const JointModel& j : model.joints())
    if (j.passive) o << "  <passive_joint name=\"" << escape(j.name) << "\"/>\n";
  for (const auto& [a, b] : model.disabledCollisions())
    o << "  <disable_collisions link1=\"" << escape(model.link(a).name) << "\" link2=\"" << escape(model.link(b).name)
      << "\" reason=\"Never\"/>\n";
  for (const DisabledPair& d : extra)
    o << "  <disable_collisions link1=\"" << escape(d.link_a) << "\" link2=\"" << escape(d.link_b) << "\" reason=\""
      << escape(d.reason) << "\"/>\n";
  o << "</robot>\n";
  return o.str();
}

std::filesystem::path writeFittedRobot(const RobotModel& model, const RobotFit& fit, const RobotFitOptions& options,
                                       const std::filesystem::path& dir, const std::string& name,
                                       const std::string& comment) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), "", "cannot create the output folder: " + ec.message());
  writeFileAtomic(dir / (name + ".urdf"), fittedUrdf(model, fit, options, comment));
  writeFileAtomic(dir / (name + ".srdf"), modelSrdf(model, comment, fit.disabled));

  std::ostringstream limits;
  limits << "# Joint limits of " << model.name() << " (MoveIt's joint_limits.yaml); positions are in the URDF.\n";
  limits << "joint_limits:\n";
  for (const JointModel& j : model.joints()) {
    if (j.type == JointModel::Type::Fixed) continue;
    limits << "  " << j.name << ":\n";
    limits << "    has_velocity_limits: " << (j.max_velocity > 0 ? "true" : "false") << "\n";
    limits << "    max_velocity: " << exact(j.max_velocity) << "\n";
    limits << "    has_acceleration_limits: " << (j.max_acceleration > 0 ? "true" : "false") << "\n";
    limits << "    max_acceleration: " << exact(j.max_acceleration) << "\n";
  }
  writeFileAtomic(dir / "joint_limits.yaml", limits.str());

  const bool kinematics = !model.kinematicsConfig().empty();
  if (kinematics) {
    std::ostringstream k;
    k << "# Kinematics solver settings per group (MoveIt's kinematics.yaml), as the source robot had them.\n";
    for (const auto& [group, settings] : model.kinematicsConfig()) {
      k << group << ":\n";
      for (const auto& [key, value] : settings) k << "  " << key << ": " << value << "\n";
    }
    writeFileAtomic(dir / "kinematics.yaml", k.str());
  }

  std::ostringstream d;
  d << "# " << name << ": robot description in the original MotionBenchMaker's format";
  if (!comment.empty()) d << " (" << comment << ")";
  d << ".\n";
  d << "urdf: " << name << ".urdf\nsrdf: " << name << ".srdf\n";
  if (kinematics) d << "kinematics: kinematics.yaml\n";
  d << "limits: joint_limits.yaml\n";
  const auto& state = model.description().default_state;
  if (!state.empty()) {
    d << "robot_state:\n  joint_state:\n    name: [";
    for (std::size_t i = 0; i < state.size(); ++i) d << (i ? ", " : "") << state[i].first;
    d << "]\n    position: [";
    for (std::size_t i = 0; i < state.size(); ++i) d << (i ? ", " : "") << exact(state[i].second);
    d << "]\n";
  }
  const auto yaml = dir / (name + ".yaml");
  writeFileAtomic(yaml, d.str());
  return yaml;
}

}  // namespace mbm
