// A motion planning request as moveit_msgs/MotionPlanRequest (the original's requestNNNN.yaml).
#pragma once

#include <mbm/math.h>
#include <mbm/scene.h>

#include <filesystem>
#include <string>
#include <vector>

namespace mbm {

struct JointConstraint {
  std::string joint_name;
  double position = 0.0;
  double tolerance_above = 0.0;
  double tolerance_below = 0.0;
  double weight = 1.0;
};

/// The origin of `link_name` shifted by target_point_offset (link frame) must lie inside the
/// union of the region shapes (poses in frame_id).
struct PositionConstraint {
  std::string frame_id;
  std::string link_name;
  Vec3 target_point_offset = Vec3::Zero();
  std::vector<Shape> region;
  std::vector<Pose> region_poses;
  double weight = 1.0;
};

/// The orientation of `link_name` (in frame_id) must be within the absolute axis tolerances
/// (radians) of `orientation`.
struct OrientationConstraint {
  std::string frame_id;
  std::string link_name;
  Quat orientation = Quat::Identity();
  double absolute_x_axis_tolerance = 0.0;
  double absolute_y_axis_tolerance = 0.0;
  double absolute_z_axis_tolerance = 0.0;
  int parameterization = 0;  // 0: XYZ Euler angles, 1: rotation vector (MoveIt's enum)
  double weight = 1.0;
};

struct Constraints {
  std::string name;
  std::vector<JointConstraint> joint_constraints;
  std::vector<PositionConstraint> position_constraints;
  std::vector<OrientationConstraint> orientation_constraints;
  bool empty() const {
    return joint_constraints.empty() && position_constraints.empty() &&
           orientation_constraints.empty();
  }
};

struct WorkspaceParameters {
  std::string frame_id;
  Vec3 min_corner{-1, -1, -1};
  Vec3 max_corner{1, 1, 1};
};

/// moveit_msgs/MotionPlanRequest, the fields mbm uses.
struct MotionPlanRequest {
  WorkspaceParameters workspace;
  RobotStateMsg start_state;
  std::vector<Constraints> goal_constraints;  // any one of them is a goal
  Constraints path_constraints;
  std::string pipeline_id;
  std::string planner_id;
  std::string group_name;
  int num_planning_attempts = 1;
  double allowed_planning_time = 5.0;  // seconds
  double max_velocity_scaling_factor = 0.0;
  double max_acceleration_scaling_factor = 0.0;
};

/// Reads a MotionPlanRequest YAML file; group_name is required, other fields default to the
/// values above (a missing joint tolerance is 0). Throws InputError naming file and field.
MotionPlanRequest loadMotionPlanRequest(const std::filesystem::path& file,
                                        const ResourceResolver& resolver);
MotionPlanRequest parseMotionPlanRequest(const std::string& text, const std::string& name,
                                         const ResourceResolver& resolver);
/// The scene as a request sees it: objects attached in the request's start state are moved
/// from the world (if there) onto their links, as MoveIt does. Returns a copy.
PlanningScene withStartAttachments(const PlanningScene& scene, const MotionPlanRequest& request);

std::string motionPlanRequestToYaml(const MotionPlanRequest& request);
void saveMotionPlanRequest(const MotionPlanRequest& request, const std::filesystem::path& file);

}  // namespace mbm
