#include "message_conversion.hpp"

#include "forcedist/certificates.hpp"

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
  for (auto* contacts : {&m.contacts(), &m.fallback_contacts()}) {
    contacts->resize(program.contacts().size());
    for (size_t c = 0; c < program.contacts().size(); ++c) {
      (*contacts)[c].name(program.contacts()[c].name());
      (*contacts)[c].vertex_forces().resize(3 * static_cast<size_t>(program.contacts()[c].numForces()));
    }
  }
  const size_t joints = program.robot() ? static_cast<size_t>(program.robot()->numJoints()) : 0;
  m.joint_torques().resize(joints);
  m.fallback_joint_torques().resize(joints);
  m.status().reserve(32);
  m.reason().reserve(256);
  m.fallback_policy().reserve(32);
}

namespace {

void contactsToMessage(const std::vector<ContactResult>& contacts, std::vector<forcedist::msg::ContactSolution>& out) {
  for (size_t c = 0; c < contacts.size(); ++c) {
    const ContactResult& r = contacts[c];
    forcedist::msg::ContactSolution& o = out[c];
    for (int k = 0; k < 3; ++k) {
      o.force()[static_cast<size_t>(k)] = r.force[k];
      o.moment()[static_cast<size_t>(k)] = r.moment[k];
    }
    o.cop()[0] = r.cop.x();
    o.cop()[1] = r.cop.y();
    o.cop_margin(r.cop_margin);
    o.phase(static_cast<std::uint8_t>(r.phase));
    o.normal_force_limit(r.normal_force_limit);
    for (size_t j = 0; j < r.point_forces.size(); ++j)
      for (int k = 0; k < 3; ++k) o.vertex_forces()[3 * j + static_cast<size_t>(k)] = r.point_forces[j][k];
  }
}

}  // namespace

void toMessage(const Program& program, const Solution& s, forcedist::msg::Solution& m) {
  m.status().assign(toString(s.status));  // into the reserved capacity: no temporary string
  m.reason().assign(s.reason ? s.reason : "");
  m.objective(s.objective);
  m.iterations(s.iterations);
  m.solve_us(s.solve_us);
  m.wrench_residual(s.wrench_residual);
  contactsToMessage(s.contacts, m.contacts());
  for (Eigen::Index j = 0; j < s.joint_torques.size(); ++j) m.joint_torques()[static_cast<size_t>(j)] = s.joint_torques[j];
  m.has_certificate(s.has_certificate);
  // About the request's reference point (certificates.hpp).
  const Vector6d certificate = s.has_certificate
                                   ? certificateAbout(program, s.certificate, program.wrench().reference_point)
                                   : Vector6d::Zero();
  for (size_t k = 0; k < 6; ++k) {
    m.certificate()[k] = certificate[static_cast<Eigen::Index>(k)];
    m.unmet_wrench()[k] = s.unmet_wrench[static_cast<Eigen::Index>(k)];
    m.fallback_unmet_wrench()[k] = s.fallback.unmet_wrench[static_cast<Eigen::Index>(k)];
  }
  m.fallback_policy().assign(s.fallback.policy);
  if (*s.fallback.policy) {
    contactsToMessage(s.fallback.contacts, m.fallback_contacts());
    for (Eigen::Index j = 0; j < s.fallback.joint_torques.size(); ++j)
      m.fallback_joint_torques()[static_cast<size_t>(j)] = s.fallback.joint_torques[j];
  }
}

RequestApplier::RequestApplier(Stack& stack) : stack_(stack) {
  const int nj = stack.robot ? stack.robot->numJoints() : 0;
  state_.joint_positions = VectorXd::Zero(nj);
  state_.joint_velocities = VectorXd::Zero(nj);
  acceleration_.joints = VectorXd::Zero(nj);
}

namespace {

Pose poseOf(const forcedist::msg::ContactState& c) {
  Pose pose;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) pose.rotation(i, j) = c.rotation()[static_cast<size_t>(3 * i + j)];
  pose.position = vec3(c.position());
  return pose;
}

int indexOf(const Program& program, const std::string& name) {
  for (size_t k = 0; k < program.contacts().size(); ++k)
    if (program.contacts()[k].name() == name) return static_cast<int>(k);
  return -1;
}

}  // namespace

bool RequestApplier::apply(const forcedist::msg::Request& r, std::string& reason) {
  // Everything is checked before anything is applied: a refused request changes nothing.
  if (!checkContacts(r, reason)) return false;
  if (stack_.binding ? !applyRobotState(r, reason) : !applyWrench(r, reason)) return false;
  applyContacts(r);
  return true;
}

bool RequestApplier::checkContacts(const forcedist::msg::Request& r, std::string& reason) const {
  for (const forcedist::msg::ContactState& c : r.contacts()) {
    const int index = indexOf(*stack_.program, c.name());
    if (index < 0) {
      reason = "unknown contact '" + c.name() + "'";
      return false;
    }
    if (!c.active() && !(stack_.switching && stack_.switching->isSwitchable(index))) {
      reason = "contact '" + c.name() + "': active = false needs a switchable contact (switchable: true or a ramp_time in the stack)";
      return false;
    }
    if (stack_.switching && stack_.switching->isManaged(index) && !finite(c.imposed_force())) {
      reason = "contact '" + c.name() + "': an imposed force with NaN or Inf";
      return false;
    }
    // A broken contact's pose is not read; with a robot the links give every pose.
    if (!c.active() || stack_.binding) continue;
    const Pose pose = poseOf(c);
    if (!pose.isFinite() || !pose.isRotationValid(kUnitTolerance)) {
      reason = "contact '" + c.name() + "': a pose with NaN or Inf, or a rotation that is not orthonormal";
      return false;
    }
  }
  return true;
}

// Once the rest of the request is in: phases, imposed forces, poses.
void RequestApplier::applyContacts(const forcedist::msg::Request& r) {
  Program& program = *stack_.program;
  for (const forcedist::msg::ContactState& c : r.contacts()) {
    const int index = indexOf(program, c.name());
    if (stack_.switching) {
      stack_.switching->setActive(index, c.active());
      stack_.switching->setImposedForce(index, vec3(c.imposed_force()));  // managed contacts only
    }
    if (c.active() && !stack_.binding) program.setPose(index, poseOf(c));
  }
}

bool RequestApplier::applyRobotState(const forcedist::msg::Request& r, std::string& reason) {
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
  if (!stack_.binding->apply(state_, acceleration_, vec3(r.reference_point()), *stack_.program)) {
    reason = "the robot state or accelerations hold NaN or Inf";
    return false;
  }
  return true;
}

bool RequestApplier::applyWrench(const forcedist::msg::Request& r, std::string& reason) {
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
  stack_.program->setWrench(w);
  return true;
}

}  // namespace forcedist::transports
