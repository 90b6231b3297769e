// Per-thread kinematic state, forward kinematics and Jacobians:
//   KinematicState state(model);             // one per thread
//   state.setPositions(q);                   // variable order of the model
//   forwardKinematics(*model, state);        // fills state.linkPose(i); no allocation
#pragma once

#include <mbm/robot_model.h>

#include <Eigen/StdVector>
#include <memory>
#include <string>
#include <vector>

namespace mbm {

struct RobotStateMsg;
namespace detail {
struct FkProgram;  // forward kinematics steps precomputed from the model (kinematics.cpp)
class SphereLayer;  // writes the poses its batched forward kinematics computed (the same bits)
}

/// Mutable per-thread data: variable values, the root (virtual joint) pose and the world
/// pose of every link after forwardKinematics().
class KinematicState {
 public:
  explicit KinematicState(RobotModelPtr model);

  const RobotModel& model() const { return *model_; }
  const RobotModelPtr& modelPtr() const { return model_; }

  /// Variable values (size model().variableCount()), in the model's variable order.
  const VecX& positions() const { return positions_; }
  VecX& positions() { return positions_; }
  double position(int variable) const { return positions_[variable]; }
  void setPosition(int variable, double value) { positions_[variable] = value; }
  void setPositions(const VecX& q) { positions_ = q; }
  /// Values of a group's active joints (size group.variables.size()), group order.
  void setGroupPositions(const GroupModel& group, const double* values);
  void groupPositions(const GroupModel& group, double* values) const;
  VecX groupPositions(const GroupModel& group) const;

  /// Applies named values. Unknown names throw InputError naming `source` and the joint.
  /// Values outside the limits are kept (the original's datasets hold such values for
  /// joints outside the planning group) with one warning per joint and process.
  void setNamedPositions(const std::vector<std::string>& names, const std::vector<double>& values,
                         const std::string& source = "robot state");
  /// Applies a RobotState message: joint values and the virtual joint's transform.
  void apply(const RobotStateMsg& msg, const std::string& source = "robot state");

  /// World pose of the robot's root link (the virtual joint's transform).
  const Pose& rootPose() const { return root_pose_; }
  void setRootPose(const Pose& pose) { root_pose_ = pose; }

  /// World pose of link i, valid after forwardKinematics().
  const Pose& linkPose(int link) const { return link_poses_[static_cast<std::size_t>(link)]; }
  const std::vector<Pose, Eigen::aligned_allocator<Pose>>& linkPoses() const {
    return link_poses_;
  }

  /// Resets to the model's default positions and an identity root pose.
  void setToDefault();

 private:
  friend void forwardKinematics(const RobotModel&, KinematicState&);
  friend class detail::SphereLayer;
  RobotModelPtr model_;
  VecX positions_;
  Pose root_pose_ = Pose::Identity();
  std::vector<Pose, Eigen::aligned_allocator<Pose>> link_poses_;
  std::vector<double> joint_values_;  // effective value per joint (mimic applied)
  std::shared_ptr<const detail::FkProgram> fk_;  // shared by copies; immutable
  std::vector<double> angles_;  // forward kinematics scratch: angle, sine, cosine per turning joint
};

/// Computes the world pose of every link from the state's positions and root pose. Mimic
/// joints take their value from their source (and the state's value is updated to match).
/// Performs no heap allocation.
void forwardKinematics(const RobotModel& model, KinematicState& state);

/// Geometric Jacobian (6 x group.variables.size(); rows: linear velocity then angular
/// velocity, world frame) of the point `point_in_link` (link frame) on `link`, with respect to
/// the group's active variables. Mimic joints add to their source's column. Needs
/// forwardKinematics() first. `J` must be preallocated to the right size (no allocation).
void jacobian(const RobotModel& model, const KinematicState& state, const GroupModel& group,
              int link, const Vec3& point_in_link, Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J);

/// True when every active variable of the group is within its bounds (+ tolerance).
bool withinBounds(const RobotModel& model, const GroupModel& group, const VecX& positions,
                  double tolerance = 1e-9);

}  // namespace mbm
