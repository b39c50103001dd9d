#include "conformance.hpp"

#include <iostream>

#include "builtins.hpp"
#include "forcedist/error.hpp"
#include "forcedist/plugin_loader.hpp"
#include "forcedist/testing/conformance.hpp"

namespace forcedist::cli {

int runConformance(const ConformanceCliOptions& options) {
  constexpr int kExitOk = 0, kExitFailedCheck = 3;
  Registries registries;
  registerAllBuiltins(registries);
  for (const std::string& library : options.libraries) {
    try {
      loadPlugin(library, registries);
    } catch (const std::exception& e) {
      throw ConfigError(std::string("--load: ") + e.what());
    }
  }
  for (const std::string& name : options.only)
    if (!registries.contacts.has(name) && !registries.objectives.has(name) && !registries.solvers.has(name))
      throw ConfigError("--only: no contact, term or solver plugin is named '" + name + "'");
  int failed = 0, passed = 0, skipped = 0;
  for (const conformance::PluginReport& report : conformance::checkRegistries(registries, {}, options.only)) {
    std::cout << conformance::describe(report);
    (!report.passed() ? failed : report.checks == 0 ? skipped : passed) += 1;
  }
  std::cout << passed << " plugins passed, " << failed << " failed, " << skipped << " had nothing the kit applies to\n";
  return failed ? kExitFailedCheck : kExitOk;
}

}  // namespace forcedist::cli
