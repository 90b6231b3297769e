// Compares a robot written by mbm robot fit-primitives (or a built-in robot) with the real
// robot it stands for: kinematics, semantics, and primitives enclosing every real mesh vertex.
#pragma once

#include "fixture.h"

#include <mbm/fit_sweep.h>
#include <mbm/kinematics.h>
#include <mbm/rng.h>
#include <mbm/robot_model.h>

#include <algorithm>
#include <optional>
#include <string>

namespace mbm::test {

inline bool insideShape(const Vec3& p, const LinkGeometry& g, double tol) {
  const Vec3 q = g.origin.inverse() * p;
  const Shape& s = g.shape;
  switch (s.type) {
    case Shape::Type::Box:
      return std::abs(q.x()) <= s.dimensions[0] / 2 + tol && std::abs(q.y()) <= s.dimensions[1] / 2 + tol &&
             std::abs(q.z()) <= s.dimensions[2] / 2 + tol;
    case Shape::Type::Sphere: return q.norm() <= s.dimensions[0] + tol;
    case Shape::Type::Cylinder:
      return std::abs(q.z()) <= s.dimensions[0] / 2 + tol && q.head<2>().norm() <= s.dimensions[1] + tol;
    default: return false;
  }
}

// Checks a fitted robot against the robot it was fitted to. Returns the number of vertices.
inline std::size_t compareFitted(const RobotModelPtr& real_ptr, const RobotModelPtr& fitted_ptr) {
  const RobotModel& real = *real_ptr;
  const RobotModel& fitted = *fitted_ptr;
  // Kinematics: the same joints, in the same order, with the same frames, axes and limits.
  EXPECT_EQ(fitted.name(), real.name());
  EXPECT_EQ(fitted.links().size(), real.links().size());
  EXPECT_EQ(fitted.joints().size(), real.joints().size());
  EXPECT_EQ(fitted.variableCount(), real.variableCount());
  for (const JointModel& j : real.joints()) {
    const int k = fitted.jointIndex(j.name);
    EXPECT_GE(k, 0) << j.name;
    if (k < 0) continue;
    const JointModel& f = fitted.joint(k);
    EXPECT_EQ(static_cast<int>(f.type), static_cast<int>(j.type)) << j.name;
    if (j.type != JointModel::Type::Fixed) {  // fixed joints' limits mean nothing
      EXPECT_EQ(f.lower, j.lower) << j.name;
      EXPECT_EQ(f.upper, j.upper) << j.name;
      EXPECT_EQ(f.max_velocity, j.max_velocity) << j.name;
    }
    EXPECT_EQ(f.passive, j.passive) << j.name;
    EXPECT_EQ(f.mimic_source >= 0 ? fitted.joint(f.mimic_source).name : "",
              j.mimic_source >= 0 ? real.joint(j.mimic_source).name : "")
        << j.name;
  }
  // Forward kinematics of every link at random states (same variable order).
  Rng rng(5);
  KinematicState a(std::shared_ptr<const RobotModel>(&real, [](const RobotModel*) {}));
  KinematicState b(std::shared_ptr<const RobotModel>(&fitted, [](const RobotModel*) {}));
  for (int t = 0; t < 50; ++t) {
    for (int v = 0; v < real.variableCount(); ++v) {
      const JointModel& j = real.joint(real.variableJoint(v));
      const double x = rng.uniform(j.lower, j.upper);
      a.setPosition(v, x);
      b.setPosition(fitted.variableIndex(real.variableName(v)), x);
    }
    forwardKinematics(real, a);
    forwardKinematics(fitted, b);
    for (std::size_t l = 0; l < real.links().size(); ++l) {
      const int m = fitted.linkIndex(real.links()[l].name);
      if (m < 0) {
        ADD_FAILURE() << real.links()[l].name << " missing";
        continue;
      }
      EXPECT_LE((a.linkPose(static_cast<int>(l)).matrix() - b.linkPose(m).matrix()).cwiseAbs().maxCoeff(), 1e-9)
          << real.links()[l].name;
    }
  }
  // Semantics.
  for (const GroupModel& g : real.groups()) {
    const GroupModel* h = fitted.findGroup(g.name);
    EXPECT_NE(h, nullptr) << g.name;
    if (!h) continue;
    auto names = [](const RobotModel& m, const std::vector<int>& js, bool links) {
      std::vector<std::string> out;
      for (int i : js) out.push_back(links ? m.link(i).name : m.joint(i).name);
      std::sort(out.begin(), out.end());
      return out;
    };
    EXPECT_EQ(names(fitted, h->active_joints, false), names(real, g.active_joints, false)) << g.name;
    EXPECT_EQ(names(fitted, h->links, true), names(real, g.links, true)) << g.name;
    EXPECT_EQ(names(fitted, h->tips, true), names(real, g.tips, true)) << g.name;
  }
  // Every real disabled pair; extra ones only between a parent and its child (primitives of
  // adjacent links that touch where the meshes do not, as MoveIt disables adjacent links) or
  // between links whose meshes never touch over the one or two joints between them.
  for (const auto& [x, y] : fitted.disabledCollisions()) {
    const std::string &nx = fitted.link(x).name, &ny = fitted.link(y).name;
    if (real.collisionDisabled(real.linkIndex(nx), real.linkIndex(ny))) continue;
    if (fitted.link(x).parent_link == y || fitted.link(y).parent_link == x) continue;
    EXPECT_EQ(touchesOverJointsBetween(real_ptr, nx, ny), std::optional<bool>(false)) << "extra disabled pair " << nx << " " << ny;
  }
  for (const auto& [x, y] : real.disabledCollisions())
    EXPECT_TRUE(fitted.collisionDisabled(fitted.linkIndex(real.link(x).name), fitted.linkIndex(real.link(y).name)))
        << real.link(x).name << " " << real.link(y).name;
  EXPECT_EQ(fitted.endEffectors().size(), real.endEffectors().size());
  EXPECT_EQ(fitted.groupStates().size(), real.groupStates().size());
  EXPECT_EQ(fitted.virtualJoint().child_link, real.virtualJoint().child_link);
  EXPECT_EQ(fitted.virtualJoint().type, real.virtualJoint().type);
  // Geometry: no mesh left, and every vertex of every real collision mesh inside the link's
  // primitives (exactly: tolerance 0).
  std::size_t vertices = 0;
  for (const LinkModel& l : real.links()) {
    const LinkModel& f = fitted.link(fitted.linkIndex(l.name));
    EXPECT_EQ(f.collision.empty(), l.collision.empty()) << l.name;
    for (const LinkGeometry& g : f.collision) EXPECT_NE(g.shape.type, Shape::Type::Mesh) << l.name;
    for (const LinkGeometry& g : l.collision) {
      if (g.shape.type != Shape::Type::Mesh) continue;
      for (const Vec3& v : g.shape.mesh->vertices) {
        const Vec3 p = g.origin * v;
        ++vertices;
        const bool in = std::any_of(f.collision.begin(), f.collision.end(),
                                    [&](const LinkGeometry& h) { return insideShape(p, h, 0.0); });
        if (!in) {
          ADD_FAILURE() << l.name << ": vertex " << p.transpose() << " outside";
          return vertices;
        }
      }
    }
  }
  return vertices;
}

}  // namespace mbm::test
