#pragma once
// The conformance kit: what every contact, term and solver plugin must do,
// checked on fixtures the kit builds itself (no plugin of its own is assumed),
// for built-in plugins and plugins loaded from a library alike.
//
//   contacts  the wrench rows against the contact's own localWrench, moved to
//             the world by hand (random poses and variables)
//   terms     value, gradient and Hessian against finite differences, every
//             output written, the Hessian symmetric, positive semidefinite
//             where the term says it is convex and constant where it says it
//             is quadratic, within its declared Hessian pattern, wrong sizes
//             refused; on every fixture contact
//             kind the term binds to (vertex forces, points, a variable CoP);
//             terms that need a robot are skipped (tests/test_objectives.cpp
//             checks the built-in one on the bundled humanoid)
//   solvers   random feasible wrenches: each is solved; a feasible answer
//             balances the wrench and keeps the cones; an `optimal` one passes
//             the independent KKT check (certificates.hpp) and is no worse
//             than the point the wrench was made from. Pulling wrenches are
//             never answered feasible, and a certificate, when given, verifies
//
// `forcedist conformance [--load LIB]` runs it from the command line.
#include <memory>
#include <string>
#include <vector>

#include "forcedist/registry.hpp"

namespace forcedist::conformance {

struct ConformanceOptions {
  int points_per_fixture = 10;   ///< random points per term and fixture
  int feasible_wrenches = 100;   ///< per solver
  int infeasible_wrenches = 20;  ///< per solver
  unsigned seed = 2027;
};

/// One plugin's result: every failed check with what was seen.
struct PluginReport {
  std::string kind;  ///< contact, term, solver
  std::string name;
  int checks = 0;
  std::vector<std::string> failures;
  std::vector<std::string> skipped;  ///< fixtures or checks that did not apply, and why
  bool passed() const { return failures.empty(); }  ///< (checks == 0: nothing applied)
};

PluginReport checkContactPlugin(const Registries& registries, const std::string& name,
                                const ConformanceOptions& options = {});
PluginReport checkTermPlugin(const Registries& registries, const std::string& name,
                             const ConformanceOptions& options = {});
PluginReport checkSolverPlugin(const Registries& registries, const std::string& name,
                               const ConformanceOptions& options = {});
/// Every registered contact, term and solver plugin (those named `only`, when given).
std::vector<PluginReport> checkRegistries(const Registries& registries, const ConformanceOptions& options = {},
                                          const std::vector<std::string>& only = {});

/// "PASS term shear_penalty: 120 checks" and a line per failure and skip.
std::string describe(const PluginReport& report);

}  // namespace forcedist::conformance
