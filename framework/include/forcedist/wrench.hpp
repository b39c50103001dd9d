#pragma once
#include "forcedist/types.hpp"

namespace forcedist {

/// A desired net contact wrench: world frame, moment about `reference_point`.
struct Wrench {
  Vector3d force = Vector3d::Zero();            ///< N, world frame
  Vector3d moment = Vector3d::Zero();           ///< N·m, world frame, about reference_point
  Vector3d reference_point = Vector3d::Zero();  ///< m, world frame

  bool isFinite() const {
    return force.allFinite() && moment.allFinite() && reference_point.allFinite();
  }
  /// The same wrench with its moment taken about `point` instead.
  Vector3d momentAbout(const Vector3d& point) const {
    return moment + (reference_point - point).cross(force);
  }
};

}  // namespace forcedist
