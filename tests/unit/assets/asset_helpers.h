// Helpers of the built-in asset tests: URDF primitives through urdfdom, forward kinematics,
// and a sampling overlap test for primitives (independent of mbm's own model and checker).
#pragma once

#include <mbm/math.h>
#include <mbm/paths.h>
#include <mbm/primitive_fit.h>

#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <random>
#include <string>
#include <vector>

namespace mbm::test {

inline urdf::ModelInterfaceSharedPtr parseFile(const std::filesystem::path& file) {
  auto model = urdf::parseURDF(readTextFile(file));
  EXPECT_TRUE(model) << file << " does not parse";
  return model;
}

inline Pose toPose(const urdf::Pose& p) {
  Pose T = Pose::Identity();
  T.linear() = Quat(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).toRotationMatrix();
  T.translation() = Vec3(p.position.x, p.position.y, p.position.z);
  return T;
}

// A link's collision elements as primitives, each element on its own (a capsule written as
// a cylinder and two spheres is three primitives; their union is the capsule).
inline std::vector<Primitive> collisionPrimitives(const urdf::Link& link) {
  std::vector<Primitive> out;
  for (const auto& c : link.collision_array) {
    const Pose T = toPose(c->origin);
    if (const auto b = std::dynamic_pointer_cast<urdf::Box>(c->geometry))
      out.push_back(Box{T, Vec3(b->dim.x, b->dim.y, b->dim.z)});
    else if (const auto s = std::dynamic_pointer_cast<urdf::Sphere>(c->geometry))
      out.push_back(Sphere{T, s->radius});
    else if (const auto y = std::dynamic_pointer_cast<urdf::Cylinder>(c->geometry))
      out.push_back(Cylinder{T, y->length, y->radius});
    else
      ADD_FAILURE() << link.name << ": a collision element is not a box, sphere or cylinder";
  }
  return out;
}

// The same, with cylinder + two end-cap spheres fused into capsules (for volumes).
inline std::vector<Primitive> fusedPrimitives(const std::vector<Primitive>& prims) {
  std::vector<Primitive> out;
  std::vector<bool> used(prims.size(), false);
  for (std::size_t i = 0; i < prims.size(); ++i) {
    const auto* cyl = std::get_if<Cylinder>(&prims[i]);
    if (!cyl) continue;
    const Vec3 axis = cyl->pose.linear().col(2), c = cyl->pose.translation();
    std::vector<std::size_t> caps;
    for (std::size_t j = 0; j < prims.size(); ++j) {
      const auto* s = std::get_if<Sphere>(&prims[j]);
      if (!s || used[j] || std::abs(s->radius - cyl->radius) > 1e-9) continue;
      const Vec3 d = s->pose.translation() - c;
      if ((d.cross(axis)).norm() < 1e-6 && std::abs(std::abs(d.dot(axis)) - 0.5 * cyl->length) < 1e-6)
        caps.push_back(j);
    }
    if (caps.size() == 2) {
      used[i] = used[caps[0]] = used[caps[1]] = true;
      out.push_back(Capsule{cyl->pose, cyl->length, cyl->radius});
    }
  }
  for (std::size_t i = 0; i < prims.size(); ++i)
    if (!used[i]) out.push_back(prims[i]);
  return out;
}

inline bool insideAny(const Vec3& p, const std::vector<Primitive>& prims) {
  for (const Primitive& q : prims)
    if (inside(p, q)) return true;
  return false;
}

// Link poses for joint values (urdfdom's tree; mimic joints follow their source).
inline std::map<std::string, Pose> forwardKinematics(const urdf::ModelInterface& m,
                                              const std::map<std::string, double>& q) {
  std::map<std::string, Pose> poses{{m.getRoot()->name, Pose::Identity()}};
  std::vector<urdf::LinkConstSharedPtr> stack{m.getRoot()};
  while (!stack.empty()) {
    const auto link = stack.back();
    stack.pop_back();
    for (const auto& j : link->child_joints) {
      Pose T = poses[link->name] * toPose(j->parent_to_joint_origin_transform);
      const std::string source = j->mimic ? j->mimic->joint_name : j->name;
      double v = q.count(source) ? q.at(source) : 0.0;
      if (j->mimic) v = j->mimic->multiplier * v + j->mimic->offset;
      const Vec3 axis(j->axis.x, j->axis.y, j->axis.z);
      if (j->type == urdf::Joint::REVOLUTE || j->type == urdf::Joint::CONTINUOUS)
        T = T * Pose(Eigen::AngleAxisd(v, axis));
      else if (j->type == urdf::Joint::PRISMATIC)
        T = T * Pose(Eigen::Translation3d(v * axis));
      poses[j->child_link_name] = T;
    }
    for (const auto& c : link->child_links) stack.push_back(c);
  }
  return poses;
}

// Points on the surface of a primitive (deterministic for a given rng state).
inline std::vector<Vec3> surfacePoints(const Primitive& p, std::mt19937& rng, int n) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<Vec3> out;
  for (int i = 0; i < n; ++i) {
    if (const auto* b = std::get_if<Box>(&p)) {
      Vec3 l(u(rng), u(rng), u(rng));
      l[i % 3] = (i / 3) % 2 ? 1.0 : -1.0;
      out.push_back(b->pose * Vec3(l.cwiseProduct(0.5 * b->size)));
    } else if (const auto* s = std::get_if<Sphere>(&p)) {
      out.push_back(s->pose * Vec3(s->radius * Vec3(g(rng), g(rng), g(rng)).normalized()));
    } else if (const auto* c = std::get_if<Cylinder>(&p)) {
      const double a = std::numbers::pi * u(rng);
      const double r = i % 3 == 0 ? c->radius * std::sqrt(std::abs(u(rng))) : c->radius;
      const double z = i % 3 == 0 ? (i % 2 ? 0.5 : -0.5) * c->length : 0.5 * c->length * u(rng);
      out.push_back(c->pose * Vec3(r * std::cos(a), r * std::sin(a), z));
    }
  }
  return out;
}

// True when a surface sample of one set lies inside the other set (both in one frame). Two
// convex solids that overlap have a surface point of one inside the other, so dense samples
// find any overlap deeper than their spacing.
inline bool overlapBySampling(const std::vector<Primitive>& a, const std::vector<Primitive>& b,
                              std::mt19937& rng, int samples_per_primitive = 2000) {
  for (const Primitive& p : a)
    for (const Vec3& x : surfacePoints(p, rng, samples_per_primitive))
      if (insideAny(x, b)) return true;
  for (const Primitive& p : b)
    for (const Vec3& x : surfacePoints(p, rng, samples_per_primitive))
      if (insideAny(x, a)) return true;
  return false;
}

/// A primitive moved by `T` (its pose becomes T * pose).
inline Primitive moved(Primitive p, const Pose& T) {
  std::visit([&](auto& s) { s.pose = T * s.pose; }, p);
  return p;
}

}  // namespace mbm::test
