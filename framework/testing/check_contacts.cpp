// Contacts: the program's wrench rows (linear and bilinear) against the
// contact's own localWrench, moved to the world and to the moment point by hand.
#include <random>
#include <sstream>

#include "fixtures.hpp"
#include "forcedist/testing/conformance.hpp"

namespace forcedist::conformance {

PluginReport checkContactPlugin(const Registries& registries, const std::string& name,
                                const ConformanceOptions& options) {
  PluginReport report{"contact", name, 0, {}, {}};
  std::string why_not;
  const auto pair = contactPair(registries.contacts.get(name), why_not);
  if (!pair) {
    report.skipped.push_back(why_not);
    return report;
  }
  const Program program(*pair, {});
  std::mt19937 rng(options.seed);
  for (int trial = 0; trial < options.points_per_fixture; ++trial) {
    const VectorXd x = evaluationPoint(program, rng);
    Vector6d direct = Vector6d::Zero();
    double scale = 1;
    for (int c = 0; c < 2; ++c) {
      const ContactModel& contact = program.contacts()[c];
      const VectorXd v = x.segment(program.contactOffset(c), contact.numVariables());
      Vector3d force, moment;
      contact.localWrench(v, force, moment);
      const Pose& pose = contact.pose();
      const Vector3d world_force = pose.rotation * force;
      direct.head<3>() += world_force;
      direct.tail<3>() += pose.rotation * moment + (pose.position - program.momentPoint()).cross(world_force);
      scale = std::max(scale, v.cwiseAbs().maxCoeff());
    }
    const double error = (program.wrenchOf(x) - direct).cwiseAbs().maxCoeff();
    ++report.checks;
    if (!(error <= 1e-12 * scale)) {
      std::ostringstream out;
      out << "wrench rows differ from the contacts' localWrench by " << error << " (point " << trial << ")";
      report.failures.push_back(out.str());
    }
  }
  ++report.checks;
  for (const ContactModel& contact : *pair)
    if (contact.numVariables() != 3 * contact.numForces() + static_cast<int>(contact.extras().variables.size()))
      report.failures.push_back("numVariables is not 3 per force plus the extras");
  return report;
}

}  // namespace forcedist::conformance
