#pragma once
// What the fuzz targets share: registries with the plugins a config can name
// without a robot or a network (contact models, objective terms,
// interior_point), and a program with a switchable and a managed contact for
// the switching columns.
#include <filesystem>
#include <string>

#include "forcedist/contacts/builtins.hpp"
#include "forcedist/objectives/builtins.hpp"
#include "forcedist/plugins/interior_point_solver.hpp"
#include "forcedist/stack.hpp"

namespace forcedist::fuzz {

inline Registries& registries() {
  static Registries r = [] {
    Registries built;
    contacts::registerBuiltins(built);
    objectives::registerBuiltins(built);
    built.solvers.add(plugins::interiorPointSolverPlugin());
    return built;
  }();
  return r;
}

/// Loads `yaml` as a stack whose relative paths resolve in an empty folder.
inline void loadConfig(const std::string& yaml) {
  static const std::string empty_dir = [] {
    const auto dir = std::filesystem::temp_directory_path() / "forcedist_fuzz_empty";
    std::filesystem::create_directories(dir);
    return dir.string();
  }();
  Registries copy = registries();  // `plugins:` may add to it
  loadStackFromString(yaml, "fuzz.yaml", empty_dir, copy);
}

inline const Program& switchingProgram() {
  static Stack stack = [] {
    Registries copy = registries();
    return loadStackFromString(R"(
contacts:
  - {name: foot, type: polygon, position: [0, 0, 0], rectangle: [0.2, 0.1], friction: 0.7}
  - {name: hand, type: point, position: [0.3, 0, 0.9], friction: 0.5, switchable: true}
  - {name: knee, type: point, position: [0.2, 0, 0.3], friction: 0.5, managed: true}
objectives: [{type: force_norm}]
)", "fuzz.yaml", ".", copy);
  }();
  return *stack.program;
}

}  // namespace forcedist::fuzz
