#pragma once
#include "forcedist/registry.hpp"

namespace forcedist::cli {

/// Registers every built-in contact model, objective term and solver.
void registerAllBuiltins(Registries& registries);

}  // namespace forcedist::cli
