#pragma once
// What a third-party plugin library exports. Write, in one .cpp of the library:
//
//   #include <forcedist/plugin_api.hpp>
//   FORCEDIST_PLUGIN(registries) {
//     registries.objectives.add({"my_term", "what it penalises", {/* params */}, build});
//   }
//
// and list the built library under `plugins:` in a stack config.
#include "forcedist/registry.hpp"

/// Bumped whenever a type that crosses the plugin boundary changes layout.
#define FORCEDIST_PLUGIN_ABI_VERSION 6  // 6: TermBinding::eval/doEval write a TermHessian (the pattern's dense blocks), makeHessian; 5: ObjectiveTerm binds to a TermBinding (immutable; per-instance numbers in a TermWorkspace; hessianPattern required), Solver::doSetup/doSolve (the program given once); 4: ObjectiveTerm::hessianPattern and effortForm, Solver::capabilities, ContactExtras::cop; 3: robots in Registries, TermBinder::robot, ObjectiveTerm::needsRobot and updateInstance

#define FORCEDIST_PLUGIN(registries_name)                                                  \
  extern "C" __attribute__((visibility("default"))) int forcedist_plugin_abi_version() {   \
    return FORCEDIST_PLUGIN_ABI_VERSION;                                                   \
  }                                                                                        \
  extern "C" __attribute__((visibility("default"))) void forcedist_register_plugin(       \
      forcedist::Registries& registries_name)
