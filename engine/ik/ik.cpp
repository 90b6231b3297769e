#include <mbm/ik.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace mbm {

std::string to_string(IkStatus status) {
  switch (status) {
    case IkStatus::Solved: return "solved";
    case IkStatus::OnlyColliding: return "only colliding solutions";
    case IkStatus::NoSolution: return "no solution";
    case IkStatus::Approximate: return "approximate solution";
  }
  return "unknown";
}

Pose tipPose(const KinematicState& state, const IkTarget& target) {
  return state.linkPose(target.link) * target.offset;
}

namespace {

// The part of an error beyond its tolerance (0 inside), keeping the sign.
inline double beyond(double e, double tol) {
  if (tol < 0) return 0.0;  // free axis
  const double a = std::abs(e) - tol;
  return a <= 0 ? 0.0 : std::copysign(a, e);
}

// Errors of one target in the world frame (position, rotation vector) beyond `shrink` times
// the tolerance; pos_err/rot_err measure what lies beyond the full tolerance. Steps aim inside
// the tolerance (shrink < 1) so that they end within it rather than on its boundary. The
// tolerance boxes are in the target frame (position: position_axes when set): errors are
// measured there and rotated back.
void targetError(const Pose& tip, const IkTarget& t, Eigen::Ref<Eigen::Matrix<double, 6, 1>> e,
                 double& pos_err, double& rot_err, double shrink = 1.0) {
  const Mat3& R = t.pose.linear();
  const Mat3& P = t.position_axes ? *t.position_axes : R;
  const Vec3 dp_local = P.transpose() * (t.pose.translation() - tip.translation());
  Vec3 p_beyond, p_step;
  for (int k = 0; k < 3; ++k) {
    p_beyond[k] = beyond(dp_local[k], t.position_tolerance[k]);
    p_step[k] = beyond(dp_local[k], shrink * t.position_tolerance[k]);
  }
  e.head<3>() = P * p_step;
  pos_err = p_beyond.norm();
  if (t.position_only) {
    e.tail<3>().setZero();
    rot_err = 0.0;
    return;
  }
  // Rotation taking the tip to the target, as a rotation vector in the target frame.
  const Eigen::AngleAxisd err_aa(t.pose.linear() * tip.linear().transpose());
  const Vec3 w_world = err_aa.axis() * err_aa.angle();
  const Vec3 w_local = R.transpose() * w_world;
  Vec3 w_beyond, w_step;
  for (int k = 0; k < 3; ++k) {
    w_beyond[k] = beyond(w_local[k], t.orientation_tolerance[k]);
    w_step[k] = beyond(w_local[k], shrink * t.orientation_tolerance[k]);
  }
  e.tail<3>() = R * w_step;
  rot_err = w_beyond.norm();
}

// IkOptions::kdl_steps: the damping standing in for KDL's truncated SVD. (Not Eigen's
// JacobiSVD: its instantiation here was measured to interpose on libompl's own, after which
// OMPL's random projections broke: LBKPIECE1 no longer solved the built-in box and crashed.)
constexpr double kKdlDamping = 1e-5;

// A pose inside the tolerances of `t` (IkOptions::sample_targets), as an exact target: the
// position uniform in the tolerance box, the orientation turned by x-y-z Euler angles uniform
// within the orientation tolerances; free axes stay free, tolerances tight elsewhere.
IkTarget sampledTarget(const IkTarget& t, Rng& rng) {
  constexpr double kTight = 1e-5;  // KDL's epsilon in MoveIt's KDL plugin
  IkTarget s = t;
  const Mat3 P = t.position_axes ? *t.position_axes : Mat3(t.pose.linear());
  Vec3 u = Vec3::Zero();
  for (int k = 0; k < 3; ++k) {
    if (t.position_tolerance[k] < 0) continue;
    u[k] = rng.uniform(-t.position_tolerance[k], t.position_tolerance[k]);
    s.position_tolerance[k] = kTight;
  }
  s.pose.translation() = t.pose.translation() + P * u;
  if (!t.position_only) {
    double a[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      if (t.orientation_tolerance[k] < 0) continue;
      a[k] = rng.uniform(-t.orientation_tolerance[k], t.orientation_tolerance[k]);
      s.orientation_tolerance[k] = kTight;
    }
    s.pose.linear() = t.pose.linear() * (Eigen::AngleAxisd(a[0], Vec3::UnitX()) *
                                         Eigen::AngleAxisd(a[1], Vec3::UnitY()) *
                                         Eigen::AngleAxisd(a[2], Vec3::UnitZ()))
                                            .toRotationMatrix();
  }
  return s;
}

}  // namespace

bool withinTolerance(const Pose& tip, const IkTarget& target) {
  Eigen::Matrix<double, 6, 1> e;
  double p, r;
  targetError(tip, target, e, p, r);
  return p == 0.0 && r == 0.0;
}

double originalQueryDistance(const KinematicState& state, const std::vector<IkTarget>& targets) {
  if (targets.empty()) return 0.0;
  const double w = 1.0 / static_cast<double>(targets.size());
  double d = 0.0;
  for (const IkTarget& t : targets) {
    const Pose tip = tipPose(state, t);
    d += w * (tip.translation() - t.pose.translation()).norm();
    if (t.position_only) continue;
    // MoveIt's OrientationConstraint: x-y-z Euler angles of the rotation from the target, each
    // folded to its distance from 0 or pi.
    const Vec3 a = (t.pose.linear().transpose() * tip.linear()).eulerAngles(0, 1, 2);
    for (int k = 0; k < 3; ++k) {
      if (t.orientation_tolerance[k] < 0) continue;  // a free axis (mbm's): no constraint
      d += 0.5 * w * std::min(std::abs(a[k]), M_PI - std::abs(a[k]));
    }
  }
  return d;
}

IkResult solveIk(const RobotModel& model, const GroupModel& group, KinematicState& state,
                 const std::vector<IkTarget>& targets, CollisionContext* collision, Rng& rng,
                 const IkOptions& options) {
  using clock = std::chrono::steady_clock;
  const auto t0 = clock::now();
  IkResult result;
  const auto n = static_cast<Eigen::Index>(group.variables.size());
  const auto m = static_cast<Eigen::Index>(6 * targets.size());
  Eigen::Matrix<double, 6, Eigen::Dynamic> Jt(6, n);
  MatX J(m, n);
  VecX e(m), dq(n), q(n), weight = VecX::Ones(n), q_backup(n);
  MatX JJt(m, m);
  const VecX seed = state.groupPositions(group);
  result.position_error = result.orientation_error = std::numeric_limits<double>::infinity();
  bool found_colliding = false;
  VecX best_approx, attempt_best_q(n);
  double best_approx_error = std::numeric_limits<double>::infinity();
  double best_approx_p = 0.0, best_approx_r = 0.0;
  auto elapsed = [&] { return std::chrono::duration<double>(clock::now() - t0).count(); };
  std::vector<IkTarget> sampled(options.sample_targets ? targets.size() : 0);  // per attempt
  VecX end_q(n);          // continue_stalled: where the last attempt ended
  bool end_free = false;  // and whether that state is collision-free
  const std::vector<IkTarget>& aim = options.sample_targets ? sampled : targets;

  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    if (attempt > 0 && elapsed() > options.timeout) break;
    ++result.attempts;
    if (attempt == 0) {
      q = seed;
    } else if (options.continue_stalled && end_free) {
      q = end_q;
    } else {
      for (Eigen::Index i = 0; i < n; ++i) {
        const JointModel& j = model.joint(group.active_joints[static_cast<std::size_t>(i)]);
        q[i] = rng.uniform(j.lower, j.upper);
      }
    }
    bool met = false;
    weight.setOnes();
    double kdl_last = std::numeric_limits<double>::infinity(), kdl_step = 1.0;
    double attempt_best = std::numeric_limits<double>::infinity();  // closest iterate (approximations)
    // What this attempt aims at: the tolerance regions, or a pose sampled in each.
    if (options.sample_targets)
      for (std::size_t k = 0; k < targets.size(); ++k) sampled[k] = sampledTarget(targets[k], rng);
    for (int it = 0; it < options.max_iterations; ++it) {
      ++result.iterations;
      state.setGroupPositions(group, q.data());
      forwardKinematics(model, state);
      double worst_p = 0.0, worst_r = 0.0, worst_sum = 0.0;
      for (std::size_t k = 0; k < targets.size(); ++k) {
        double p, r;
        targetError(tipPose(state, aim[k]), aim[k], e.segment<6>(static_cast<Eigen::Index>(6 * k)), p, r, 0.5);
        worst_p = std::max(worst_p, p);
        worst_r = std::max(worst_r, r);
        worst_sum = std::max(worst_sum, p + r);
      }
      if (options.approximate_distance > 0 && worst_sum < attempt_best) {
        attempt_best = worst_sum;
        attempt_best_q = q;
      }
      if (worst_p + worst_r < result.position_error + result.orientation_error) {
        result.position_error = worst_p;
        result.orientation_error = worst_r;
      }
      if (worst_p == 0.0 && worst_r == 0.0 && options.sample_targets &&
          !std::all_of(targets.begin(), targets.end(),
                       [&](const IkTarget& t) { return withinTolerance(tipPose(state, t), t); })) {
        // The sampled pose is reached but lies beyond a tolerance (Euler angles against
        // rotation-vector components): an approximation of the region, judged below.
        if (options.approximate_distance > 0) {
          attempt_best = 0.0;
          attempt_best_q = q;
        }
        break;
      }
      if (worst_p == 0.0 && worst_r == 0.0) {
        if (options.original_validation && originalQueryDistance(state, targets) > options.valid_distance) {
          met = true;  // within the region but too far from its centre: the original rejects it
          break;
        }
        const bool check = options.check_collisions && collision;
        if (!check || collision->isValid(state)) {  // isValid: through the sphere layer
          result.status = IkStatus::Solved;
          result.q = q;
          result.position_error = result.orientation_error = 0.0;
          result.seconds = elapsed();
          return result;
        }
        found_colliding = true;
        met = true;
        break;  // a colliding solution: restart elsewhere
      }
      auto fillJacobian = [&] {
        for (std::size_t k = 0; k < targets.size(); ++k) {
          const Vec3 point = aim[k].offset.translation();
          jacobian(model, state, group, aim[k].link, point, Jt);
          J.block(static_cast<Eigen::Index>(6 * k), 0, 6, n) = Jt;
          if (aim[k].position_only) J.block(static_cast<Eigen::Index>(6 * k) + 3, 0, 3, n).setZero();
        }
      };
      // Damped least squares: dq = J^T (J J^T + lambda^2 I)^-1 e.
      auto dampedStep = [&](double lambda) {
        JJt.noalias() = J * J.transpose();
        JJt.diagonal().array() += lambda * lambda;
        dq.noalias() = J.transpose() * JJt.ldlt().solve(e);
      };
      if (options.kdl_steps) {
        // MoveIt's KDL plugin (CartToJnt): a full weighted pseudo-inverse step while the error
        // shrinks; when it grows, back to the last good state with a smaller step; joints a
        // step stops at a limit weigh 0.01 in the next; a stalled search is wiggled.
        double err = 0.0;  // KDL's: the larger of the position and rotation error norms
        for (std::size_t k = 0; k < targets.size(); ++k) {
          const auto ek = e.segment<6>(static_cast<Eigen::Index>(6 * k));
          err = std::max({err, ek.head<3>().norm(), ek.tail<3>().norm()});
        }
        if (err >= kdl_last) {
          const double old = kdl_step;
          kdl_step *= std::min(0.2, kdl_last / err);
          dq *= kdl_step / old;
          q = q_backup;
        } else {
          q_backup = q;
          kdl_step = 1.0;
          kdl_last = err;
          fillJacobian();
          // The weighted pseudo-inverse as a least-squares step with a vanishing damping (KDL's
          // SVD drops singular values below 1e-5 of the largest; the damping stands in for it
          // near singularities).
          J = J * weight.asDiagonal();
          dampedStep(kKdlDamping);
          dq = dq.cwiseProduct(weight);
        }
        auto clip = [&] {
          weight.setOnes();
          for (Eigen::Index i = 0; i < n; ++i) {
            const JointModel& j = model.joint(group.active_joints[static_cast<std::size_t>(i)]);
            if (j.wraps()) continue;
            const double hi = j.upper - q[i], lo = j.lower - q[i];
            if (dq[i] > hi) dq[i] = hi;
            else if (dq[i] < lo) dq[i] = lo;
            else continue;
            weight[i] = 0.01;
          }
        };
        clip();
        if (dq.lpNorm<1>() < 1e-5) {  // stuck in a singularity
          if (kdl_step < 1e-5) break;  // cannot reach the target
          kdl_last = std::numeric_limits<double>::infinity();
          for (Eigen::Index i = 0; i < n; ++i) dq[i] = rng.uniform(-1.0, 1.0) * std::min(0.1, err);
          clip();
          weight.setOnes();
        }
        q += dq;
        for (Eigen::Index i = 0; i < n; ++i)
          if (model.joint(group.active_joints[static_cast<std::size_t>(i)]).wraps()) q[i] = std::remainder(q[i], 2 * M_PI);
        continue;
      }
      fillJacobian();
      dampedStep(options.damping);
      const double biggest = dq.cwiseAbs().maxCoeff();
      if (biggest > options.max_step) dq *= options.max_step / biggest;
      if (biggest < 1e-12) break;  // stuck
      q += dq;
      for (Eigen::Index i = 0; i < n; ++i) {
        const JointModel& j = model.joint(group.active_joints[static_cast<std::size_t>(i)]);
        if (j.wraps()) {
          q[i] = std::remainder(q[i], 2 * M_PI);
        } else {
          q[i] = std::clamp(q[i], j.lower, j.upper);
        }
      }
    }
    if (options.continue_stalled) {
      end_q = q;
      state.setGroupPositions(group, q.data());
      forwardKinematics(model, state);
      end_free = !(options.check_collisions && collision) || collision->isValid(state);
    }
    // The attempt's end state, if it is the closest acceptable approximation so far.
    if (!met && options.approximate_distance > 0 &&
        (options.original_validation ? std::isfinite(attempt_best)
                                     : attempt_best <= options.approximate_distance && attempt_best < best_approx_error)) {
      state.setGroupPositions(group, attempt_best_q.data());
      forwardKinematics(model, state);
      double worst = 0.0, wp = 0.0, wr = 0.0;
      for (const IkTarget& t : targets) {
        Eigen::Matrix<double, 6, 1> unused;
        double p, r;
        targetError(tipPose(state, t), t, unused, p, r);
        worst = std::max(worst, p + r);
        wp = std::max(wp, p);
        wr = std::max(wr, r);
      }
      if (options.original_validation) worst = originalQueryDistance(state, targets);
      const bool check = options.check_collisions && collision;
      if (worst <= options.approximate_distance && worst < best_approx_error) {
        if (!check || collision->isValid(state)) {  // isValid: through the sphere layer
          best_approx = attempt_best_q;
          best_approx_error = worst;
          best_approx_p = wp;
          best_approx_r = wr;
          if (options.first_acceptable) break;
        } else {
          found_colliding = true;  // an acceptable approximation, but in collision
        }
      }
    }
  }
  if (best_approx.size() > 0) {
    state.setGroupPositions(group, best_approx.data());
    forwardKinematics(model, state);
    result.status = IkStatus::Approximate;
    result.q = best_approx;
    result.position_error = best_approx_p;
    result.orientation_error = best_approx_r;
    result.seconds = elapsed();
    return result;
  }
  // Leave the state as it came.
  state.setGroupPositions(group, seed.data());
  forwardKinematics(model, state);
  result.status = found_colliding ? IkStatus::OnlyColliding : IkStatus::NoSolution;
  result.seconds = elapsed();
  return result;
}

}  // namespace mbm
