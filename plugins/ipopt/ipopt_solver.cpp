#include "forcedist/plugins/ipopt_solver.hpp"

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include <cmath>
#include <optional>

#include "forcedist/certificates.hpp"
#include "forcedist/polish.hpp"
#include "ipopt_program.hpp"

namespace forcedist::plugins {
namespace {

/// KKT residuals (relative) at which a polished point is the optimum to
/// rounding: no other active-set guess is tried.
constexpr double kExactKkt = 1e-12;

struct IpoptOptions {
  double tolerance = 1e-10;
  int max_iterations = 300;
  bool warm_start = true;
  double certify_tolerance = 1e-6;
  int print_level = 0;
};

class IpoptSolver final : public Solver {
 public:
  explicit IpoptSolver(IpoptOptions options) : options_(options) {}

  SolverCapabilities capabilities() const override {
    SolverCapabilities c;
    c.non_convex = true;
    c.certifies_infeasibility = true;  // `infeasible` only with a verified least-violation certificate
    c.warm_starts = options_.warm_start;
    c.real_time = false;  // Ipopt allocates, and its restarts are unbounded in time
    // Debian's Ipopt factors with MUMPS, which is not thread-safe (Ipopt 3.14
    // guards its calls, yet parallel instances have been seen to crash in it).
    c.concurrent = false;
    return c;
  }

  void doSetup(const Program& program) override {
    convex_ = program.isConvex();
    if (convex_) polish_.setup(program);
    optimize_ = new IpoptProgram(program, IpoptProgram::Mode::optimize);
    certified_ = makeSolution(program);
    trial_ = makeSolution(program);
    optimize_->on_iterate = [this, &program](const double* x_scaled, double barrier, double inf_pr,
                                             double inf_du) {
      // Far from the end the active set is still a guess: not worth a polish.
      // After each failed polish the next few iterates are skipped (1, 3, 7, …):
      // a polish costs many Ipopt iterations on larger programs.
      if (convex_ && barrier <= 1e-3 && --polish_wait_ < 0) {
        if (certifyIterate(program, x_scaled)) return true;
        polish_wait_ = polish_backoff_;
        polish_backoff_ = 2 * polish_backoff_ + 1;
      }
      // Converged in Ipopt's own measures: stop before its endgame near the
      // apex can diverge; the caller certifies this iterate with Ipopt's duals.
      // (Non-convex programs run to Ipopt's own convergence: the checks there
      // are on its final iterate.)
      return convex_ && barrier <= 1e-9 && inf_pr <= 1e-12 && inf_du <= 1e-10;
    };
    feasibility_ = new IpoptProgram(program, IpoptProgram::Mode::feasibility);
    app_ = makeApplication(options_.tolerance, options_.max_iterations);
    workspace_ = program.makeWorkspace();
    has_previous_ = false;
  }

  void resetWarmStart() override { has_previous_ = false; }

  void doSolve(const Program& program, Solution& solution) noexcept override {
    try {
      solveOrThrow(program, solution);
    } catch (const std::exception&) {
      // Ipopt itself may throw (e.g. out of memory); the caller gets a status.
      solution.status = Status::numerical_error;
      solution.reason = "Ipopt raised an exception";
      has_previous_ = false;
    }
  }

 private:
  Ipopt::SmartPtr<Ipopt::IpoptApplication> makeApplication(double tolerance, int max_iterations) const {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    auto& o = *app->Options();
    o.SetIntegerValue("print_level", options_.print_level);
    o.SetStringValue("sb", "yes");
    o.SetNumericValue("tol", tolerance);
    o.SetNumericValue("constr_viol_tol", tolerance);
    o.SetNumericValue("compl_inf_tol", tolerance);
    o.SetNumericValue("dual_inf_tol", tolerance);
    o.SetIntegerValue("acceptable_iter", 0);  // never stop on "acceptable": certify or report
    o.SetIntegerValue("max_iter", max_iterations);
    // Iterates stay strictly inside fz ≥ 0, where the cone function is defined.
    o.SetNumericValue("bound_relax_factor", 0.0);
    o.SetStringValue("honor_original_bounds", "yes");
    if (app->Initialize() != Ipopt::Solve_Succeeded)
      throw std::runtime_error("Ipopt failed to initialise");
    return app;
  }

  enum class Attempt { warm, cold_adaptive, cold_monotone, cold_norm_form };

  void solveOrThrow(const Program& program, Solution& solution) {
    const double scale = program.forceScale();  // Ipopt's absolute tolerances become relative
    solution.iterations = 0;
    if (!convex_) return solveNonConvex(program, scale, solution);
    bool any_converged = false;
    Ipopt::ApplicationReturnStatus last = Ipopt::Internal_Error;
    Status last_status = Status::numerical_error;  // certify() of the last attempt's iterate
    // Ipopt's answer is only taken once it is certified; when it is not, the
    // instance is retried from a cold start, then with a monotone barrier
    // (more robust near the cone apex, slower), then with the other cone form.
    for (Attempt attempt : {Attempt::warm, Attempt::cold_adaptive, Attempt::cold_monotone,
                            Attempt::cold_norm_form}) {
      if (attempt == Attempt::warm && !(options_.warm_start && has_previous_)) continue;
      has_certified_ = false;
      current_scale_ = scale;
      last = runOnce(scale, attempt);
      solution.iterations += iterationCount();
      const bool stopped = has_certified_ && certified_kkt_ <= kExactKkt;  // by certifyIterate()
      const bool converged = last == Ipopt::Solve_Succeeded || last == Ipopt::Solved_To_Acceptable_Level;
      any_converged = any_converged || converged;
      // A run that stopped early can still have reached the optimum: certify it either way.
      if (!stopped) last_status = certify(program, scale, solution);
      if (has_certified_ && (stopped || last_status != Status::optimal || certified_kkt_ < last_kkt_.max())) {
        std::swap(solution.x, certified_.x);
        copyDuals(certified_, solution);
        solution.objective = certified_.objective;
        last_status = Status::optimal;
      }
      if (last_status == Status::optimal) {
        solution.status = Status::optimal;
        remember(*optimize_, solution.x);
        return;
      }
      if (last == Ipopt::Infeasible_Problem_Detected) break;
    }
    has_previous_ = false;
    if (certifyInfeasible(program, scale, solution)) return;
    // Report the last iterate (already in `solution`) honestly.
    static constexpr Unsolved kConvex = {
        "feasible, but Ipopt's answer failed the KKT certificate",
        "Ipopt reached max_iterations without a certified answer",
        "Ipopt reported infeasibility but no certificate could be verified",
        "Ipopt failed to find a certified answer"};
    reportUnsolved(kConvex, last_status == Status::suboptimal,
                   last == Ipopt::Maximum_Iterations_Exceeded && !any_converged, last, solution);
  }

  /// What to say about an instance without an answer, by case.
  struct Unsolved {
    const char* feasible;        ///< a feasible point that is not certified
    const char* max_iterations;  ///< out of iterations without one
    const char* infeasible;      ///< Ipopt says infeasible, nothing proves it
    const char* failed;          ///< anything else
  };
  static void reportUnsolved(const Unsolved& texts, bool feasible, bool out_of_iterations,
                             Ipopt::ApplicationReturnStatus last, Solution& solution) {
    if (feasible) {
      solution.status = Status::suboptimal;
      solution.reason = texts.feasible;
    } else if (out_of_iterations) {
      solution.status = Status::max_iterations;
      solution.reason = texts.max_iterations;
    } else {
      solution.status = Status::numerical_error;
      solution.reason = last == Ipopt::Infeasible_Problem_Detected ? texts.infeasible : texts.failed;
    }
  }

  /// A non-convex program (surface contacts, paper §3): Ipopt finds a local
  /// optimum at best, and there is no certificate of infeasibility. The answer
  /// is checked against the first-order conditions (kktResiduals with the
  /// wrench rows' Jacobian at x) and reported `suboptimal`: feasible, a KKT
  /// point when `reason` says so, never proven global.
  void solveNonConvex(const Program& program, double scale, Solution& solution) {
    bool feasible = false;
    Ipopt::ApplicationReturnStatus last = Ipopt::Internal_Error;
    // Ipopt sees φ / F², tiny when ankle effort nearly vanishes; its absolute
    // tolerances then mean little. `reference` scales the objective to order
    // one: the previous answer's value warm, φ at the start cold (≤ 0).
    // True when the answer is a KKT point; `feasible` says whether it is feasible.
    auto run = [&](Attempt attempt, double reference) {
      current_scale_ = scale;
      last = runOnce(scale, attempt, reference);
      solution.iterations += iterationCount();
      const IpoptProgram& p = *optimize_;
      for (int i = 0; i < program.numVariables(); ++i) solution.x[i] = p.variableScale(i) * p.x[i];
      feasible = false;
      if (!solution.x.allFinite() ||
          !program.evalObjective(solution.x, workspace_, solution.objective, nullptr, nullptr))
        return false;
      fillDuals(program, p, scale, solution);
      last_kkt_ = kktResiduals(program, solution, workspace_, scratch_);
      feasible = std::max(last_kkt_.primal, last_kkt_.cone) <= options_.certify_tolerance;
      return feasible && last_kkt_.max() <= options_.certify_tolerance;
    };
    auto accept = [&] {
      solution.status = Status::suboptimal;
      solution.reason = "a local optimum: the KKT conditions hold, but surface contacts make the program "
                        "non-convex, so it is not proven global";
      remember(*optimize_, solution.x);
      previous_objective_ = solution.objective;
    };
    for (Attempt attempt : {Attempt::warm, Attempt::cold_adaptive, Attempt::cold_monotone}) {
      if (attempt == Attempt::warm && !(options_.warm_start && has_previous_)) continue;
      if (run(attempt, attempt == Attempt::warm ? previous_objective_ : -1)) return accept();
      if (!feasible) continue;
      // Feasible but short of the KKT tolerance: refine once from this answer,
      // scaled by its own objective.
      remember(*optimize_, solution.x);
      previous_objective_ = solution.objective;
      if (run(Attempt::warm, previous_objective_)) return accept();
      if (feasible) break;  // report this feasible point
    }
    has_previous_ = false;
    static constexpr Unsolved kNonConvex = {
        "feasible, but not a KKT point (Ipopt did not converge on this non-convex program)",
        "Ipopt reached max_iterations without a feasible point",
        "Ipopt found no feasible point (not proven: the program is non-convex, so no certificate)",
        "Ipopt failed on this non-convex program"};
    reportUnsolved(kNonConvex, feasible, last == Ipopt::Maximum_Iterations_Exceeded, last, solution);
  }

  /// `objective_reference` (non-convex programs only): Ipopt's objective is
  /// divided by it (≤ 0: by φ at the starting point) instead of F² alone.
  Ipopt::ApplicationReturnStatus runOnce(double scale, Attempt attempt, double objective_reference = 0) {
    polish_wait_ = polish_backoff_ = 0;
    const bool warm = attempt == Attempt::warm;
    optimize_->prepare(scale, warm ? &previous_x_ : nullptr, warm ? &previous_lambda_ : nullptr,
                       warm ? &previous_z_ : nullptr);
    auto& o = *app_->Options();
    if (!convex_) {
      double reference = objective_reference;
      if (reference <= 0) reference = optimize_->startObjective();
      o.SetNumericValue("obj_scaling_factor", scale * scale / std::max(1.0, reference));
    }
    o.SetStringValue("warm_start_init_point", warm ? "yes" : "no");
    o.SetStringValue("mu_strategy", attempt == Attempt::cold_monotone ? "monotone" : "adaptive");
    optimize_->cone_form = attempt == Attempt::cold_norm_form ? IpoptProgram::ConeForm::norm
                                                              : IpoptProgram::ConeForm::quotient;
    return app_->OptimizeTNLP(optimize_);
  }

  /// Ipopt's tolerances on the scaled problem are not the certificate: stop
  /// at the first iterate whose polished point is the optimum to rounding,
  /// before Ipopt's own endgame drives fz → 0 where its multipliers become
  /// ill-conditioned. An iterate certified only to certify_tolerance (a wrong
  /// active set near a degenerate optimum can be) is kept as the fallback
  /// answer while Ipopt goes on.
  bool certifyIterate(const Program& program, const double* x_scaled) {
    const double scale = current_scale_;
    trial_.x = scale * Eigen::Map<const VectorXd>(x_scaled, program.numVariables());
    if (!certifyPoint(program, scale, trial_)) return false;
    if (!has_certified_ || last_kkt_.max() < certified_kkt_) {
      std::swap(certified_, trial_);
      certified_kkt_ = last_kkt_.max();
      has_certified_ = true;
    }
    return certified_kkt_ <= kExactKkt;
  }

  /// Polishes solution.x on its active set and checks the KKT conditions of
  /// the result; falls back to multipliers recovered by least squares.
  bool certifyPoint(const Program& program, double scale, Solution& candidate) {
    // The active set is guessed from distances to the constraints, at a few
    // thresholds: a point certified to rounding ends the search; else the
    // best of them, where it certifies (near a degenerate optimum a wrong
    // active set can still pass the tolerance, with its optimum slightly off).
    std::optional<Solution> best;
    KktResiduals best_kkt;
    for (double active_tol : {1e-6, 1e-8, 1e-4, 1e-2}) {
      Solution polished = candidate;
      if (!polish_.polish(polished, scale, active_tol) ||
          !program.evalObjective(polished.x, workspace_, polished.objective, nullptr, nullptr))
        continue;
      const KktResiduals kkt = kktResiduals(program, polished, workspace_, scratch_);
      if (!best || kkt.max() < best_kkt.max()) {
        best = std::move(polished);
        best_kkt = kkt;
      }
      if (best_kkt.max() <= kExactKkt) break;
    }
    if (best && best_kkt.max() <= options_.certify_tolerance) {
      candidate = std::move(*best);
      last_kkt_ = best_kkt;
      return true;
    }
    if (!program.evalObjective(candidate.x, workspace_, candidate.objective, nullptr, nullptr))
      return false;
    recoverMultipliers(program, candidate, scale);
    last_kkt_ = kktResiduals(program, candidate, workspace_, scratch_);
    return last_kkt_.max() <= options_.certify_tolerance;
  }

  static void copyDuals(const Solution& from, Solution& to) {
    to.wrench_dual = from.wrench_dual;
    to.equality_dual = from.equality_dual;
    to.inequality_dual = from.inequality_dual;
    to.cone_dual = from.cone_dual;
  }

  /// Takes Ipopt's last iterate into `solution` and checks its KKT conditions,
  /// first with Ipopt's multipliers, then with multipliers recovered from the
  /// primal alone (robust where Ipopt's are ill-conditioned: at the cone apex).
  Status certify(const Program& program, double scale, Solution& solution) {
    const IpoptProgram& p = *optimize_;
    solution.x = scale * p.x;
    program.evalObjective(solution.x, workspace_, solution.objective, nullptr, nullptr);
    fillDuals(program, p, scale, solution);
    const KktResiduals own = kktResiduals(program, solution, workspace_, scratch_);
    last_kkt_ = own;
    if (own.max() <= kExactKkt) return Status::optimal;
    // Polished where that certifies better than Ipopt's own multipliers do.
    Solution polished = solution;
    if (certifyPoint(program, scale, polished) &&
        (own.max() > options_.certify_tolerance || last_kkt_.max() < own.max())) {
      solution = std::move(polished);
      return Status::optimal;
    }
    last_kkt_ = own;
    if (own.max() <= options_.certify_tolerance) return Status::optimal;
    if (std::max(own.primal, own.cone) <= options_.certify_tolerance) return Status::suboptimal;
    return Status::numerical_error;
  }

  /// Minimises ||A f − w|| over the admissible forces; a non-zero residual r
  /// gives y = r/||r|| with inf yᵀA f − yᵀw = ||r|| > 0 at the exact minimiser.
  /// Whatever Ipopt's status, y is only taken once that margin, computed in
  /// closed form, is positive: the proof does not depend on the solve.
  bool certifyInfeasible(const Program& program, double scale, Solution& solution) {
    const auto nf = program.numForceVariables();
    app_->Options()->SetStringValue("warm_start_init_point", "no");
    for (auto form : {IpoptProgram::ConeForm::quotient, IpoptProgram::ConeForm::norm}) {
      feasibility_->cone_form = form;
      feasibility_->prepare(scale, nullptr, nullptr, nullptr);
      app_->OptimizeTNLP(feasibility_);
      solution.iterations += iterationCount();
      const Vector6d residual =
          program.wrenchMap().leftCols(nf) * feasibility_->x - program.wrenchTarget() / scale;
      if (!residual.allFinite() || residual.norm() <= 1e-7) continue;  // feasible, or no answer
      const Vector6d y = residual.normalized();
      if (infeasibilityMargin(program, y) <= 1e-9 * std::max(program.unitForce(), program.wrenchTarget().norm()))
        continue;
      solution.status = Status::infeasible;
      solution.certificate = y;
      solution.has_certificate = true;
      solution.x.head(nf) = scale * feasibility_->x;  // the closest achievable wrench
      solution.x.tail(solution.x.size() - nf).setZero();
      return true;
    }
    return false;
  }

  void fillDuals(const Program& program, const IpoptProgram& p, double scale, Solution& s) const {
    // Multipliers of the scaled problem times F are those of the original one
    // (constraints are linear in x or, for cones, homogeneous of degree 1).
    const VectorXd& lambda = p.lambda;
    s.wrench_dual = scale * lambda.segment<6>(p.wrenchRow());
    // A row scaled by 1/r has multiplier F² λ̃ / r (r = F for force rows, 1 for rows in metres).
    for (Eigen::Index k = 0; k < s.equality_dual.size(); ++k)
      s.equality_dual[k] = scale * scale / p.equalityScale(static_cast<int>(k)) * lambda[p.equalityRow() + k];
    for (Eigen::Index k = 0; k < s.inequality_dual.size(); ++k)
      s.inequality_dual[k] = scale * scale / p.inequalityScale(static_cast<int>(k)) * lambda[p.inequalityRow() + k];
    s.cone_dual.setZero();  // a friction pyramid's force has none: its facets are inequality rows
    for (size_t r = 0; r < p.coneForces().size(); ++r) {
      const int j = p.coneForces()[r];
      const ForceBlock& force = program.forces()[j];
      const Vector3d dg = p.coneGradient(force, p.x.segment<3>(force.offset));
      // Ipopt's λ ≤ 0 for g ≥ 0; the bound fz ≥ 0 adds z_L along the normal.
      s.cone_dual.segment<3>(3 * j) =
          scale * (-lambda[p.coneRow() + static_cast<int>(r)] * dg + Vector3d(0, 0, p.z_lower[force.offset + 2]));
    }
  }

  /// Keeps the certified x physical (prepare() divides by the next instance's
  /// scale) and Ipopt's multipliers scaled (consecutive instances have similar scales).
  void remember(const IpoptProgram& p, const VectorXd& certified_x) {
    has_previous_ = true;
    previous_x_ = certified_x;
    previous_lambda_ = p.lambda;
    previous_z_ = p.z_lower;
  }

  int iterationCount() const {
    auto stats = app_->Statistics();
    return IsValid(stats) ? stats->IterationCount() : 0;
  }

  IpoptOptions options_;
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app_;
  Ipopt::SmartPtr<IpoptProgram> optimize_, feasibility_;
  Program::Workspace workspace_;
  PrimalPolish polish_;  // convex programs only
  VectorXd scratch_;
  KktResiduals last_kkt_;
  Solution certified_, trial_;
  bool has_certified_ = false;
  double certified_kkt_ = 0;  // certified_'s largest KKT residual
  bool convex_ = true;
  double previous_objective_ = 1;
  int polish_wait_ = 0, polish_backoff_ = 0;  // iterates to skip before the next polish, and the next skip
  double current_scale_ = 1.0;
  bool has_previous_ = false;
  VectorXd previous_x_, previous_lambda_, previous_z_;
};

}  // namespace

SolverPlugin ipoptSolverPlugin() {
  SolverPlugin plugin;
  plugin.name = "ipopt";
  plugin.doc = "Ipopt interior point on the exact program (reference solver; allocates, not real-time)";
  plugin.params = {
      positiveNumber("tolerance", 1e-10, "Ipopt tol, constr_viol_tol, dual_inf_tol, compl_inf_tol (scaled problem)"),
      intParam("max_iterations", 300, "Ipopt max_iter"),
      boolParam("warm_start", true, "start from the previous instance's primal and dual solution"),
      positiveNumber("certify_tolerance", 1e-6, "largest relative KKT residual accepted as optimal"),
      [] {
        ParamSpec p = intParam("print_level", 0, "Ipopt print_level (0 silent … 12)");
        p.min = 0;
        p.max = 12;
        return p;
      }(),
  };
  plugin.build = [](const Params& params) -> std::unique_ptr<Solver> {
    IpoptOptions o;
    o.tolerance = params.number("tolerance");
    o.max_iterations = params.integer("max_iterations");
    o.warm_start = params.boolean("warm_start");
    o.certify_tolerance = params.number("certify_tolerance");
    o.print_level = params.integer("print_level");
    return std::make_unique<IpoptSolver>(o);
  };
  return plugin;
}

}  // namespace forcedist::plugins
