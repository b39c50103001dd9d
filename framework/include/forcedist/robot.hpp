#pragma once
// A floating-base robot as plain Eigen snapshots of one state: poses, Jacobians,
// inverse dynamics. A robot plugin (plugins/dart_robot) implements it; nothing
// else in forcedist sees the dynamics engine.
//
// Generalized coordinates: n = 6 + numJoints(). Columns 0–5 of a Jacobian and
// entries 0–5 of τ̃ belong to the floating base, in the engine's own convention
// (they only ever meet each other: Jᵀ f lands in τ̃'s space whatever it is);
// columns 6… are the actuated joints in jointNames() order.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "forcedist/pose.hpp"
#include "forcedist/wrench.hpp"

namespace forcedist {

/// A robot's state in user terms (what a series row or a request carries).
struct RobotState {
  Pose base;                                           ///< root link frame in world
  Vector3d base_linear_velocity = Vector3d::Zero();    ///< of the root origin, world frame, m/s
  Vector3d base_angular_velocity = Vector3d::Zero();   ///< world frame, rad/s
  VectorXd joint_positions, joint_velocities;          ///< rad (or m), jointNames() order
};

/// Desired accelerations: the time derivatives of RobotState's velocities.
struct RobotAcceleration {
  Vector3d base_linear = Vector3d::Zero();   ///< m/s², world frame, of the root origin
  Vector3d base_angular = Vector3d::Zero();  ///< rad/s², world frame
  VectorXd joints;                           ///< jointNames() order
};

class Robot {
 public:
  virtual ~Robot() = default;

  // --- structure (fixed after loading) ---
  /// 6 (floating base) + numJoints().
  int numDofs() const { return 6 + numJoints(); }
  int numJoints() const { return static_cast<int>(jointNames().size()); }
  /// Actuated (single-DoF) joints, in generalized-coordinate order.
  virtual const std::vector<std::string>& jointNames() const = 0;
  virtual const std::vector<std::string>& linkNames() const = 0;
  /// Index into linkNames(), or -1. Link 0 is the floating root.
  int findLink(const std::string& name) const;
  /// Index into jointNames(), or -1.
  int findJoint(const std::string& name) const;
  /// Per joint: |τ| limit from the model (N·m or N; +inf when the model gives none).
  virtual const VectorXd& effortLimits() const = 0;
  virtual double totalMass() const = 0;
  /// The link a joint moves (its child), as an index into linkNames().
  virtual int jointChildLink(int joint) const = 0;
  /// The joint's frame in its child link's frame (fixed by the model).
  virtual Pose jointFrameInChild(int joint) const = 0;

  // --- one state (real-time: no allocation, no throw after loading) ---
  /// Returns false (and keeps the previous state) on a non-finite or wrongly
  /// sized state.
  virtual bool setState(const RobotState& state) noexcept = 0;
  /// The current state's generalized velocity (numDofs()), in the convention of
  /// pointJacobian's columns: J v is the frame's velocity.
  virtual void generalizedVelocity(VectorXd& velocity) const noexcept = 0;
  /// The link's frame in world.
  virtual Pose linkPose(int link) const noexcept = 0;
  /// 6 × numDofs() Jacobian of the frame at `point` (link frame, m) fixed to
  /// `link`: rows 0–2 the point's linear velocity, rows 3–5 the link's angular
  /// velocity, both in world coordinates.
  virtual void pointJacobian(int link, const Vector3d& point, Matrix6Xd& jacobian) const noexcept = 0;
  /// τ̃ = H q̈ + C q̇ + G (paper §2) for the desired accelerations (numDofs()).
  /// Returns false on a non-finite or wrongly sized input.
  virtual bool inverseDynamics(const RobotAcceleration& acceleration, VectorXd& tau) noexcept = 0;
  /// The net contact wrench that balances τ̃'s floating-base part: force and
  /// moment about `reference_point`, world frame.
  virtual Wrench contactWrenchOf(const VectorXd& tau, const Vector3d& reference_point) const noexcept = 0;
  virtual Vector3d centerOfMass() const noexcept = 0;
  /// H (numDofs()²), C q̇ + G and G for the current state.
  virtual void massMatrix(MatrixXd& mass) const noexcept = 0;
  virtual void biasForces(VectorXd& bias) const noexcept = 0;
  virtual void gravityForces(VectorXd& gravity) const noexcept = 0;
};

/// What `robot:` in a stack resolves to, handed to the robot plugin.
struct RobotSpec {
  std::string urdf;                             ///< absolute path
  std::map<std::string, std::string> packages;  ///< package:// name → absolute folder
  Vector3d gravity = Vector3d(0, 0, -9.81);     ///< m/s², world frame
  /// Mass (kg) of a URDF link that has no <inertial> (its inertia is that of a
  /// small sphere of this mass): near zero, so a model's bare frames weigh nothing.
  double default_link_mass = 1e-3;
};

}  // namespace forcedist
