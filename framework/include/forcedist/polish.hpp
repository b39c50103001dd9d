#pragma once
// The active-set polish of a primal point alone (an Ipopt iterate, a loosely
// solved answer): the active set is guessed from x's distances to the
// constraints, the multipliers start at zero, and the guess is corrected for
// a few rounds (active_set_polish.hpp's solve and flipContradicted, by
// Newton's method, its steps halved where full ones do not converge; a round
// that still does not converge gives up its worst constraint). The least-violating
// polished point is kept; the caller still checks kktResiduals(): a wrong
// active set shows as a dual of the wrong sign. The objective is left for
// the caller to evaluate at the new x.
#include "forcedist/active_set_polish.hpp"
#include "forcedist/program.hpp"
#include "forcedist/solution.hpp"

namespace forcedist {

class PrimalPolish {
 public:
  /// Sizes everything for `program` (allocates).
  void setup(const Program& program);
  /// Replaces x and every dual in `solution` by the polished point; false
  /// when no round solved. `force_scale` (N) sets what counts as active:
  /// within tol · force_scale. Allocates nothing.
  bool polish(Solution& solution, double force_scale, double tol) noexcept;

 private:
  const Program* program_ = nullptr;
  ActiveSetPolish polish_;
  ActiveSetGuess guess_;
  PolishPoint start_, trial_, best_;
};

/// One polish with a PrimalPolish set up for the call (allocates).
bool polishSolution(const Program& program, Solution& solution, double force_scale, double tol = 1e-6);

}  // namespace forcedist
