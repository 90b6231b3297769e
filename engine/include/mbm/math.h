// Eigen aliases and pose helpers. Conventions:
//  - a Pose maps coordinates in the child frame to the parent frame (p_parent = T * p_child);
//  - quaternions at the file boundary are ordered [x, y, z, w] (ROS/MoveIt order);
//  - Euler angles at the file boundary are URDF roll-pitch-yaw (extrinsic X, then Y, then Z).
#pragma once

#include <Eigen/Geometry>
#include <array>
#include <vector>

namespace mbm {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
using Pose = Eigen::Isometry3d;
using VecX = Eigen::VectorXd;
using MatX = Eigen::MatrixXd;

/// Quaternion from [x, y, z, w], normalised. Throws nothing; a zero quaternion gives identity.
Quat quatFromXYZW(double x, double y, double z, double w);
/// [x, y, z, w] of a quaternion.
std::array<double, 4> toXYZW(const Quat& q);
/// Rotation from URDF roll, pitch, yaw (radians): R = Rz(yaw) * Ry(pitch) * Rx(roll).
Mat3 rotationFromRPY(double roll, double pitch, double yaw);
/// Roll, pitch, yaw (radians) of a rotation; inverse of rotationFromRPY.
Vec3 rpyFromRotation(const Mat3& R);
/// Pose from a translation and a quaternion.
Pose makePose(const Vec3& translation, const Quat& rotation);

}  // namespace mbm
