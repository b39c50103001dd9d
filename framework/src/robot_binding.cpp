#include "forcedist/robot_binding.hpp"

#include <limits>
#include <stdexcept>

#include "forcedist/solution.hpp"

namespace forcedist {

RobotBinding::RobotBinding(std::shared_ptr<Robot> robot, std::vector<ContactAttachment> attachments)
    : robot_(std::move(robot)), attachments_(std::move(attachments)) {
  if (!robot_) throw std::invalid_argument("a robot binding needs a robot");
  for (const ContactAttachment& a : attachments_)
    if (a.link < 0 || a.link >= static_cast<int>(robot_->linkNames().size()))
      throw std::invalid_argument("contact attached to link index " + std::to_string(a.link) +
                                  ", which the robot does not have");
}

bool RobotBinding::apply(const RobotState& state, const RobotAcceleration& acceleration,
                         const Vector3d& reference_point, Program& program) noexcept {
  RobotInstance& instance = program.robotInstance();
  const bool ok = static_cast<int>(attachments_.size()) == static_cast<int>(program.contacts().size()) &&
                  instance.tau.size() == robot_->numDofs() && robot_->setState(state) &&
                  robot_->inverseDynamics(acceleration, instance.tau);
  if (!ok) {
    Wrench bad;
    bad.force.setConstant(std::numeric_limits<double>::quiet_NaN());
    program.setWrench(bad);
    return false;
  }
  for (size_t c = 0; c < attachments_.size(); ++c) {
    const ContactAttachment& a = attachments_[c];
    const Pose pose = robot_->linkPose(a.link) * a.offset;
    program.setPose(static_cast<int>(c), pose);
    robot_->pointJacobian(a.link, a.offset.position, instance.contact_jacobians[c]);
  }
  program.setWrench(robot_->contactWrenchOf(instance.tau, reference_point));
  program.instanceChanged();
  return true;
}

void computeJointTorques(const Program& program, Solution& solution) noexcept {
  const Robot* robot = program.robot();
  if (!robot || solution.joint_torques.size() != robot->numJoints()) return;
  if (!isFeasible(solution.status)) {
    solution.joint_torques.setConstant(std::numeric_limits<double>::quiet_NaN());
    return;
  }
  const RobotInstance& instance = program.robotInstance();
  solution.joint_torques = instance.tau.tail(robot->numJoints());
  for (size_t c = 0; c < program.contacts().size(); ++c) {
    const Matrix3d& R = program.pose(static_cast<int>(c)).rotation;
    Vector6d wrench;  // world frame, at the contact origin: force, then moment
    wrench.head<3>() = R * solution.contacts[c].force;
    wrench.tail<3>() = R * solution.contacts[c].moment;
    solution.joint_torques.noalias() -= instance.contact_jacobians[c].rightCols(robot->numJoints()).transpose() * wrench;
  }
}

}  // namespace forcedist
