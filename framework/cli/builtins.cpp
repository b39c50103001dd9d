#include "builtins.hpp"

#include "forcedist/contacts/builtins.hpp"
#include "forcedist/objectives/builtins.hpp"
#include "forcedist/plugins/analytic_solver.hpp"
#include "forcedist/plugins/dart_robot.hpp"
#include "forcedist/plugins/interior_point_solver.hpp"
#include "forcedist/plugins/ipopt_solver.hpp"

namespace forcedist::cli {

void registerAllBuiltins(Registries& registries) {
  contacts::registerBuiltins(registries);
  objectives::registerBuiltins(registries);
  registries.solvers.add(plugins::interiorPointSolverPlugin());
  registries.solvers.add(plugins::ipoptSolverPlugin());
  registries.solvers.add(plugins::analyticSolverPlugin());
  registries.robots.add(plugins::dartRobotPlugin());
}

}  // namespace forcedist::cli
