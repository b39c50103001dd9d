#pragma once
#include "forcedist/registry.hpp"

namespace forcedist::contacts {

/// A flat convex polygon carrying one force per vertex (paper §4).
ContactPlugin polygonPlugin();
/// A single force at the contact origin (a hand on a table, a knee).
ContactPlugin pointPlugin();
/// The Foot CoPs form (paper §3): a variable CoP, one force and a normal moment.
ContactPlugin surfacePlugin();
/// Registers every built-in contact model.
void registerBuiltins(Registries& registries);

}  // namespace forcedist::contacts
