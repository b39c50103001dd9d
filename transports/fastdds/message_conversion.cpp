#include "message_conversion.hpp"

#include <cmath>

namespace forcedist::transports {
namespace {

/// How far from 1 a request's quaternion norm may be, and from orthonormal its rotations.
constexpr double kUnitTolerance = 1e-6;

template <class Array>
bool finite(const Array& a) {
  for (double v : a)
    if (!std::isfinite(v)) return false;
  return true;
}

template <class Array>
Vector3d vec3(const Array& a) {
  return Vector3d(a[0], a[1], a[2]);
}

}  // namespace

void prepareSolutionMessage(const Program& program, forcedist::msg::Solution& m) {
  m.contacts().resize(program.contacts().size());
  for (size_t c = 0; c < program.contacts().size(); ++c) {
    m.contacts()[c].name(program.contacts()[c].name());
    m.contacts()[c].vertex_forces().resize(3 * static_cast<size_t>(program.contacts()[c].numForces()));
  }
  m.joint_torques().resize(program.robot() ? static_cast<size_t>(program.robot()->numJoints()) : 0);
  m.status().reserve(32);
  m.reason().reserve(256);
}

void toMessage(const Program& program, const Solution& s, forcedist::msg::Solution& m) {
  m.status().assign(toString(s.status));  // into the reserved capacity: no temporary string
  m.reason().assign(s.reason ? s.reason : "");
  m.objective(s.objective);
  m.iterations(s.iterations);
  m.solve_us(s.solve_us);
  m.wrench_residual(s.wrench_residual);
  for (size_t c = 0; c < program.contacts().size(); ++c) {
    const ContactResult& r = s.contacts[c];
    forcedist::msg::ContactSolution& out = m.contacts()[c];
    for (int k = 0; k < 3; ++k) {
      out.force()[static_cast<size_t>(k)] = r.force[k];
      out.moment()[static_cast<size_t>(k)] = r.moment[k];
    }
    out.cop()[0] = r.cop.x();
    out.cop()[1] = r.cop.y();
    out.cop_margin(r.cop_margin);
    for (size_t j = 0; j < r.point_forces.size(); ++j)
      for (int k = 0; k < 3; ++k) out.vertex_forces()[3 * j + static_cast<size_t>(k)] = r.point_forces[j][k];
  }
  for (Eigen::Index j = 0; j < s.joint_torques.size(); ++j) m.joint_torques()[static_cast<size_t>(j)] = s.joint_torques[j];
  m.has_certificate(s.has_certificate);
  for (int k = 0; k < 6; ++k) m.certificate()[static_cast<size_t>(k)] = s.certificate[k];
}

RequestApplier::RequestApplier(Stack& stack) : stack_(stack) {
  const int nj = stack.robot ? stack.robot->numJoints() : 0;
  state_.joint_positions = VectorXd::Zero(nj);
  state_.joint_velocities = VectorXd::Zero(nj);
  acceleration_.joints = VectorXd::Zero(nj);
}

bool RequestApplier::apply(const forcedist::msg::Request& r, std::string& reason) {
  Program& program = *stack_.program;
  if (stack_.binding && !r.contacts().empty()) {
    reason = "this stack's contacts sit on its robot's links: send the robot's state, not contact poses";
    return false;
  }
  for (const forcedist::msg::ContactState& c : r.contacts()) {
    int index = -1;
    for (size_t k = 0; k < program.contacts().size(); ++k)
      if (program.contacts()[k].name() == c.name()) index = static_cast<int>(k);
    if (index < 0) {
      reason = "unknown contact '" + c.name() + "'";
      return false;
    }
    if (!c.active()) {
      reason = "contact '" + c.name() + "': active = false (making and breaking contacts) is not supported by this node";
      return false;
    }
    Pose pose;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) pose.rotation(i, j) = c.rotation()[static_cast<size_t>(3 * i + j)];
    pose.position = vec3(c.position());
    if (!pose.isFinite() || !pose.isRotationValid(kUnitTolerance)) {
      reason = "contact '" + c.name() + "': a pose with NaN or Inf, or a rotation that is not orthonormal";
      return false;
    }
    program.setPose(index, pose);
  }
  if (stack_.binding) {
    if (!r.has_robot_state()) {
      reason = "this stack has a robot: send its state and accelerations (has_robot_state)";
      return false;
    }
    const size_t nj = static_cast<size_t>(stack_.robot->numJoints());
    if (r.joint_positions().size() != nj || r.joint_velocities().size() != nj || r.joint_accelerations().size() != nj) {
      reason = "joint_positions, joint_velocities and joint_accelerations need one entry per joint of the robot";
      return false;
    }
    const auto& q = r.base_orientation();
    if (!rotationFromQuaternion(q[0], q[1], q[2], q[3], kUnitTolerance, state_.base.rotation)) {
      reason = "base_orientation is not a unit quaternion";
      return false;
    }
    state_.base.position = vec3(r.base_position());
    state_.base_linear_velocity = vec3(r.base_linear_velocity());
    state_.base_angular_velocity = vec3(r.base_angular_velocity());
    acceleration_.base_linear = vec3(r.base_linear_acceleration());
    acceleration_.base_angular = vec3(r.base_angular_acceleration());
    for (size_t j = 0; j < nj; ++j) {
      state_.joint_positions[static_cast<Eigen::Index>(j)] = r.joint_positions()[j];
      state_.joint_velocities[static_cast<Eigen::Index>(j)] = r.joint_velocities()[j];
      acceleration_.joints[static_cast<Eigen::Index>(j)] = r.joint_accelerations()[j];
    }
    if (!stack_.binding->apply(state_, acceleration_, vec3(r.reference_point()), program)) {
      reason = "the robot state or accelerations hold NaN or Inf";
      return false;
    }
    return true;
  }
  if (r.has_robot_state()) {
    reason = "this stack has no robot: send the desired wrench, not a robot state";
    return false;
  }
  Wrench w;
  w.force = vec3(r.force());
  w.moment = vec3(r.moment());
  w.reference_point = vec3(r.reference_point());
  if (!w.isFinite()) {
    reason = "NaN or Inf in the wrench or its reference point";
    return false;
  }
  program.setWrench(w);
  return true;
}

}  // namespace forcedist::transports
