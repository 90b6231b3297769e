#include <mbm/math.h>

#include <algorithm>
#include <cmath>

namespace mbm {

Quat quatFromXYZW(double x, double y, double z, double w) {
  Quat q(w, x, y, z);
  const double n = q.norm();
  if (n < 1e-12) return Quat::Identity();
  q.coeffs() /= n;
  return q;
}

std::array<double, 4> toXYZW(const Quat& q) { return {q.x(), q.y(), q.z(), q.w()}; }

Mat3 rotationFromRPY(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll, Vec3::UnitX()))
      .toRotationMatrix();
}

Vec3 rpyFromRotation(const Mat3& R) {
  // R = Rz(yaw) Ry(pitch) Rx(roll)
  const double pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
  double roll, yaw;
  if (std::abs(R(2, 0)) < 1.0 - 1e-12) {
    roll = std::atan2(R(2, 1), R(2, 2));
    yaw = std::atan2(R(1, 0), R(0, 0));
  } else {  // gimbal lock: put everything in yaw
    roll = 0.0;
    yaw = std::atan2(-R(0, 1), R(1, 1));
  }
  return {roll, pitch, yaw};
}

Pose makePose(const Vec3& translation, const Quat& rotation) {
  Pose p = Pose::Identity();
  p.linear() = rotation.normalized().toRotationMatrix();
  p.translation() = translation;
  return p;
}

}  // namespace mbm
