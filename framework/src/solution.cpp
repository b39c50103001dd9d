#include "forcedist/solution.hpp"

#include <cmath>
#include <limits>

namespace forcedist {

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

Solution makeSolution(const Program& program) {
  Solution s;
  s.x = VectorXd::Zero(program.numVariables());
  s.equality_dual = VectorXd::Zero(static_cast<Eigen::Index>(program.equalities().size()));
  s.inequality_dual = VectorXd::Zero(static_cast<Eigen::Index>(program.inequalities().size()));
  s.cone_dual = VectorXd::Zero(3 * program.numForces());
  for (const ContactModel& contact : program.contacts()) {
    ContactResult r;
    r.point_forces.assign(contact.numForces(), Vector3d::Zero());
    s.contacts.push_back(r);
  }
  return s;
}

void computeContactResults(const Program& program, Solution& s) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double load_floor = 1e-6 * std::max(1.0, program.wrench().force.norm());
  for (size_t c = 0; c < program.contacts().size(); ++c) {
    const ContactModel& contact = program.contacts()[c];
    ContactResult& r = s.contacts[c];
    r.force.setZero();
    r.moment.setZero();
    Vector2d weighted = Vector2d::Zero();
    const int offset = program.contactOffset(static_cast<int>(c));
    for (int j = 0; j < contact.numForces(); ++j) {
      const Vector3d f = s.x.segment<3>(offset + 3 * j);
      const Vector3d& p = contact.forcePoints()[j];
      r.point_forces[j] = f;
      r.force += f;
      r.moment += p.cross(f);
      weighted += f.z() * p.head<2>();
    }
    r.normal_force = r.force.z();
    if (contact.polygon() && r.normal_force > load_floor) {
      r.cop = weighted / r.normal_force;
      r.cop_margin = contact.polygon()->signedDistance(r.cop);
    } else {
      r.cop.setConstant(nan);
      r.cop_margin = nan;
    }
  }
  const Vector6d& w = program.wrenchTarget();
  const double residual = (program.wrenchMap() * s.x - w).cwiseAbs().maxCoeff();
  s.wrench_residual = residual / std::max(1.0, w.cwiseAbs().maxCoeff());
}

}  // namespace forcedist
