#pragma once
#include "forcedist/types.hpp"

namespace forcedist {

/// A rigid frame in the world: x_world = rotation * x_local + position.
struct Pose {
  Matrix3d rotation = Matrix3d::Identity();
  Vector3d position = Vector3d::Zero();  ///< frame origin in world, m

  /// URDF convention: R = Rz(yaw) * Ry(pitch) * Rx(roll); rpy in rad.
  static Pose fromRpy(const Vector3d& position, const Vector3d& rpy);
  Vector3d toWorld(const Vector3d& local_point) const { return rotation * local_point + position; }
  Pose operator*(const Pose& child) const {
    return Pose{rotation * child.rotation, rotation * child.position + position};
  }
  bool isFinite() const { return rotation.allFinite() && position.allFinite(); }
  /// True when rotation is orthonormal with det +1 (to `tolerance`).
  bool isRotationValid(double tolerance = 1e-9) const;
};

Matrix3d rotationFromRpy(const Vector3d& rpy);
/// The rotation of the quaternion (w, x, y, z), normalised; false (and
/// `rotation` untouched) when it is not finite or its norm is more than
/// `tolerance` from 1.
bool rotationFromQuaternion(double w, double x, double y, double z, double tolerance, Matrix3d& rotation);

/// skew(p) * r == p.cross(r) (paper eq. 15).
inline Matrix3d skew(const Vector3d& p) {
  Matrix3d s;
  s << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
  return s;
}

}  // namespace forcedist
