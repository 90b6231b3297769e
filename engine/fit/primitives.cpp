// Volumes, containment tests, descriptions, and primitives enclosing points in a fixed frame.
#include "fit_detail.h"

#include <mbm/error.h>
#include <mbm/primitive_fit.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

namespace mbm {

using namespace fit_detail;

double volume(const Sphere& s) { return 4.0 / 3.0 * std::numbers::pi * std::pow(s.radius, 3); }

double volume(const Capsule& c) {
  return std::numbers::pi * c.radius * c.radius * c.length +
         4.0 / 3.0 * std::numbers::pi * std::pow(c.radius, 3);
}

double volume(const Cylinder& c) { return std::numbers::pi * c.radius * c.radius * c.length; }

double volume(const Box& b) { return b.size.prod(); }

double volume(const Primitive& p) {
  return std::visit([](const auto& s) { return volume(s); }, p);
}

double totalVolume(const std::vector<Primitive>& primitives) {
  double v = 0.0;
  for (const Primitive& p : primitives) v += volume(p);
  return v;
}

double StandoffWeight::nearness(const Line& line, const Vec3& p) const {
  const double d2 = line.direction.normalized().cross(p - line.point).squaredNorm();
  return std::exp(-d2 / (reach * reach));
}

double fitCost(const std::vector<Primitive>& primitives, const ConvexHull& hull, const StandoffWeight& weight) {
  const double v = totalVolume(primitives);
  if (weight.uniform() || hull.triangles.empty()) return v;
  std::vector<Vec3> samples;
  for (const Primitive& p : primitives) {
    const std::vector<Vec3> s = surfaceSamples(p, 10);
    samples.insert(samples.end(), s.begin(), s.end());
  }
  std::vector<double> outside(samples.size(), -1.0);  // hull distances, computed when needed
  const HullPlanes planes(hull);
  double sum = 0.0;
  for (const StandoffWeight::Line& line : weight.lines) {
    double standoff = 0.0;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      const double g = weight.nearness(line, samples[i]);
      if (g < 1e-3) continue;
      if (outside[i] < 0) outside[i] = planes.distance(samples[i]);
      standoff = std::max(standoff, g * outside[i]);
    }
    sum += standoff;
  }
  return v * (1.0 + weight.extra * sum / weight.reach);
}

bool insideSphere(const Vec3& point, const Sphere& s, double tolerance) {
  return (point - s.pose.translation()).norm() <= s.radius + tolerance;
}

bool insideCapsule(const Vec3& point, const Capsule& c, double tolerance) {
  const Vec3 local = c.pose.inverse() * point;
  const double h = 0.5 * c.length;
  const Vec3 nearest(0.0, 0.0, std::clamp(local.z(), -h, h));
  return (local - nearest).norm() <= c.radius + tolerance;
}

bool insideCylinder(const Vec3& point, const Cylinder& c, double tolerance) {
  const Vec3 local = c.pose.inverse() * point;
  return std::abs(local.z()) <= 0.5 * c.length + tolerance &&
         local.head<2>().norm() <= c.radius + tolerance;
}

bool insideBox(const Vec3& point, const Box& b, double tolerance) {
  const Vec3 local = b.pose.inverse() * point;
  return (local.cwiseAbs() - 0.5 * b.size).maxCoeff() <= tolerance;
}

bool inside(const Vec3& point, const Primitive& p, double tolerance) {
  struct Visitor {
    const Vec3& point;
    double tolerance;
    bool operator()(const Sphere& s) const { return insideSphere(point, s, tolerance); }
    bool operator()(const Capsule& c) const { return insideCapsule(point, c, tolerance); }
    bool operator()(const Cylinder& c) const { return insideCylinder(point, c, tolerance); }
    bool operator()(const Box& b) const { return insideBox(point, b, tolerance); }
  };
  return std::visit(Visitor{point, tolerance}, p);
}

std::string primitiveName(const Primitive& p) {
  static const char* const names[] = {"sphere", "capsule", "cylinder", "box"};
  return names[p.index()];
}

std::string to_string(const Primitive& p) {
  std::ostringstream out;
  out.precision(6);
  const Pose& pose = std::visit([](const auto& s) -> const Pose& { return s.pose; }, p);
  const Vec3 c = pose.translation();
  const Vec3 z = pose.linear().col(2);
  out << primitiveName(p) << " centre (" << c.x() << ", " << c.y() << ", " << c.z() << ")";
  if (const auto* s = std::get_if<Sphere>(&p)) {
    out << " radius " << s->radius;
  } else if (const auto* cap = std::get_if<Capsule>(&p)) {
    out << " axis (" << z.x() << ", " << z.y() << ", " << z.z() << ") length " << cap->length
        << " radius " << cap->radius;
  } else if (const auto* cyl = std::get_if<Cylinder>(&p)) {
    out << " axis (" << z.x() << ", " << z.y() << ", " << z.z() << ") length " << cyl->length
        << " radius " << cyl->radius;
  } else if (const auto* b = std::get_if<Box>(&p)) {
    const Vec3 rpy = rpyFromRotation(pose.linear());
    out << " rpy (" << rpy.x() << ", " << rpy.y() << ", " << rpy.z() << ") size (" << b->size.x()
        << ", " << b->size.y() << ", " << b->size.z() << ")";
  }
  out << " volume " << volume(p);
  return out.str();
}

Sphere encloseSphere(const std::vector<Vec3>& points, const Vec3& center) {
  MBM_ASSERT(!points.empty());
  double r = 0.0;
  for (const Vec3& p : points) r = std::max(r, (p - center).norm());
  Sphere s;
  s.pose.translation() = center;
  s.radius = r + kRoundOffPad * pointSetScale(points);
  return s;
}

Capsule encloseCapsule(const std::vector<Vec3>& points, const Pose& pose) {
  MBM_ASSERT(!points.empty());
  const Pose inv = pose.inverse();
  std::vector<double> rho2(points.size()), z(points.size());
  double rho2_max = 0.0, z_max = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec3 l = inv * points[i];
    rho2[i] = l.head<2>().squaredNorm();
    z[i] = std::abs(l.z());
    rho2_max = std::max(rho2_max, rho2[i]);
    z_max = std::max(z_max, z[i]);
  }
  // For a radius r >= max rho, the shortest symmetric segment [-h, h] keeping every point
  // within r has h = max(|z| - sqrt(r^2 - rho^2)).
  const auto halfLength = [&](double r) {
    double h = 0.0;
    for (std::size_t i = 0; i < z.size(); ++i)
      h = std::max(h, z[i] - std::sqrt(std::max(0.0, r * r - rho2[i])));
    return h;
  };
  const double r_lo = std::sqrt(rho2_max), r_hi = std::sqrt(rho2_max + z_max * z_max);
  const double r = minimize1D(
      [&](double r) {
        Capsule c{pose, 2.0 * halfLength(r), r};
        return volume(c);
      },
      r_lo, r_hi);
  Capsule c{pose, 2.0 * halfLength(r), 0.0};
  // Exact radius for the chosen segment.
  const double h = 0.5 * c.length;
  double rad = 0.0;
  for (std::size_t i = 0; i < z.size(); ++i) {
    const double dz = std::max(0.0, z[i] - h);
    rad = std::max(rad, std::sqrt(rho2[i] + dz * dz));
  }
  c.radius = rad + kRoundOffPad * pointSetScale(points);
  return c;
}

Cylinder encloseCylinder(const std::vector<Vec3>& points, const Pose& pose) {
  MBM_ASSERT(!points.empty());
  const Pose inv = pose.inverse();
  double r = 0.0, h = 0.0;
  for (const Vec3& p : points) {
    const Vec3 l = inv * p;
    r = std::max(r, l.head<2>().norm());
    h = std::max(h, std::abs(l.z()));
  }
  const double pad = kRoundOffPad * pointSetScale(points);
  return {pose, 2.0 * (h + pad), r + pad};
}

Box encloseBox(const std::vector<Vec3>& points, const Pose& pose) {
  MBM_ASSERT(!points.empty());
  const Pose inv = pose.inverse();
  Vec3 half = Vec3::Zero();
  for (const Vec3& p : points) half = half.cwiseMax((inv * p).cwiseAbs());
  const double pad = kRoundOffPad * pointSetScale(points);
  return {pose, 2.0 * (half.array() + pad).matrix()};
}

}  // namespace mbm
