#pragma once
// Active-set Newton polish of a near-optimal point (like OSQP's polishing):
// guess the active set from x, then solve the KKT system of the resulting
// equality-constrained problem exactly with a few Newton steps:
//   A x = w, E x = e, active rows of G x = h,
//   f_j = 0 for forces at the cone apex, μ fz − ||(fx, fy)|| = 0 on the cone surface.
// The guessed set is corrected a few rounds (primal-dual active-set steps).
// On success, x and every dual in `solution` are replaced by the
// least-violating polished point (the objective is left for the caller to
// evaluate at the new x), and the caller still checks kktResiduals():
// a wrong active set shows as a dual of the wrong sign. Setup-time code: allocates.
#include "forcedist/program.hpp"
#include "forcedist/solution.hpp"

namespace forcedist {

/// `force_scale` (N) sets what counts as active: within tol·force_scale.
bool polishSolution(const Program& program, Solution& solution, double force_scale,
                    double tol = 1e-6, int max_newton_steps = 30);

}  // namespace forcedist
