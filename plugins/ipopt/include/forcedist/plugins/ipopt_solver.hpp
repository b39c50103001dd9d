#pragma once
#include "forcedist/registry.hpp"

namespace forcedist::plugins {

/// The `ipopt` solver: the reference for every other solver. Correct, not fast
/// (it allocates inside Ipopt on every solve).
SolverPlugin ipoptSolverPlugin();

}  // namespace forcedist::plugins
