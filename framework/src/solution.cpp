#include "forcedist/solution.hpp"

#include <cmath>
#include <limits>

namespace forcedist {

namespace {
/// A contact carrying less than this share of the instance's force scale has
/// no centre of pressure (its CoP would be rounding divided by rounding).
constexpr double kUnloadedShare = 1e-6;
}  // namespace

const char* toString(Status status) {
  switch (status) {
    case Status::optimal: return "optimal";
    case Status::suboptimal: return "suboptimal";
    case Status::infeasible: return "infeasible";
    case Status::max_iterations: return "max_iterations";
    case Status::invalid_input: return "invalid_input";
    case Status::numerical_error: return "numerical_error";
    case Status::not_applicable: return "not_applicable";
  }
  return "unknown";
}

const char* toString(ContactPhase phase) {
  switch (phase) {
    case ContactPhase::off: return "off";
    case ContactPhase::ramping: return "ramping";
    case ContactPhase::on: return "on";
    case ContactPhase::managed: return "managed";
  }
  return "unknown";
}

Solution makeSolution(const Program& program) {
  Solution s;
  s.x = VectorXd::Zero(program.numVariables());
  s.equality_dual = VectorXd::Zero(static_cast<Eigen::Index>(program.equalities().size()));
  s.inequality_dual = VectorXd::Zero(static_cast<Eigen::Index>(program.inequalities().size()));
  s.cone_dual = VectorXd::Zero(3 * program.numForces());
  if (program.robot()) s.joint_torques = VectorXd::Zero(program.robot()->numJoints());
  for (const ContactModel& contact : program.contacts()) {
    ContactResult r;
    r.point_forces.assign(contact.numForces(), Vector3d::Zero());
    s.contacts.push_back(r);
  }
  s.fallback.contacts = s.contacts;
  s.fallback.joint_torques = s.joint_torques;
  return s;
}

Vector6d unmetWrench(const Program& program, const VectorXd& x) {
  // What the contacts alone leave unmet (a wrench slack is not a contact),
  // its moment moved to the user's reference point.
  Vector6d unmet = program.wrenchTarget() - program.wrenchOf(x);
  for (size_t k = 0; k < program.wrenchSlack().size(); ++k)
    unmet[static_cast<Eigen::Index>(k % 6)] += x[program.wrenchSlack()[k]];
  const Vector3d lever = program.momentPoint() - program.wrench().reference_point;
  unmet.tail<3>() += lever.cross(Vector3d(unmet.head<3>()));
  return unmet;
}

void computeContactResults(const Program& program, Solution& s) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double load_floor = kUnloadedShare * program.forceScale();
  for (size_t c = 0; c < program.contacts().size(); ++c) {
    const ContactModel& contact = program.contacts()[c];
    ContactResult& r = s.contacts[c];
    const int offset = program.contactOffset(static_cast<int>(c));
    const auto v = s.x.segment(offset, contact.numVariables());
    for (int j = 0; j < contact.numForces(); ++j) r.point_forces[j] = v.segment<3>(3 * j);
    contact.localWrench(v, r.force, r.moment);
    r.normal_force = r.force.z();
    if (contact.polygon() && r.normal_force > load_floor) {
      // The point of the sole plane about which the moment is normal (= Σ fz p_j / Σ fz).
      r.cop = Vector2d(-r.moment.y(), r.moment.x()) / r.normal_force;
      r.cop_margin = contact.polygon()->signedDistance(r.cop);
    } else {
      r.cop.setConstant(nan);
      r.cop_margin = nan;
    }
  }
  const Vector6d& w = program.wrenchTarget();
  const Vector6d total = program.wrenchOf(s.x);
  const double force_scale = program.forceScale();
  s.wrench_residual = std::max((total - w).head<3>().cwiseAbs().maxCoeff() / force_scale,
                               (total - w).tail<3>().cwiseAbs().maxCoeff() / (force_scale * program.lever()));
  s.unmet_wrench = unmetWrench(program, s.x);
}

}  // namespace forcedist
