#include "forcedist/pose.hpp"

#include <cmath>

namespace forcedist {

Matrix3d rotationFromRpy(const Vector3d& rpy) {
  return (Eigen::AngleAxisd(rpy.z(), Vector3d::UnitZ()) *
          Eigen::AngleAxisd(rpy.y(), Vector3d::UnitY()) *
          Eigen::AngleAxisd(rpy.x(), Vector3d::UnitX()))
      .toRotationMatrix();
}

Pose Pose::fromRpy(const Vector3d& position, const Vector3d& rpy) {
  return Pose{rotationFromRpy(rpy), position};
}

bool Pose::isRotationValid(double tolerance) const {
  if (!rotation.allFinite()) return false;
  const double orthogonality = (rotation.transpose() * rotation - Matrix3d::Identity()).cwiseAbs().maxCoeff();
  return orthogonality <= tolerance && std::abs(rotation.determinant() - 1.0) <= tolerance;
}

bool rotationFromQuaternion(double w, double x, double y, double z, double tolerance, Matrix3d& rotation) {
  const Eigen::Quaterniond q(w, x, y, z);
  if (!q.coeffs().allFinite() || std::abs(q.norm() - 1) > tolerance) return false;
  rotation = q.normalized().toRotationMatrix();
  return true;
}

}  // namespace forcedist
