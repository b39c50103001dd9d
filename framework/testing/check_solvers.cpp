// Solvers: random wrenches made from admissible forces (feasible by
// construction) and pulling wrenches (infeasible), on every fixture contact
// kind the solver takes, with the kit's own objective. What is expected
// follows from the solver's capabilities, never from its name.
#include <random>
#include <sstream>

#include "fixtures.hpp"
#include "forcedist/certificates.hpp"
#include "forcedist/testing/conformance.hpp"

namespace forcedist::conformance {
namespace {

constexpr double kKktTolerance = 1e-6;       ///< certificates.hpp's relative measures, for `optimal`
constexpr double kBalanceTolerance = 1e-6;   ///< Solution::wrench_residual of a feasible answer
constexpr double kFeasibilityTolerance = 1e-6;  ///< cone and row violations, relative to the load
constexpr double kObjectiveSlack = 1e-6;     ///< relative: optimal is no worse than the generating point

/// The largest violation of the cones and rows at x, relative to the load.
double violation(const Program& program, const VectorXd& x, double load) {
  double worst = 0;
  for (const ForceBlock& f : program.forces()) {
    const Vector3d force = x.segment<3>(f.offset);
    if (f.cone) worst = std::max(worst, force.head<2>().norm() - f.friction * force.z());
  }
  for (const LinearRow& row : program.inequalities()) {
    double v = 0;
    for (size_t k = 0; k < row.indices.size(); ++k) v += row.coefficients[k] * x[row.indices[k]];
    worst = std::max(worst, v - row.rhs);
  }
  return worst / load;
}

struct Fixture {
  std::string name;
  std::unique_ptr<Program> program;
  std::unique_ptr<Solver> solver;
};

void checkFeasible(Fixture& f, const ConformanceOptions& options, PluginReport& report) {
  Program& program = *f.program;
  std::mt19937 rng(options.seed);
  Program::Workspace workspace = program.makeWorkspace();
  VectorXd scratch;
  Solution s = makeSolution(program);
  const bool convex = program.isConvex();
  for (int trial = 0; trial < options.feasible_wrenches; ++trial) {
    const VectorXd generating = admissiblePoint(program, rng);
    Wrench w;
    const Vector6d net = program.wrenchOf(generating);
    w.force = net.head<3>();
    w.moment = net.tail<3>();
    w.reference_point = program.momentPoint();
    program.setWrench(w);
    const Status status = solveInstance(program, *f.solver, s);
    std::ostringstream where;
    where << f.name << ", feasible wrench " << trial << ": ";
    report.checks += 3;
    if (!isFeasible(status)) {  // (the wrench was made from admissible forces)
      report.failures.push_back(where.str() + (status == Status::infeasible ? "called infeasible" : toString(status)) +
                                " (" + s.reason + ")");
      continue;
    }
    const double load = std::max(1.0, w.force.norm());
    if (!(s.wrench_residual <= kBalanceTolerance))
      report.failures.push_back(where.str() + "the answer misses the wrench by " + std::to_string(s.wrench_residual));
    if (!(violation(program, s.x, load) <= kFeasibilityTolerance))
      report.failures.push_back(where.str() + "the answer leaves a cone or row by " +
                                std::to_string(violation(program, s.x, load)) + " of the load");
    if (status != Status::optimal) continue;
    const KktResiduals kkt = kktResiduals(program, s, workspace, scratch);
    ++report.checks;
    if (!(kkt.max() <= kKktTolerance))
      report.failures.push_back(where.str() + "optimal, but its KKT residual is " + std::to_string(kkt.max()));
    if (!convex) continue;
    double value = 0;
    program.evalObjective(generating, workspace, value, nullptr, nullptr);
    ++report.checks;
    if (!(s.objective <= value + kObjectiveSlack * std::max(1.0, std::abs(value))))
      report.failures.push_back(where.str() + "optimal, but the point the wrench came from is better");
  }
}

void checkInfeasible(Fixture& f, const ConformanceOptions& options, PluginReport& report) {
  Program& program = *f.program;
  std::mt19937 rng(options.seed + 1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Solution s = makeSolution(program);
  // A solver that certifies infeasibility must find every certificate of a
  // convex program; on a non-convex one, only what it says must hold.
  const bool certifies = f.solver->capabilities().certifies_infeasibility;
  const bool must_detect = certifies && program.isConvex();
  f.solver->resetWarmStart();
  for (int trial = 0; trial < options.infeasible_wrenches; ++trial) {
    Wrench w;  // contacts that can only push, pulled on
    w.force = Vector3d(50 * u(rng), 50 * u(rng), -100 - 400 * std::abs(u(rng)));
    w.reference_point = program.momentPoint();
    program.setWrench(w);
    const Status status = solveInstance(program, *f.solver, s);
    std::ostringstream where;
    where << f.name << ", pulling wrench " << trial << ": ";
    report.checks += 2;
    if (isFeasible(status)) report.failures.push_back(where.str() + "answered " + toString(status));
    if (must_detect && status != Status::infeasible)
      report.failures.push_back(where.str() + "certifies infeasibility, but answered " + toString(status));
    if (status == Status::infeasible && s.has_certificate && !(infeasibilityMargin(program, s.certificate) > 0))
      report.failures.push_back(where.str() + "its certificate does not verify");
    if (certifies && status == Status::infeasible && !s.has_certificate)
      report.failures.push_back(where.str() + "infeasible without a certificate");
  }
}

}  // namespace

PluginReport checkSolverPlugin(const Registries& registries, const std::string& name,
                               const ConformanceOptions& options) {
  PluginReport report{"solver", name, 0, {}, {}};
  const SolverPlugin& plugin = registries.solvers.get(name);
  const Params params = defaultParams(plugin.params);
  for (const ContactFixture& fixture : contactFixtures(registries)) {
    Fixture f;
    f.name = fixture.name;
    f.program = std::make_unique<Program>(fixture.contacts, std::vector<TermItem>{forceNormItem()});
    try {
      f.solver = plugin.build(params);
    } catch (const std::exception& e) {
      report.failures.push_back(std::string("cannot be built from its defaults: ") + e.what());
      return report;
    }
    if (const std::string why = f.solver->whyNotApplicable(*f.program); !why.empty()) {
      report.skipped.push_back(f.name + ": " + why);
      continue;
    }
    f.solver->setup(*f.program);
    checkFeasible(f, options, report);
    checkInfeasible(f, options, report);
  }
  return report;
}

std::vector<PluginReport> checkRegistries(const Registries& registries, const ConformanceOptions& options,
                                          const std::vector<std::string>& only) {
  auto wanted = [&](const std::string& name) {
    return only.empty() || std::find(only.begin(), only.end(), name) != only.end();
  };
  std::vector<PluginReport> reports;
  for (const std::string& name : registries.contacts.names())
    if (wanted(name)) reports.push_back(checkContactPlugin(registries, name, options));
  for (const std::string& name : registries.objectives.names())
    if (wanted(name)) reports.push_back(checkTermPlugin(registries, name, options));
  for (const std::string& name : registries.solvers.names())
    if (wanted(name)) reports.push_back(checkSolverPlugin(registries, name, options));
  return reports;
}

std::string describe(const PluginReport& report) {
  std::ostringstream out;
  out << (!report.passed() ? "FAIL" : report.checks == 0 ? "SKIP" : "PASS") << " " << report.kind << " "
      << report.name << ": " << report.checks << " checks";
  if (!report.failures.empty()) out << ", " << report.failures.size() << " failed";
  out << "\n";
  for (const std::string& f : report.failures) out << "  failed: " << f << "\n";
  for (const std::string& s : report.skipped) out << "  skipped: " << s << "\n";
  return out.str();
}

}  // namespace forcedist::conformance
