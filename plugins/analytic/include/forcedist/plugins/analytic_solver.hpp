#pragma once
#include "forcedist/registry.hpp"

namespace forcedist::plugins {

/// The `analytic` solver: the closed-form solution of paper §3.5 (eq. 12) for
/// two level, coplanar `surface` contacts and minimum ankle effort. It checks
/// its assumptions per instance and answers `not_applicable` with the reason
/// when they fail. Tens of nanoseconds per solve.
SolverPlugin analyticSolverPlugin();

}  // namespace forcedist::plugins
