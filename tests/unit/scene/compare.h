// Field-by-field comparison of scenes and requests, doubles compared exactly (for round trips).
#pragma once

#include <gtest/gtest.h>

#include <mbm/request.h>
#include <mbm/scene.h>

#include <string>

namespace mbm::test {

inline void expectSame(const Pose& a, const Pose& b, const std::string& what) {
  EXPECT_TRUE(a.matrix() == b.matrix()) << what << ":\n" << a.matrix() << "\nvs\n" << b.matrix();
}

inline void expectSame(const Quat& a, const Quat& b, const std::string& what) {
  EXPECT_TRUE(a.coeffs() == b.coeffs()) << what << ": " << a.coeffs().transpose() << " vs "
                                        << b.coeffs().transpose();
}

inline void expectSame(const Shape& a, const Shape& b, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.dimensions, b.dimensions);
  EXPECT_EQ(a.mesh_resource, b.mesh_resource);
  EXPECT_TRUE(a.mesh_scale == b.mesh_scale);
  EXPECT_EQ(a.plane, b.plane);
  ASSERT_EQ(a.mesh == nullptr, b.mesh == nullptr);
  if (a.mesh) {
    EXPECT_EQ(a.mesh->vertices, b.mesh->vertices);
    EXPECT_EQ(a.mesh->triangles, b.mesh->triangles);
  }
}

inline void expectSameShapes(const std::vector<Shape>& a, const std::vector<Pose>& ap,
                             const std::vector<Shape>& b, const std::vector<Pose>& bp,
                             const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  ASSERT_EQ(ap.size(), bp.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    expectSame(a[i], b[i], what + " shape " + std::to_string(i));
    expectSame(ap[i], bp[i], what + " shape pose " + std::to_string(i));
  }
}

inline void expectSame(const CollisionObject& a, const CollisionObject& b, const std::string& what) {
  const std::string w = what + " '" + a.id + "'";
  EXPECT_EQ(a.id, b.id) << w;
  EXPECT_EQ(a.frame_id, b.frame_id) << w;
  expectSame(a.pose, b.pose, w + " pose");
  expectSameShapes(a.shapes, a.shape_poses, b.shapes, b.shape_poses, w);
}

inline void expectSame(const RobotStateMsg& a, const RobotStateMsg& b, const std::string& what) {
  EXPECT_EQ(a.joint_names, b.joint_names) << what;
  EXPECT_EQ(a.joint_positions, b.joint_positions) << what;
  EXPECT_EQ(a.multi_dof_names, b.multi_dof_names) << what;
  ASSERT_EQ(a.multi_dof_transforms.size(), b.multi_dof_transforms.size()) << what;
  for (std::size_t i = 0; i < a.multi_dof_transforms.size(); ++i)
    expectSame(a.multi_dof_transforms[i], b.multi_dof_transforms[i], what + " multi-DOF transform");
  ASSERT_EQ(a.attached.size(), b.attached.size()) << what;
  for (std::size_t i = 0; i < a.attached.size(); ++i) {
    EXPECT_EQ(a.attached[i].link_name, b.attached[i].link_name) << what;
    EXPECT_EQ(a.attached[i].touch_links, b.attached[i].touch_links) << what;
    EXPECT_EQ(a.attached[i].weight, b.attached[i].weight) << what;
    expectSame(a.attached[i].object, b.attached[i].object, what + " attached object");
  }
  EXPECT_EQ(a.is_diff, b.is_diff) << what;
}

inline void expectSame(const PlanningScene& a, const PlanningScene& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.robot_model_name, b.robot_model_name);
  EXPECT_EQ(a.is_diff, b.is_diff);
  expectSame(a.robot_state, b.robot_state, "robot_state");
  ASSERT_EQ(a.fixed_frame_transforms.size(), b.fixed_frame_transforms.size());
  for (std::size_t i = 0; i < a.fixed_frame_transforms.size(); ++i) {
    EXPECT_EQ(a.fixed_frame_transforms[i].parent_frame, b.fixed_frame_transforms[i].parent_frame);
    EXPECT_EQ(a.fixed_frame_transforms[i].child_frame, b.fixed_frame_transforms[i].child_frame);
    expectSame(a.fixed_frame_transforms[i].transform, b.fixed_frame_transforms[i].transform,
               "fixed frame transform");
  }
  EXPECT_EQ(a.acm.names, b.acm.names);
  EXPECT_EQ(a.acm.entries, b.acm.entries);
  EXPECT_EQ(a.acm.default_names, b.acm.default_names);
  EXPECT_EQ(a.acm.default_values, b.acm.default_values);
  ASSERT_EQ(a.objects.size(), b.objects.size());
  for (std::size_t i = 0; i < a.objects.size(); ++i)
    expectSame(a.objects[i], b.objects[i], "object " + std::to_string(i));
}

inline void expectSame(const Constraints& a, const Constraints& b, const std::string& what) {
  EXPECT_EQ(a.name, b.name) << what;
  ASSERT_EQ(a.joint_constraints.size(), b.joint_constraints.size()) << what;
  for (std::size_t i = 0; i < a.joint_constraints.size(); ++i) {
    const auto &x = a.joint_constraints[i], &y = b.joint_constraints[i];
    EXPECT_EQ(x.joint_name, y.joint_name) << what;
    EXPECT_EQ(x.position, y.position) << what;
    EXPECT_EQ(x.tolerance_above, y.tolerance_above) << what;
    EXPECT_EQ(x.tolerance_below, y.tolerance_below) << what;
    EXPECT_EQ(x.weight, y.weight) << what;
  }
  ASSERT_EQ(a.position_constraints.size(), b.position_constraints.size()) << what;
  for (std::size_t i = 0; i < a.position_constraints.size(); ++i) {
    const auto &x = a.position_constraints[i], &y = b.position_constraints[i];
    EXPECT_EQ(x.frame_id, y.frame_id) << what;
    EXPECT_EQ(x.link_name, y.link_name) << what;
    EXPECT_TRUE(x.target_point_offset == y.target_point_offset) << what;
    expectSameShapes(x.region, x.region_poses, y.region, y.region_poses, what + " region");
    EXPECT_EQ(x.weight, y.weight) << what;
  }
  ASSERT_EQ(a.orientation_constraints.size(), b.orientation_constraints.size()) << what;
  for (std::size_t i = 0; i < a.orientation_constraints.size(); ++i) {
    const auto &x = a.orientation_constraints[i], &y = b.orientation_constraints[i];
    EXPECT_EQ(x.frame_id, y.frame_id) << what;
    EXPECT_EQ(x.link_name, y.link_name) << what;
    expectSame(x.orientation, y.orientation, what + " orientation");
    EXPECT_EQ(x.absolute_x_axis_tolerance, y.absolute_x_axis_tolerance) << what;
    EXPECT_EQ(x.absolute_y_axis_tolerance, y.absolute_y_axis_tolerance) << what;
    EXPECT_EQ(x.absolute_z_axis_tolerance, y.absolute_z_axis_tolerance) << what;
    EXPECT_EQ(x.parameterization, y.parameterization) << what;
    EXPECT_EQ(x.weight, y.weight) << what;
  }
}

inline void expectSame(const MotionPlanRequest& a, const MotionPlanRequest& b) {
  EXPECT_EQ(a.workspace.frame_id, b.workspace.frame_id);
  EXPECT_TRUE(a.workspace.min_corner == b.workspace.min_corner);
  EXPECT_TRUE(a.workspace.max_corner == b.workspace.max_corner);
  expectSame(a.start_state, b.start_state, "start_state");
  ASSERT_EQ(a.goal_constraints.size(), b.goal_constraints.size());
  for (std::size_t i = 0; i < a.goal_constraints.size(); ++i)
    expectSame(a.goal_constraints[i], b.goal_constraints[i], "goal " + std::to_string(i));
  expectSame(a.path_constraints, b.path_constraints, "path_constraints");
  EXPECT_EQ(a.pipeline_id, b.pipeline_id);
  EXPECT_EQ(a.planner_id, b.planner_id);
  EXPECT_EQ(a.group_name, b.group_name);
  EXPECT_EQ(a.num_planning_attempts, b.num_planning_attempts);
  EXPECT_EQ(a.allowed_planning_time, b.allowed_planning_time);
  EXPECT_EQ(a.max_velocity_scaling_factor, b.max_velocity_scaling_factor);
  EXPECT_EQ(a.max_acceleration_scaling_factor, b.max_acceleration_scaling_factor);
}

}  // namespace mbm::test
