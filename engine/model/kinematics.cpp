#include <mbm/error.h>
#include <mbm/kinematics.h>
#include <mbm/log.h>
#include <mbm/scene.h>

#include <cmath>

namespace mbm {

KinematicState::KinematicState(RobotModelPtr model) : model_(std::move(model)) {
  MBM_ASSERT(model_ != nullptr);
  link_poses_.assign(model_->links().size(), Pose::Identity());
  joint_values_.assign(model_->joints().size(), 0.0);
  setToDefault();
}

void KinematicState::setToDefault() {
  const auto& d = model_->defaultPositions();
  positions_ = Eigen::Map<const VecX>(d.data(), static_cast<Eigen::Index>(d.size()));
  root_pose_ = Pose::Identity();
}

void KinematicState::setGroupPositions(const GroupModel& group, const double* values) {
  for (std::size_t i = 0; i < group.variables.size(); ++i) positions_[group.variables[i]] = values[i];
}

void KinematicState::groupPositions(const GroupModel& group, double* values) const {
  for (std::size_t i = 0; i < group.variables.size(); ++i) values[i] = positions_[group.variables[i]];
}

VecX KinematicState::groupPositions(const GroupModel& group) const {
  VecX q(static_cast<Eigen::Index>(group.variables.size()));
  groupPositions(group, q.data());
  return q;
}

void KinematicState::setNamedPositions(const std::vector<std::string>& names,
                                       const std::vector<double>& values,
                                       const std::string& source) {
  if (names.size() != values.size())
    throw InputError(source, "joint_state", "expected " + std::to_string(names.size()) +
                                                " positions (one per name), got " +
                                                std::to_string(values.size()));
  for (std::size_t i = 0; i < names.size(); ++i) {
    const int v = model_->variableIndex(names[i]);
    if (v < 0) {
      if (model_->jointIndex(names[i]) >= 0) continue;  // a fixed joint: nothing to set
      throw InputError(source, "joint_state.name[" + std::to_string(i) + "]",
                       "unknown joint '" + names[i] + "' for robot '" + model_->name() + "'");
    }
    const JointModel& j = model_->joint(model_->variableJoint(v));
    const double x = values[i];
    if (!std::isfinite(x))
      throw InputError(source, "joint_state.position[" + std::to_string(i) + "]",
                       "expected a finite number for joint '" + names[i] + "'");
    if (!j.wraps() && (x < j.lower - 1e-9 || x > j.upper + 1e-9))
      warnOnce("limits:" + model_->name() + ":" + names[i],
               source + ": joint '" + names[i] + "' = " + std::to_string(x) +
                   " is outside its limits [" + std::to_string(j.lower) + ", " +
                   std::to_string(j.upper) + "]; kept as given");
    positions_[v] = x;
  }
}

void KinematicState::apply(const RobotStateMsg& msg, const std::string& source) {
  setNamedPositions(msg.joint_names, msg.joint_positions, source);
  for (std::size_t i = 0; i < msg.multi_dof_names.size(); ++i)
    if (msg.multi_dof_names[i] == model_->virtualJoint().name) root_pose_ = msg.multi_dof_transforms[i];
}

void forwardKinematics(const RobotModel& model, KinematicState& state) {
  const auto& joints = model.joints();
  auto& poses = state.link_poses_;
  poses[0] = state.root_pose_;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const JointModel& j = joints[i];
    Pose& child = poses[static_cast<std::size_t>(j.child_link)];
    const Pose& parent = poses[static_cast<std::size_t>(j.parent_link)];
    double q = 0.0;
    if (j.variable >= 0) {
      if (j.mimic_source >= 0) {
        const int sv = joints[static_cast<std::size_t>(j.mimic_source)].variable;
        q = j.mimic_multiplier * state.positions_[sv] + j.mimic_offset;
        state.positions_[j.variable] = q;
      } else {
        q = state.positions_[j.variable];
      }
    }
    state.joint_values_[i] = q;
    const Mat3& O = j.origin.linear();
    const auto Pl = parent.linear();
    switch (j.type) {
      case JointModel::Type::Fixed:
        child.linear().noalias() = Pl * O;
        child.translation().noalias() = Pl * j.origin.translation();
        child.translation() += parent.translation();
        break;
      case JointModel::Type::Revolute:
      case JointModel::Type::Continuous: {
        Mat3 M;
        if (j.axis_index >= 0) {
          // Rotation about a frame axis: mix two columns of the origin's rotation.
          const double angle = j.axis_sign * q;
          const double c = std::cos(angle), s = std::sin(angle);
          const int a = j.axis_index, b = (a + 1) % 3, d = (a + 2) % 3;
          M.col(a) = O.col(a);
          M.col(b) = c * O.col(b) + s * O.col(d);
          M.col(d) = c * O.col(d) - s * O.col(b);
        } else {
          M.noalias() = O * Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
        }
        child.linear().noalias() = Pl * M;
        child.translation().noalias() = Pl * j.origin.translation();
        child.translation() += parent.translation();
        break;
      }
      case JointModel::Type::Prismatic: {
        child.linear().noalias() = Pl * O;
        child.translation().noalias() = Pl * (j.origin.translation() + O * (j.axis * q));
        child.translation() += parent.translation();
        break;
      }
    }
  }
}

void jacobian(const RobotModel& model, const KinematicState& state, const GroupModel& group,
              int link, const Vec3& point_in_link,
              Eigen::Ref<Eigen::Matrix<double, 6, Eigen::Dynamic>> J) {
  MBM_ASSERT(J.cols() == static_cast<Eigen::Index>(group.variables.size()));
  J.setZero();
  const Vec3 p = state.linkPose(link) * point_in_link;
  for (int l = link; l > 0;) {
    const LinkModel& lm = model.link(l);
    const JointModel& j = model.joint(lm.parent_joint);
    l = lm.parent_link;
    if (j.variable < 0) continue;
    int var = j.variable;
    double scale = 1.0;
    if (j.mimic_source >= 0) {
      var = model.joint(j.mimic_source).variable;
      scale = j.mimic_multiplier;
    }
    // Column of this variable in the group (groups are small: a linear search is cheapest).
    Eigen::Index col = -1;
    for (std::size_t c = 0; c < group.variables.size(); ++c)
      if (group.variables[c] == var) col = static_cast<Eigen::Index>(c);
    if (col < 0) continue;
    // Joint frame at the child link origin: the child pose already includes the joint motion,
    // which leaves the axis unchanged.
    const Pose& child = state.linkPose(j.child_link);
    const Vec3 axis = child.linear() * j.axis;
    if (j.type == JointModel::Type::Prismatic) {
      J.block<3, 1>(0, col) += scale * axis;
    } else {
      J.block<3, 1>(0, col) += scale * axis.cross(p - child.translation());
      J.block<3, 1>(3, col) += scale * axis;
    }
  }
}

bool withinBounds(const RobotModel& model, const GroupModel& group, const VecX& positions,
                  double tolerance) {
  for (int j : group.active_joints) {
    const JointModel& jm = model.joint(j);
    if (jm.wraps()) continue;
    const double x = positions[jm.variable];
    if (x < jm.lower - tolerance || x > jm.upper + tolerance) return false;
  }
  return true;
}

}  // namespace mbm
