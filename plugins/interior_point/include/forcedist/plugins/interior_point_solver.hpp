#pragma once
#include "forcedist/registry.hpp"

namespace forcedist::plugins {

/// The `interior_point` solver: a primal-dual interior-point method for the
/// convex program with exact friction cones (Nesterov–Todd scaling, Mehrotra
/// predictor–corrector, per-contact block elimination). Real-time: solve()
/// allocates nothing and stops at max_iterations or time_budget_us.
SolverPlugin interiorPointSolverPlugin();

}  // namespace forcedist::plugins
