// Terms: derivatives against finite differences and the attributes a term
// declares (convex, quadratic), on every fixture contact kind it binds to.
#include <random>
#include <sstream>

#include "fixtures.hpp"
#include "forcedist/derivative_check.hpp"
#include "forcedist/error.hpp"
#include "forcedist/testing/conformance.hpp"

namespace forcedist::conformance {
namespace {

constexpr double kDerivativeTolerance = 1e-7;  ///< relative, as derivative_check.hpp measures
constexpr double kAsymmetry = 1e-14;
constexpr double kNegativeCurvature = 1e-12;   ///< relative min eigenvalue a convex term may show
constexpr double kConstantHessian = 1e-12;     ///< relative change of a quadratic term's Hessian
/// Finite-difference steps: relative to a force's size (N), absolute for a length (m).
constexpr double kRelativeStep = 1e-5, kLengthStep = 1e-7;

void checkOn(const Program& program, const std::string& fixture, const ConformanceOptions& options,
             PluginReport& report) {
  const TermBinding& term = *program.terms()[0].binding;
  Program::Workspace workspace = program.makeWorkspace();
  program.refreshWorkspace(workspace);
  TermWorkspace* term_workspace = workspace.terms[0].get();
  std::mt19937 rng(options.seed);
  auto fail = [&](const std::string& what, int point, double seen) {
    std::ostringstream out;
    out << fixture << ", point " << point << ": " << what << " (" << seen << ")";
    report.failures.push_back(out.str());
  };
  const std::vector<int>& indices = program.termIndices(0);
  MatrixXd first_hessian;
  // The declared Hessian pattern must hold every entry seen non-zero.
  TermBinding::HessianPattern declared;
  term.hessianPattern(declared);
  std::vector<bool> allowed(static_cast<size_t>(term.localSize()) * static_cast<size_t>(term.localSize()), false);
  for (const auto& [a, b] : declared)
    if (a >= 0 && b >= 0 && a < term.localSize() && b < term.localSize()) {
      allowed[static_cast<size_t>(a) * static_cast<size_t>(term.localSize()) + static_cast<size_t>(b)] = true;
      allowed[static_cast<size_t>(b) * static_cast<size_t>(term.localSize()) + static_cast<size_t>(a)] = true;
    } else {
      fail("declares a Hessian entry outside its variables", 0, std::max(a, b));
    }
  for (int point = 0; point < options.points_per_fixture; ++point) {
    const VectorXd global = evaluationPoint(program, rng);
    VectorXd x(term.localSize());
    VectorXd steps(term.localSize());
    for (int i = 0; i < x.size(); ++i) {
      x[i] = global[indices[i]];
      steps[i] = program.isLengthVariable(indices[i]) ? kLengthStep : kRelativeStep * std::max(1.0, std::abs(x[i]));
    }
    {
      // Every entry written must be declared: a write outside the pattern's
      // blocks makes eval fail, an undeclared entry inside one is seen here.
      double value = 0;
      VectorXd gradient(x.size());
      TermHessian hessian = term.makeHessian();
      const bool evaluated = term.eval(x, value, &gradient, &hessian, term_workspace);
      ++report.checks;
      if (hessian.wroteOutside()) {
        fail("has a Hessian entry outside its declared pattern", point, 0);
        continue;
      }
      const MatrixXd dense = evaluated ? hessian.toDense() : MatrixXd();
      for (int a = 0; a < dense.rows(); ++a)
        for (int b = 0; b < dense.cols(); ++b)
          if (dense(a, b) != 0.0 && !allowed[static_cast<size_t>(a) * static_cast<size_t>(x.size()) + static_cast<size_t>(b)]) {
            fail("has a Hessian entry outside its declared pattern", point, static_cast<double>(a * x.size() + b));
            a = b = static_cast<int>(x.size());  // one report per point
          }
    }
    const DerivativeReport r = checkDerivatives(term, x, steps, term_workspace);
    report.checks += 5;
    if (!r.evaluated) {
      fail("eval failed at an admissible point", point, 0);
      continue;
    }
    if (!r.outputs_written) fail("left part of the gradient or Hessian unwritten", point, 0);
    if (!(r.gradient_error < kDerivativeTolerance)) fail("gradient differs from finite differences", point, r.gradient_error);
    if (!(r.hessian_error < kDerivativeTolerance)) fail("Hessian differs from finite differences", point, r.hessian_error);
    if (!(r.asymmetry < kAsymmetry)) fail("Hessian not symmetric", point, r.asymmetry);
    if (term.isConvex() && !(r.min_eigenvalue > -kNegativeCurvature))
      fail("says it is convex, but its Hessian has a negative eigenvalue", point, r.min_eigenvalue);
    if (term.isQuadratic()) {
      double value = 0;
      VectorXd gradient(x.size());
      TermHessian blocks = term.makeHessian();
      term.eval(x, value, &gradient, &blocks, term_workspace);
      const MatrixXd hessian = blocks.toDense();
      if (point == 0) first_hessian = hessian;
      const double change = (hessian - first_hessian).cwiseAbs().maxCoeff() /
                            std::max(1.0, first_hessian.cwiseAbs().maxCoeff());
      ++report.checks;
      if (!(change <= kConstantHessian)) fail("says it is quadratic, but its Hessian changes", point, change);
    }
  }
  double value = 0;
  ++report.checks;
  if (term.eval(VectorXd::Zero(term.localSize() + 1), value, nullptr, nullptr, term_workspace))
    fail("accepted a vector of the wrong size", 0, term.localSize() + 1);
}

}  // namespace

PluginReport checkTermPlugin(const Registries& registries, const std::string& name,
                             const ConformanceOptions& options) {
  PluginReport report{"term", name, 0, {}, {}};
  const TermPlugin& plugin = registries.objectives.get(name);
  const Params params = defaultParams(plugin.params);
  for (const ContactFixture& contact_fixture : contactFixtures(registries)) {
    const std::string& fixture = contact_fixture.name;
    std::shared_ptr<ObjectiveTerm> term;
    try {
      term = plugin.build(params);
    } catch (const std::exception& e) {
      report.failures.push_back(std::string("cannot be built from its defaults: ") + e.what());
      return report;
    }
    std::shared_ptr<Robot> robot = term->needsRobot() ? fixtureRobot() : nullptr;
    std::unique_ptr<Program> program;
    try {
      program = std::make_unique<Program>(contact_fixture.contacts, std::vector<TermItem>{{name, name, 1.0, term}}, robot);
    } catch (const TermBindError& e) {
      // A term that does not take these contacts says so with the field to fix.
      if (e.field().empty())
        report.failures.push_back(fixture + ": binding threw something other than a ParamError: " + e.what());
      else
        report.skipped.push_back(fixture + ": " + e.field() + ": " + e.what());
      continue;
    }
    if (robot) {
      std::mt19937 rng(options.seed);
      setFixtureInstance(*program, rng);
    }
    checkOn(*program, fixture + (robot ? " on the kit's robot" : ""), options, report);
  }
  return report;
}

}  // namespace forcedist::conformance
