#pragma once
// A stack's contacts attached to links of its robot: one robot state and its
// desired accelerations become one instance of the program (paper §2).
#include <memory>
#include <vector>

#include "forcedist/program.hpp"
#include "forcedist/robot.hpp"
#include "forcedist/solution.hpp"

namespace forcedist {

/// Where a contact sits on the robot: contact frame = link frame · offset.
struct ContactAttachment {
  int link = -1;  ///< Robot::linkNames() index
  Pose offset;
};

class RobotBinding {
 public:
  /// One attachment per contact of the program, in contact order.
  RobotBinding(std::shared_ptr<Robot> robot, std::vector<ContactAttachment> attachments);

  /// Sets the state, moves every contact to its link, computes τ̃ = H q̈ + C q̇ + G
  /// and the contact Jacobians into program.robotInstance(), and makes the
  /// desired wrench the net contact wrench that τ̃'s floating-base part asks
  /// for, about `reference_point`. Real-time path: false on a bad state (NaN,
  /// wrong sizes, a rotation that is not orthonormal); the program is then left
  /// with a NaN wrench, so that solving it reports invalid_input.
  bool apply(const RobotState& state, const RobotAcceleration& acceleration,
             const Vector3d& reference_point, Program& program) noexcept;

  const Robot& robot() const { return *robot_; }
  const std::shared_ptr<Robot>& robotPtr() const { return robot_; }
  const std::vector<ContactAttachment>& attachments() const { return attachments_; }

 private:
  std::shared_ptr<Robot> robot_;
  std::vector<ContactAttachment> attachments_;
};

/// τ_a = S_a (τ̃ − Σ_c J_cᵀ [f_c; n_c]) with each contact's net wrench at its
/// origin (world frame) from `solution.contacts`: the joint torques that
/// realise the solved forces. Writes solution.joint_torques (NaN unless the
/// status is feasible); no-op without a robot. Real-time path.
void computeJointTorques(const Program& program, Solution& solution) noexcept;

}  // namespace forcedist
