#include <mbm/error.h>
#include <mbm/kinematics.h>
#include <mbm/log.h>
#include <mbm/detail/fk_program.h>
#include <mbm/scene.h>

#include <cmath>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace mbm {

KinematicState::KinematicState(RobotModelPtr model) : model_(std::move(model)) {
  MBM_ASSERT(model_ != nullptr);
  link_poses_.assign(model_->links().size(), Pose::Identity());
  joint_values_.assign(model_->joints().size(), 0.0);
  fk_ = std::make_shared<const detail::FkProgram>(*model_);
  angles_.assign(3 * detail::turningJoints(*fk_), 0.0);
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
    // Out of limits is worth a warning, except where the robot description's own default
    // state puts the joint there on purpose (the Panda's fingers at 0.065, as the original).
    const bool description_default = x == model_->defaultPositions()[static_cast<std::size_t>(v)];
    if (!j.wraps() && !description_default && (x < j.lower - 1e-9 || x > j.upper + 1e-9))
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

#ifdef __SSE2__
// sinCos of two angles at once, with SSE2 (part of every x86-64): the same operations in the
// same order as sinCos, so the same bits.
inline void sinCos2(const double* x, double* s, double* c) {
  const __m128d vx = _mm_loadu_pd(x);
  const __m128d sign = _mm_set1_pd(-0.0);
  const __m128d half = _mm_or_pd(_mm_and_pd(vx, sign), _mm_set1_pd(0.5));  // copysign(0.5, x)
  const __m128i n = _mm_cvttpd_epi32(_mm_add_pd(_mm_mul_pd(vx, _mm_set1_pd(6.36619772367581382433e-01)), half));
  const __m128d k = _mm_cvtepi32_pd(n);
  const __m128d r = _mm_sub_pd(_mm_sub_pd(vx, _mm_mul_pd(k, _mm_set1_pd(1.57079632673412561417e+00))),
                               _mm_mul_pd(k, _mm_set1_pd(6.07710050650619224932e-11)));
  const __m128d z = _mm_mul_pd(r, r);
  auto mul = [](__m128d a, __m128d b) { return _mm_mul_pd(a, b); };
  auto add = [](__m128d a, double b) { return _mm_add_pd(a, _mm_set1_pd(b)); };
  auto cst = [](double v) { return _mm_set1_pd(v); };
  // sr = r + r * z * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))))
  __m128d ps = add(mul(z, cst(1.58969099521155010221e-10)), -2.50507602534068634195e-08);
  ps = add(mul(z, ps), 2.75573137070700676789e-06);
  ps = add(mul(z, ps), -1.98412698298579493134e-04);
  ps = add(mul(z, ps), 8.33333333332248946124e-03);
  ps = add(mul(z, ps), -1.66666666666666324348e-01);
  const __m128d sr = _mm_add_pd(r, mul(mul(r, z), ps));
  // cr = w + (((1 - w) - hz) + z * z * (C1 + z * (C2 + z * (C3 + z * (C4 + z * (C5 + z * C6))))))
  const __m128d hz = mul(cst(0.5), z), w = _mm_sub_pd(cst(1.0), hz);
  __m128d pc = add(mul(z, cst(-1.13596475577881948265e-11)), 2.08757232129817482790e-09);
  pc = add(mul(z, pc), -2.75573143513906633035e-07);
  pc = add(mul(z, pc), 2.48015872894767294178e-05);
  pc = add(mul(z, pc), -1.38888888888741095749e-03);
  pc = add(mul(z, pc), 4.16666666666666019037e-02);
  const __m128d cr =
      _mm_add_pd(w, _mm_add_pd(_mm_sub_pd(_mm_sub_pd(cst(1.0), w), hz), mul(mul(z, z), pc)));
  // Quadrant n mod 4, per 64-bit lane.
  const __m128i n64 = _mm_shuffle_epi32(n, _MM_SHUFFLE(1, 1, 0, 0));
  const __m128i one = _mm_set1_epi64x(1), two = _mm_set1_epi64x(2);
  const __m128d odd = _mm_castsi128_pd(_mm_cmpeq_epi32(_mm_and_si128(n64, _mm_set1_epi32(1)), _mm_set1_epi32(1)));
  const __m128d sin_sign = _mm_castsi128_pd(_mm_slli_epi64(_mm_and_si128(n64, two), 62));
  const __m128d cos_sign = _mm_castsi128_pd(_mm_slli_epi64(_mm_and_si128(_mm_add_epi64(n64, one), two), 62));
  const __m128d vs = _mm_or_pd(_mm_and_pd(odd, cr), _mm_andnot_pd(odd, sr));
  const __m128d vc = _mm_or_pd(_mm_and_pd(odd, sr), _mm_andnot_pd(odd, cr));
  _mm_storeu_pd(s, _mm_xor_pd(vs, sin_sign));
  _mm_storeu_pd(c, _mm_xor_pd(vc, cos_sign));
}
#endif

}  // namespace

std::size_t detail::turningJoints(const FkProgram& program) { return program.revolute.size(); }

void forwardKinematics(const RobotModel& model, KinematicState& state) {
  if (!state.fk_ || &model != state.model_.get()) {
    genericForwardKinematics(model, state.root_pose_, state.positions_, state.link_poses_, state.joint_values_);
    return;
  }
  using Program = detail::FkProgram;
  const Program& program = *state.fk_;
  const std::size_t n = program.steps.size();
  const Program::Step* steps = program.steps.data();
  const Program::Value* values = program.values.data();
  double* positions = state.positions_.data();
  double* joint_values = state.joint_values_.data();
  Pose* poses = state.link_poses_.data();
  // First the joint values and every revolute joint's sine and cosine: independent of each
  // other, unlike the chain of poses below, so they overlap in the pipeline.
  for (std::size_t i = 0; i < n; ++i) {
    const Program::Value& v = values[i];
    double q = 0.0;
    if (v.source >= 0) {
      q = v.multiplier * positions[v.source] + v.offset;
      positions[v.variable] = q;
    } else if (v.variable >= 0) {
      q = positions[v.variable];
    }
    joint_values[i] = q;
  }
  bool far = false;
  const std::size_t turning = program.revolute.size();
  double* angle = state.angles_.data();  // per joint in program.revolute
  double* sines = angle + turning;
  double* cosines = sines + turning;
  for (std::size_t r = 0; r < turning; ++r) {
    const double x = program.sign[r] * joint_values[program.revolute[r]];
    far |= !(std::abs(x) < 1e5);
    angle[r] = std::abs(x) < 1e5 ? x : 0.0;
  }
  std::size_t r = 0;
#ifdef __SSE2__
  for (; r + 2 <= turning; r += 2) sinCos2(angle + r, sines + r, cosines + r);
#endif
  for (; r < turning; ++r) sinCos(angle[r], sines[r], cosines[r]);
  if (far)  // angles the reduction above does not cover
    for (r = 0; r < turning; ++r) {
      const double x = program.sign[r] * joint_values[program.revolute[r]];
      if (!(std::abs(x) < 1e5)) {
        sines[r] = std::sin(x);
        cosines[r] = std::cos(x);
      }
    }
  poses[0] = state.root_pose_;
  for (std::size_t i = 0; i < n; ++i) {
    const Program::Step& st = steps[i];
    // Plain scalars on the poses' column-major 4x4 storage: Eigen's block expressions cost
    // more here.
    const double* P = poses[st.parent].matrix().data();
    double* C = poses[st.child].matrix().data();
    switch (st.kind) {
      case Program::kFrameAxis: {
        // The parent's rotation times the origin's, then the rotation about frame axis a: that
        // column stays, the two others mix.
        const double s = sines[st.turn], c = cosines[st.turn];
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
        break;
      }
      case Program::kOffAxis: {  // rare: an axis off the frame axes
        const JointModel& j = model.joint(static_cast<int>(i));
        poses[st.child].linear().noalias() = poses[st.parent].linear() * (j.origin.linear() *
                                              Eigen::AngleAxisd(joint_values[i], j.axis).toRotationMatrix());
        break;
      }
      default:
        for (int k = 0; k < 3; ++k) Program::column(st, k, P, C + 4 * k);
    }
    double t[3] = {P[12], P[13], P[14]};
    for (int e = 0; e < st.tcount; ++e) {
      const double* p = P + 4 * st.trow[e];
      const double v = st.tvalue[e];
      t[0] += v * p[0];
      t[1] += v * p[1];
      t[2] += v * p[2];
    }
    if (st.kind == Program::kPrismatic) {
      const double q = joint_values[i];
      for (int r = 0; r < 3; ++r) t[r] += q * (P[r] * st.slide[0] + P[4 + r] * st.slide[1] + P[8 + r] * st.slide[2]);
    }
    C[12] = t[0];
    C[13] = t[1];
    C[14] = t[2];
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
