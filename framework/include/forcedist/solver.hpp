#pragma once
#include <string>

#include "forcedist/program.hpp"
#include "forcedist/solution.hpp"

namespace forcedist {

/// What a solver can do: asked once, when a stack is loaded or a batch
/// planned, and by the conformance tests for what to expect of it.
struct SolverCapabilities {
  bool non_convex = false;               ///< takes non-convex programs (answers are local optima)
  bool certifies_infeasibility = false;  ///< an `infeasible` answer carries a certificate that verifies
  bool warm_starts = false;              ///< starts from the previous instance's answer (resetWarmStart)
  /// solve() allocates nothing and its work is bounded (iterations, time
  /// budget): fit for a control loop.
  bool real_time = false;
  /// Two instances may solve at the same time in one process (false for a
  /// library with global state underneath: runBatch's callers then run one
  /// series at a time).
  bool concurrent = true;
};

/// A solver plugin. The program is given once, to setup(), which may
/// allocate and throw; solve() then answers the program's current instance
/// (its numbers change from instance to instance, its structure never): the
/// real-time path, no throw, bounded work, a status always. A plugin
/// implements doSetup and doSolve.
class Solver {
 public:
  virtual ~Solver() = default;
  virtual SolverCapabilities capabilities() const = 0;
  /// Empty when this solver can take `program`; otherwise why not (asked at load time).
  virtual std::string whyNotApplicable(const Program& program) const {
    (void)program;
    return {};
  }
  /// Binds the solver to `program`, which must outlive it (or the next setup).
  void setup(const Program& program) {
    program_ = nullptr;
    doSetup(program);
    program_ = &program;
  }
  /// The program setup() bound, or nullptr before.
  const Program* program() const { return program_; }
  /// Writes x, duals, status, objective and iterations into `solution` for
  /// the bound program's current instance, and `reason` (a static string)
  /// when the status is not optimal — except for an `infeasible` answer with
  /// a certificate: solveInstance words that reason from the certificate, so
  /// the solver leaves it. Without a setup: invalid_input.
  void solve(Solution& solution) noexcept {
    if (!program_) {
      solution.status = Status::invalid_input;
      solution.reason = "the solver has not been set up for a program";
      return;
    }
    doSolve(*program_, solution);
  }
  /// Forget the previous instance (the next solve starts cold).
  virtual void resetWarmStart() {}

 protected:
  virtual void doSetup(const Program& program) = 0;
  virtual void doSolve(const Program& program, Solution& solution) noexcept = 0;

 private:
  const Program* program_ = nullptr;
};

/// The largest wrench component solveInstance takes (N, or N·m about
/// Program::momentPoint()); beyond it, invalid_input. Objectives square forces,
/// and 1e30² times any weight stays well inside double precision.
constexpr double kLargestWrench = 1e30;

/// The one entry point for an instance: checks the input, times the solver,
/// searches for a certificate where the solver ended without an answer or
/// one (searchCertificate: numerical_error, an unproven infeasible, and
/// max_iterations unless the solver is real_time, whose budget it is),
/// post-processes the contacts, and words a certified infeasibility's
/// reason (infeasibilityCause). `solver` must have been set up for `program`
/// (otherwise: invalid_input, saying so). `solver.setup(program)` must have been called.
Status solveInstance(const Program& program, Solver& solver, Solution& solution) noexcept;

}  // namespace forcedist
