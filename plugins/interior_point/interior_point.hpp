#pragma once
// The interior-point method behind the `interior_point` plugin, for the
// assembled program (program.hpp):
//
//   minimize φ(x)  s.t.  A x = b (wrench + term equalities),
//                        G x + s = h, s ≥ 0 (linear inequalities),
//                        s_j = D_j f_j ∈ Q (one Lorentz cone per force),
//
// with D f = (μ fz, fx, fy). Nesterov–Todd scaling, Mehrotra predictor–
// corrector (CVXOPT's coneqp, with φ's Hessian at the iterate in place of P).
// Everything is solved in units where the load is 1 (x = F x̃) and the
// objective is O(1), so the tolerances are relative.
//
// One class owns the workspace (sized at setup; solve() allocates nothing);
// its parts are in the files named below:
//   settings.hpp         the plugin's parameters and every tuned constant
//   problem_data.hpp, variables.hpp  the program's blocks and rows; the iterate
//   problem_model.hpp    what an attempt solves (the stack's φ, or phase 1) and its rules
//   setup.cpp            the program's structure: blocks, cones, rows, Hessian pattern
//   objective_model.cpp  φ̃, ∇φ̃ and the Hessian blocks at the iterate
//   residuals.cpp        the KKT residuals and the measures termination uses
//   newton_system.cpp    NT scalings, the block system's assembly and the direction
//   step.cpp             step lengths, the central path's neighbourhood, the line search
//   starting_points.cpp  cold and warm starts
//   iteration.cpp        one attempt: termination, predictor, corrector, step
//   infeasibility.cpp    phase 1 and the infeasibility certificate
//   polish.cpp           the active-set polish of a stalled end game
//   interior_point_solver.cpp  the attempt plan, the answer, the plugin
#include <chrono>
#include <string>
#include <vector>

#include "block_kkt.hpp"
#include "forcedist/active_set_polish.hpp"
#include "forcedist/polish.hpp"
#include "forcedist/program.hpp"
#include "forcedist/solver.hpp"
#include "problem_data.hpp"
#include "problem_model.hpp"
#include "second_order_cone.hpp"
#include "settings.hpp"
#include "variables.hpp"

namespace forcedist::plugins::interior_point {

using Clock = std::chrono::steady_clock;

/// How an attempt ended: one enum, mapped to a Status in writeSolution only.
enum class Outcome {
  not_started,
  optimal,
  infeasible,
  stalled,
  max_iterations,
  out_of_time,
  numerical_error,
  looks_infeasible,  ///< the primal residual stopped shrinking: try phase 1 first
};

/// The attempts one solve may make, in the order of the plan (nextAttempt).
enum class Attempt {
  none,     ///< before the first, and after the last
  warm,     ///< from the previous instance's answer
  cold,     ///< a quadratic φ's from its central start, others' from CVXOPT's starting point
  cvxopt,   ///< after a quadratic φ's cold attempt stopped short: from CVXOPT's starting point
  phase1,   ///< the least-violation problem: certifies infeasibility, else gives balanced forces
  restart,  ///< cold again, from phase 1's forces where φ is not quadratic
  centred,  ///< after a cold attempt broke down or ran out of iterations: cold again, every force inside its cone
};

/// What an attempt may do (iterate).
struct AttemptRules {
  int patience = tuning::kPatienceCold;  ///< iterations without progress before it stops
  double progress = tuning::kProgress;   ///< the merit's fraction that counts as progress
  /// A stall is polished from as far as a breakdown is (kPolishReachAfterFailure);
  /// off for a warm attempt, whose stall the cold attempt takes up (a polished
  /// warm stall would hand its poorly centred iterate to the next warm start).
  bool polish_stalls = true;
  bool may_bail = true;  ///< may stop early as looks_infeasible, for phase 1
};

class InteriorPointSolver final : public Solver {
 public:
  explicit InteriorPointSolver(Settings settings) : settings_(settings) {}

  SolverCapabilities capabilities() const override {
    SolverCapabilities c;
    c.certifies_infeasibility = true;
    c.warm_starts = settings_.warm_start;
    c.real_time = true;
    return c;
  }

  std::string whyNotApplicable(const Program& program) const override {
    return program.isConvex() && !program.hasContactExtras() ? std::string() : kNotConvex;
  }
  void doSetup(const Program& program) override;
  void resetWarmStart() override { has_previous_ = false; }
  void doSolve(const Program& program, Solution& solution) noexcept override;

 private:
  // --- the attempt plan (interior_point_solver.cpp) ---
  Attempt nextAttempt(Attempt finished, Outcome outcome) const;
  Outcome runAttempt(Attempt attempt, const Program& program, int& iterations, Clock::time_point start);
  void writeSolution(Solution& solution, Outcome outcome, int iterations) const;
  void remember();

  // --- setup.cpp ---
  void buildBlocks(const Program& program);
  void termPattern(const Program& program, int k, TermBinding::HessianPattern& pattern);
  void buildConesAndRows(const Program& program);
  void sizeWorkspace();
  void setScaling(const Program& program);

  // --- objective_model.cpp ---
  bool evaluate(const Program& program, bool with_hessian);
  void addTermHessian(int k, double w, std::vector<MatrixXd>& target) const;
  void advanceQuadraticModel(double alpha);

  // --- residuals.cpp ---
  void computeResiduals();
  struct Measures {
    double primal = 0, dual = 0, gap = 0;
    /// The line search's merit: unnormalised (scaled units), so that a step
    /// into a steep region of φ cannot hide behind a larger gradient.
    double descent = 0;
    double objective_scale = 1;  ///< the gap's normalisation, scaled units
  };
  Measures measure() const;
  double dualScale() const;
  void largestExcursion(const PrimalDual& p, double& s_out, double& z_out) const;
  double coneViolation() const;
  /// The largest KKT measure, each relative to its tolerance (the primal one is
  /// held to kPrimalToleranceFraction of it): what "best iterate" and progress mean.
  static double merit(const Measures& m);

  // --- newton_system.cpp ---
  /// identity_scaling: W = I / √identity_weight (a start's ½ w ||G x − h||² term).
  bool computeScalings(bool identity_scaling, double identity_weight = 1.0);
  bool assembleAndFactor(bool identity_scaling, double identity_weight = 1.0);
  void newtonDirection(const Residuals& r, PrimalDual& d);
  void stationarityOf(const Residuals& r, const PrimalDual& d, VectorXd& out);

  // --- step.cpp ---
  double maxStep(const PrimalDual& d, double limit) const;
  bool isCentred(double alpha) const;
  void expandGapAlongDirection();
  /// The mean pair product after a step α along d_ (expandGapAlongDirection first).
  double complementarityAfter(double alpha) const;
  double largestPairAfter(double alpha) const;
  void takeStep(const PrimalDual& from, double alpha);
  double lineSearch(const Program& program, double alpha, double descent);

  // --- starting_points.cpp ---
  void coldStart(const Program& program, const VectorXd* forces = nullptr, bool inside_cones = false);
  bool solveFromOrigin(const Program& program, double weight, bool curvature_only);
  bool centralStart(const Program& program);
  void warmStart();
  void forcesFromSlacks();
  void pushInsidePyramids(const Program& program);
  void rowSlacksAtLeast(double floor);

  // --- iteration.cpp ---
  Outcome iterate(const Program& program, int& iterations, Clock::time_point start, AttemptRules rules);
  /// The termination tests of iteration k (an Outcome to return, or not_started to go on).
  Outcome checkTermination(const Program& program, const Measures& measures, int k, Clock::time_point start,
                           AttemptRules rules);
  /// The next step along d_ (predictor, corrector, fallback, cuts); its length,
  /// or 0 / NaN when none. `final_step`: the affine step alone reaches the tolerance.
  double chooseStep(const Measures& measures, int k, bool& final_step);
  void correctorDirection(double sigma);
  /// After kShortSteps short steps: true when a quick polish certifies the answer.
  bool polishAfterShortSteps(const Program& program, Clock::time_point start);
  void centredDirection(double sigma);
  Outcome finishAttempt(const Program& program, Outcome outcome, Clock::time_point start, AttemptRules rules);
  /// A primal measure within the wrench's tolerance (kPrimalToleranceFraction of `tolerance`).
  bool balancesWrench(double primal) const;
  /// The best iterate would be reported optimal: within certify_tolerance, the wrench balanced.
  bool bestIsCertifiable() const;
  void storeBest(double merit, double primal);
  void restoreBest();
  bool outOfTime(Clock::time_point start) const;

  // --- infeasibility.cpp ---
  bool certifiesInfeasibility(const Program& program, bool thorough);

  // --- polish.cpp ---
  bool polishActiveSet(const Program& program, Clock::time_point start, double goal);
  bool classifyForPolish(double dual_scale, double flat);
  bool polishFrom(const Program& program, Clock::time_point start, double goal);
  bool polishPrimal(const Program& program, double active);
  bool keepIfBetter(const Program& program, bool& better);
  void polishStart();
  void polishResult();

  Settings settings_;
  static constexpr const char* kNotConvex =
      "interior_point solves convex programs of polygon and point contacts; surface contacts (Foot CoPs) "
      "make the wrench balance bilinear: use ipopt";
  bool applicable_ = true;

  // The program's structure (setup).
  int n_ = 0, m_ = 0, num_cones_ = 0, num_lin_ = 0, num_eq_ = 0;
  const ProblemModel* objective_model_ = &kQuadraticObjective;  ///< the stack's: quadratic or non-linear φ
  BlockKkt kkt_;
  std::vector<ConeSlot> cones_;
  std::vector<InequalityRow> lin_;
  std::vector<LinearRow> eq_;                         ///< the terms' equality rows (global indices)
  std::vector<TermHessianMap> term_hessian_;  ///< per term
  std::vector<MatrixXd> hessian_fixed_;               ///< the quadratic terms' part of hessian_ (constant)
  double hessian_reference_ = 1.0;  ///< max |∂²φ/∂x_i²|, original units, sets the objective scale
  Program::Workspace workspace_;

  // Instance scaling: x = F x̃, φ̃ = c φ.
  double F_ = 1, c_ = 1;
  VectorXd b_, h_;
  double b_norm_ = 1;  ///< the wrench rows' normalisation, max(Program::unitForce(), ||w||∞), scaled units

  // The objective at the iterate.
  const ProblemModel* model_ = &kQuadraticObjective;  ///< the attempt's: the stack's, or phase 1's
  std::vector<MatrixXd> hessian_;  ///< per block, original units, weighted
  VectorXd gradient_, x_original_;
  double objective_ = 0;

  // Iterate and its residuals (scaled units).
  PrimalDual it_;
  Residuals res_;
  double barrier_ = 0;       ///< μ of the central path: the mean pair product sᵀz
  double largest_pair_ = 0;  ///< max over pairs of |sᵀz| (certificates.hpp's complementarity)
  double primal_history_[tuning::kPrimalHistory] = {};

  // Scalings and directions.
  std::vector<soc::Scaling> scaling_;
  VectorXd lambda_lin_, ratio_lin_, inv_s_lin_, inv_z_lin_;  ///< per row: √(sz), z/s, 1/s, 1/z (assembleAndFactor)
  VectorXd jnorm2_s_, jnorm2_z_;  ///< sᵀJs, zᵀJz per cone at the iterate (step lengths)
  VectorXd q_lin_, rhs_x_, rhs_y_;
  VectorXd block_scratch_, block_hessian_scratch_;  ///< as long as the largest block
  VectorXd hessian_times_dx_;  ///< H̃ dx for the direction stationarityOf saw last (advanceQuadraticModel)
  PrimalDual d_;
  double gap_along_[3] = {};  ///< mean sᵀz along d_: coefficients of 1, α, α²
  PrimalDual base_;  ///< the iterate a line search steps from

  // The best iterate of this attempt (by its largest KKT measure).
  double best_merit_ = 0, best_primal_ = 0;
  int best_iteration_ = 0;  ///< the iteration that last made progress
  double progress_merit_ = 0;  ///< its merit
  int short_steps_ = 0;        ///< steps shorter than kShortStep in a row
  bool polished_early_ = false;  ///< this attempt has polished after short steps
  bool quick_polish_ = false;    ///< the polish after short steps: without its damped Newton fallback
  int polish_budget_ = 0;        ///< factorisations the current polishActiveSet may still spend
  PrimalDual best_;
  PrimalDual best_before_polish_;  ///< best_ while a polish after short steps tries to certify

  // Infeasibility.
  Vector6d certificate_ = Vector6d::Zero();
  VectorXd phase1_x_;  ///< phase 1's answer (scaled), for the restart after it

  bool central_start_ = false;  ///< this solve's cold attempt started from centralStart

  // Active-set polish: the shared one's dense system, sized at setup.
  ActiveSetPolish polish_;
  ActiveSetGuess polish_guess_;
  PolishPoint polish_start_, polish_result_;  ///< base_, and a polished point, in the program's units
  bool polished_ = false;  ///< this solve's answer was polished; base_ holds the interior point
  /// polish_all's last resort: the primal-only polish ipopt uses, from base_'s forces.
  PrimalPolish primal_polish_;
  Solution primal_polished_;

  // Warm start: the previous answer in original units.
  bool has_previous_ = false;
  PrimalDual previous_;
};

}  // namespace forcedist::plugins::interior_point
