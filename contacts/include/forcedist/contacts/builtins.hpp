#pragma once
#include "forcedist/registry.hpp"

namespace forcedist::contacts {

/// A flat convex polygon carrying one force per vertex (paper §4).
ContactPlugin polygonPlugin();
/// A single force at the contact origin (a hand on a table, a knee).
ContactPlugin pointPlugin();
/// Registers every built-in contact model.
void registerBuiltins(Registries& registries);

}  // namespace forcedist::contacts
