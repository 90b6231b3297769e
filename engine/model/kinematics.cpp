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
  fk_ = std::make_shared<const detail::FkProgram>(*model_);
  trig_.assign(2 * model_->joints().size(), 0.0);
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

namespace {

// The general forward kinematics, for any model (no precomputed steps).
void genericForwardKinematics(const RobotModel& model, const Pose& root, VecX& positions,
                              std::vector<Pose, Eigen::aligned_allocator<Pose>>& poses,
                              std::vector<double>& joint_values) {
  const auto& joints = model.joints();
  poses[0] = root;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const JointModel& j = joints[i];
    Pose& child = poses[static_cast<std::size_t>(j.child_link)];
    const Pose& parent = poses[static_cast<std::size_t>(j.parent_link)];
    double q = 0.0;
    if (j.variable >= 0) {
      if (j.mimic_source >= 0) {
        const int sv = joints[static_cast<std::size_t>(j.mimic_source)].variable;
        q = j.mimic_multiplier * positions[sv] + j.mimic_offset;
        positions[j.variable] = q;
      } else {
        q = positions[j.variable];
      }
    }
    joint_values[i] = q;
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

// sin and cos of x together, to within an ulp or so of std::sin and std::cos: fdlibm's
// kernels on [-pi/4, pi/4] after a Cody-Waite reduction by pi/2, without branches (random
// joint angles make the quadrant unpredictable), for |x| < 1e5.
inline void sinCos(double x, double& s, double& c) {
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kPio2Hi = 1.57079632673412561417e+00;  // first 33 bits of pi/2
  constexpr double kPio2Lo = 6.07710050650619224932e-11;  // pi/2 - kPio2Hi
  const int n = static_cast<int>(x * kTwoOverPi + std::copysign(0.5, x));  // nearest integer
  const double k = static_cast<double>(n);
  const double r = (x - k * kPio2Hi) - k * kPio2Lo;
  const double z = r * r;
  const double sr = r + r * z * (-1.66666666666666324348e-01 +
                                 z * (8.33333333332248946124e-03 +
                                      z * (-1.98412698298579493134e-04 +
                                           z * (2.75573137070700676789e-06 +
                                                z * (-2.50507602534068634195e-08 + z * 1.58969099521155010221e-10)))));
  const double hz = 0.5 * z, w = 1.0 - hz;
  const double cr = w + (((1.0 - w) - hz) +
                         z * z * (4.16666666666666019037e-02 +
                                  z * (-1.38888888888741095749e-03 +
                                       z * (2.48015872894767294178e-05 +
                                            z * (-2.75573143513906633035e-07 +
                                                 z * (2.08757232129817482790e-09 + z * -1.13596475577881948265e-11))))));
  // Quadrant n mod 4: sin and cos of r + n pi/2 are +-sin r or +-cos r.
  const double v[2] = {sr, cr};
  s = v[n & 1] * (1.0 - static_cast<double>(n & 2));
  c = v[(n & 1) ^ 1] * (1.0 - static_cast<double>((n + 1) & 2));
}

}  // namespace

/// Forward kinematics of one model as a list of steps, one per joint, with what can be known
/// beforehand: the exact non-zero entries of each joint origin's rotation (URDF origins are
/// mostly rotations about one axis, with exact zeros elsewhere), so that the parent's rotation
/// times the origin's costs only the products that are not multiplications by zero.
struct detail::FkProgram {
  struct Step {
    int parent = 0, child = 0;
    int a = 2, b = 0, d = 1;   // revolute about frame axis a: the other two, in order
    int count[3] = {0, 0, 0};  // per column of the origin's rotation: its non-zero entries
    int row[3][3] = {};
    double value[3][3] = {};
  };
  std::vector<Step> steps;     // per joint, in the model's joint order
  std::vector<int> revolute;   // the joints that turn about a frame axis: they need sin, cos

  explicit FkProgram(const RobotModel& model) {
    for (const JointModel& j : model.joints()) {
      if ((j.type == JointModel::Type::Revolute || j.type == JointModel::Type::Continuous) && j.axis_index >= 0)
        revolute.push_back(static_cast<int>(steps.size()));
      Step st;
      st.parent = j.parent_link;
      st.child = j.child_link;
      if (j.axis_index >= 0) {
        st.a = j.axis_index;
        st.b = (st.a + 1) % 3;
        st.d = (st.a + 2) % 3;
      }
      const Mat3& O = j.origin.linear();
      for (int k = 0; k < 3; ++k)
        for (int r = 0; r < 3; ++r)
          if (O(r, k) != 0.0) {
            st.row[k][st.count[k]] = r;
            st.value[k][st.count[k]++] = O(r, k);
          }
      steps.push_back(st);
    }
  }

  /// out = the parent's rotation (column-major 4x4 storage P) times column k of the origin's.
  static void column(const Step& st, int k, const double* P, double* out) {
    out[0] = out[1] = out[2] = 0.0;
    for (int i = 0; i < st.count[k]; ++i) {
      const double v = st.value[k][i];
      const double* p = P + 4 * st.row[k][i];
      out[0] += v * p[0];
      out[1] += v * p[1];
      out[2] += v * p[2];
    }
  }
};

void forwardKinematics(const RobotModel& model, KinematicState& state) {
  if (!state.fk_ || &model != state.model_.get()) {
    genericForwardKinematics(model, state.root_pose_, state.positions_, state.link_poses_, state.joint_values_);
    return;
  }
  using Program = detail::FkProgram;
  const auto& joints = model.joints();
  const auto& steps = state.fk_->steps;
  auto& poses = state.link_poses_;
  auto& trig = state.trig_;
  // First the joint values and every revolute joint's sine and cosine: independent of each
  // other, unlike the chain of poses below, so they overlap in the pipeline.
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const JointModel& j = joints[i];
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
  }
  bool far = false;
  for (const int i : state.fk_->revolute) {
    const auto k = static_cast<std::size_t>(i);
    const double x = joints[k].axis_sign * state.joint_values_[k];
    far |= !(std::abs(x) < 1e5);
    sinCos(std::abs(x) < 1e5 ? x : 0.0, trig[2 * k], trig[2 * k + 1]);
  }
  if (far)  // angles the reduction above does not cover
    for (const int i : state.fk_->revolute) {
      const auto k = static_cast<std::size_t>(i);
      const double x = joints[k].axis_sign * state.joint_values_[k];
      if (!(std::abs(x) < 1e5)) {
        trig[2 * k] = std::sin(x);
        trig[2 * k + 1] = std::cos(x);
      }
    }
  poses[0] = state.root_pose_;
  for (std::size_t i = 0; i < joints.size(); ++i) {
    const JointModel& j = joints[i];
    const Program::Step& st = steps[i];
    Pose& child = poses[static_cast<std::size_t>(st.child)];
    const Pose& parent = poses[static_cast<std::size_t>(st.parent)];
    const double q = state.joint_values_[i];
    // Plain scalars on the poses' column-major 4x4 storage: Eigen's block expressions cost
    // more here.
    const double* P = parent.matrix().data();
    double* C = child.matrix().data();
    const bool revolute = j.type == JointModel::Type::Revolute || j.type == JointModel::Type::Continuous;
    if (revolute && j.axis_index < 0) {  // rare: an axis off the frame axes
      child.linear().noalias() =
          parent.linear() * (j.origin.linear() * Eigen::AngleAxisd(q, j.axis).toRotationMatrix());
    } else if (revolute) {
      // The parent's rotation times the origin's, then the rotation about frame axis a: that
      // column stays, the two others mix.
      const double s = trig[2 * i], c = trig[2 * i + 1];
      double u[3], v[3];
      Program::column(st, st.a, P, C + 4 * st.a);
      Program::column(st, st.b, P, u);
      Program::column(st, st.d, P, v);
      double* cb = C + 4 * st.b;
      double* cd = C + 4 * st.d;
      for (int r = 0; r < 3; ++r) {
        cb[r] = c * u[r] + s * v[r];
        cd[r] = c * v[r] - s * u[r];
      }
    } else {
      for (int k = 0; k < 3; ++k) Program::column(st, k, P, C + 4 * k);
    }
    Vec3 t = j.origin.translation();
    if (j.type == JointModel::Type::Prismatic) t += j.origin.linear() * (j.axis * q);
    for (int r = 0; r < 3; ++r) C[12 + r] = P[12 + r] + P[r] * t[0] + P[4 + r] * t[1] + P[8 + r] * t[2];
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
