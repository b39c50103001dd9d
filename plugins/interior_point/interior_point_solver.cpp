// The `interior_point` plugin: the attempt plan of one solve (warm → cold →
// phase 1 → restart), the answer it writes, and the plugin's parameters. The
// method itself is described in interior_point.hpp.
#include "forcedist/plugins/interior_point_solver.hpp"

#include <cstdio>

#include "forcedist/error.hpp"
#include "interior_point.hpp"

namespace forcedist::plugins {
namespace interior_point {

void InteriorPointSolver::doSolve(const Program& program, Solution& solution) noexcept {
  if (!applicable_) {
    solution.status = Status::not_applicable;
    solution.reason = kNotConvex;
    solution.iterations = 0;
    solution.objective = 0;
    solution.x.setZero();
    return;
  }
  const auto start = Clock::now();
  polished_ = false;
  setScaling(program);
  int iterations = 0;
  Outcome outcome = Outcome::not_started;
  bool phase1_ran = false;
  for (Attempt attempt = nextAttempt(Attempt::none, outcome); attempt != Attempt::none;
       attempt = nextAttempt(attempt, outcome)) {
    outcome = runAttempt(attempt, program, iterations, start);
    phase1_ran = phase1_ran || attempt == Attempt::phase1;
  }
  if (outcome == Outcome::optimal)
    remember();
  else
    has_previous_ = false;
  // A quadratic φ was advanced along the steps from its value at the start
  // (a warm start's: the previous instance's scale); the answer's is evaluated.
  if (model_->followsQuadraticModel() && model_->hasObjective()) evaluate(program, false);
  writeSolution(solution, outcome, iterations);
  // A failed answer may still be an infeasible wrench: phase 1 looks for the
  // certificate that would replace it (not when it has run already: it starts
  // cold from the program alone, so a second run would find none either).
  if (!phase1_ran && (outcome == Outcome::max_iterations || outcome == Outcome::numerical_error)) {
    int phase1_iterations = 0;
    if (runAttempt(Attempt::phase1, program, phase1_iterations, start) == Outcome::infeasible)
      writeSolution(solution, Outcome::infeasible, iterations + phase1_iterations);
  }
}

// The plan: a warm attempt when there is a previous answer; a cold one when
// there was none or the warm one did not settle (a stall too: a start pushed
// against a boundary can stall where a cold one does not); phase 1 when the
// cold attempt looks infeasible, or stalls on a non-quadratic φ (where
// complementarity can run ahead of the multipliers); and, when phase 1
// certifies nothing, a restart that may not bail out again. A quadratic φ's
// cold attempt starts near the central path (centralStart); when it does not
// end optimal, infeasible or looking infeasible, CVXOPT's start is tried, and
// the rules above then apply to that attempt. A cold attempt whose Newton
// system broke down (a degenerate optimum, every force of a contact on its
// cone) or that ran out of iterations starts once more from forces inside
// their cones, and that attempt too may end in phase 1.
Attempt InteriorPointSolver::nextAttempt(Attempt finished, Outcome outcome) const {
  switch (finished) {
    case Attempt::none:
      return settings_.warm_start && has_previous_ ? Attempt::warm : Attempt::cold;
    case Attempt::warm:
      return outcome == Outcome::optimal || outcome == Outcome::infeasible || outcome == Outcome::out_of_time
                 ? Attempt::none
                 : Attempt::cold;
    case Attempt::cold:
      if (central_start_ &&
          (outcome == Outcome::max_iterations || outcome == Outcome::stalled || outcome == Outcome::numerical_error))
        return Attempt::cvxopt;
      [[fallthrough]];
    case Attempt::cvxopt:
      if (outcome == Outcome::numerical_error || outcome == Outcome::max_iterations) return Attempt::centred;
      [[fallthrough]];
    case Attempt::centred:
      return outcome == Outcome::looks_infeasible ||
                     (objective_model_->stallGoesToPhaseOne() && outcome == Outcome::stalled)
                 ? Attempt::phase1
                 : Attempt::none;
    case Attempt::phase1:
      return outcome == Outcome::infeasible ? Attempt::none : Attempt::restart;
    case Attempt::restart:
      return Attempt::none;
  }
  return Attempt::none;
}

Outcome InteriorPointSolver::runAttempt(Attempt attempt, const Program& program, int& iterations,
                                        Clock::time_point start) {
  AttemptRules rules;
  switch (attempt) {
    case Attempt::warm:
      warmStart();
      rules.patience = tuning::kPatienceWarm;
      rules.polish_stalls = false;
      return iterate(program, iterations, start, rules);
    case Attempt::phase1: {
      model_ = objective_model_ == &kQuadraticObjective ? &kPhaseOneOfQuadratic : &kPhaseOneOfNonlinear;
      coldStart(program);
      const Outcome outcome = iterate(program, iterations, start, rules);
      model_ = objective_model_;
      return outcome;
    }
    case Attempt::restart:
      // A non-quadratic φ restarts from phase 1's forces, which balance the
      // wrench (from the cold start again, steps against an exponential can
      // crawl); coldStart uses them on non-quadratic stacks only.
      phase1_x_ = it_.x;
      coldStart(program, phase1_x_.allFinite() ? &phase1_x_ : nullptr);
      rules.may_bail = false;
      rules.progress = 1.0;  // every gain counts (kProgress)
      return iterate(program, iterations, start, rules);
    case Attempt::centred:
      coldStart(program, nullptr, true);
      return iterate(program, iterations, start, rules);
    case Attempt::cold:
      central_start_ = objective_model_->centralStart() && centralStart(program);
      if (central_start_) return iterate(program, iterations, start, rules);
      break;
    case Attempt::cvxopt:
    case Attempt::none:
      break;
  }
  coldStart(program);
  return iterate(program, iterations, start, rules);
}

void InteriorPointSolver::remember() {
  // A polished answer sits exactly on its boundaries; the next instance
  // starts from the interior point it came from, as without the polish.
  rescale(polished_ ? base_ : it_, F_, 1.0 / (c_ * F_), previous_);
  has_previous_ = true;
}

// The answer in original units, and the one place an Outcome becomes a Status.
void InteriorPointSolver::writeSolution(Solution& solution, Outcome outcome, int iterations) const {
  const double dual = 1.0 / (c_ * F_);
  solution.iterations = iterations;
  solution.x = F_ * it_.x;
  solution.objective = objective_;
  solution.wrench_dual = dual * it_.y.head<6>();
  for (int e = 0; e < num_eq_; ++e) solution.equality_dual[e] = dual * it_.y[6 + e];
  solution.inequality_dual = dual * it_.z_lin;
  solution.cone_dual.setZero();  // a pyramid's force has none: its facets' multipliers are inequality_dual's
  for (int j = 0; j < num_cones_; ++j)
    solution.cone_dual.segment<3>(3 * cones_[j].force) =
        dual * applyDt(it_.z_cone.segment<3>(3 * j), cones_[j].friction);
  switch (outcome) {
    case Outcome::optimal:
      solution.status = Status::optimal;
      break;
    case Outcome::infeasible:
      solution.status = Status::infeasible;
      solution.certificate = certificate_;
      solution.has_certificate = true;
      break;
    case Outcome::stalled:
      solution.status = Status::suboptimal;
      solution.reason = "interior point: progress stalled short of the tolerance; best feasible iterate returned";
      break;
    case Outcome::max_iterations:
    case Outcome::looks_infeasible:  // (the plan takes it to phase 1 before it gets here)
      solution.status = Status::max_iterations;
      solution.reason = "interior point: max_iterations reached; last iterate returned";
      break;
    case Outcome::out_of_time:
      solution.status = Status::max_iterations;
      solution.reason = "interior point: time_budget_us exhausted; last iterate returned";
      break;
    case Outcome::numerical_error:
    case Outcome::not_started:  // (every plan makes an attempt)
      solution.status = Status::numerical_error;
      solution.reason = "interior point: the Newton system could not be factored";
      break;
  }
}

}  // namespace interior_point

SolverPlugin interiorPointSolverPlugin() {
  SolverPlugin plugin;
  plugin.name = "interior_point";
  plugin.doc =
      "primal-dual interior point with exact friction cones (or pyramids' rows), per-contact elimination; real-time "
      "(no allocation, bounded iterations)";
  const interior_point::Settings defaults;
  plugin.params = {
      positiveNumber("tolerance", defaults.tolerance, "relative KKT residuals (as in certificates.hpp) at which iterations stop"),
      positiveNumber("certify_tolerance", defaults.certify_tolerance,
                     "largest relative KKT residual reported optimal when rounding stops progress earlier"),
      [&] {
        ParamSpec p = intParam("max_iterations", defaults.max_iterations,
                               "iterations per attempt (warm; cold; cold again from CVXOPT's start when the first "
                               "cold attempt ends short, and from forces inside their cones when that one does)");
        p.min = 1;
        return p;
      }(),
      nonNegativeNumber("time_budget_us", defaults.time_budget_us,
                        "stop after this many µs with the last iterate (0: no budget)"),
      boolParam("warm_start", defaults.warm_start, "start from the previous instance's primal and dual solution"),
      boolParam("polish_all", defaults.polish_all,
                "polish every answer onto its active set, not only stalled ones: the optimum to rounding where it is "
                "unique (answers that agree with ipopt's and move continuously), at about twice the median solve time"),
  };
  plugin.build = [](const Params& params) -> std::unique_ptr<Solver> {
    interior_point::Settings s;
    s.tolerance = params.number("tolerance");
    s.certify_tolerance = params.number("certify_tolerance");
    // `optimal` promises the certificate at certify_tolerance; iterations that
    // stop at a looser tolerance would report rows optimal that miss it.
    if (s.tolerance > s.certify_tolerance) {
      char message[256];
      std::snprintf(message, sizeof message,
                    "tolerance %g is looser than certify_tolerance %g: rows would be called optimal without their "
                    "certificate (raise certify_tolerance as well to accept optimality at that level)",
                    s.tolerance, s.certify_tolerance);
      throw ParamError("tolerance", message);
    }
    s.max_iterations = params.integer("max_iterations");
    s.time_budget_us = params.number("time_budget_us");
    s.warm_start = params.boolean("warm_start");
    s.polish_all = params.boolean("polish_all");
    return std::make_unique<interior_point::InteriorPointSolver>(s);
  };
  return plugin;
}

}  // namespace forcedist::plugins
