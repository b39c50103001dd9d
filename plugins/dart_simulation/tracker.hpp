#pragma once
// The scenario's motion as desired accelerations: a weighted least-squares
// whole-body tracker (CoM, link points, an upright link, the posture) under
// the contacts' equality constraint J_c q̈ = −J̇_c q̇ − kd J_c q̇, so that
// every contact frame keeps still while the rest moves.
#include <dart/dynamics/Skeleton.hpp>

#include <vector>

#include "forcedist/simulation/scenario.hpp"

namespace forcedist::simulation {

class Tracker {
 public:
  /// `contacts`: each stack contact's link and offset on `skeleton`. The
  /// references (initial CoM, points, posture, upright orientation) are taken
  /// from the skeleton's state now.
  Tracker(const Scenario& scenario, dart::dynamics::SkeletonPtr skeleton,
          std::vector<std::pair<int, Pose>> contacts);

  /// Desired generalized accelerations (DART's convention) at time t.
  const VectorXd& accelerations(double t);
  /// The CoM reference at time t (world, m).
  Vector3d comReference(double t) const;

 private:
  void addTask(const MatrixXd& A, const VectorXd& b, double weight);
  Vector3d pointReference(const PointTarget& target, double t) const;

  const Scenario& scenario_;
  dart::dynamics::SkeletonPtr skeleton_;
  std::vector<std::pair<int, Pose>> contacts_;
  Vector3d com0_;
  std::vector<Vector3d> point0_;
  Matrix3d upright0_ = Matrix3d::Identity();
  VectorXd posture_;
  MatrixXd normal_;  ///< Σ w AᵀA
  VectorXd rhs_;     ///< Σ w Aᵀb
  VectorXd qdd_;
};

}  // namespace forcedist::simulation
