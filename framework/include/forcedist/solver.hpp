#pragma once
#include <string>

#include "forcedist/program.hpp"
#include "forcedist/solution.hpp"

namespace forcedist {

/// A solver plugin. setup() may allocate and throw; solve() is the real-time
/// path: no throw, bounded work, a status always.
class Solver {
 public:
  virtual ~Solver() = default;
  /// Empty when this solver can take `program`; otherwise why not.
  virtual std::string whyNotApplicable(const Program& program) const {
    (void)program;
    return {};
  }
  virtual void setup(const Program& program) = 0;
  /// Writes x, duals, status, objective and iterations into `solution`.
  virtual void solve(const Program& program, Solution& solution) noexcept = 0;
  /// Forget the previous instance (the next solve starts cold).
  virtual void resetWarmStart() {}
  /// False when two instances of this solver may not solve at the same time
  /// in one process (a library with global state underneath): runBatch's
  /// callers then run one series at a time.
  virtual bool runsConcurrently() const { return true; }
};

/// The one entry point for an instance: checks the input, times the solver,
/// post-processes the contacts. `solver.setup(program)` must have been called.
Status solveInstance(const Program& program, Solver& solver, Solution& solution) noexcept;

}  // namespace forcedist
