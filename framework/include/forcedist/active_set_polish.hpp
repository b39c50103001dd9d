#pragma once
// The active-set polish both built-in solvers end with (as OSQP polishes its
// ADMM answers): from a near-optimal point and a guess of which constraints
// hold with equality at the optimum, Newton on the KKT conditions of that
// guess,
//
//   ∇φ(x) + Aᵀy + Σ_active g_lᵀ z_l − Σ_j s_j = 0,   A x = b,   g_l x = h_l (active rows),
//   an unloaded force:            f_j = 0,            s_j free (3 unknowns),
//   a force on its cone's surface: μ f_z = ||f_xy||,  s_j = π_j n_j, π_j ≥ 0 (SurfaceMultiplier),
//   a free force:                 s_j = 0,
//
// where A x = b is the wrench balance and the terms' equalities, and s_j is
// the cone's multiplier in the force's frame (Solution::cone_dual). A result
// contradicts its guess where a free force leaves its cone, π_j < 0, an
// unloaded force's s_j leaves the dual cone, a free row is violated or an
// active row's z_l < 0: flipContradicted() corrects the guess and the caller
// solves again. Which result to keep is the caller's decision (its own KKT
// measures, or certificates.hpp's).
//
// The system is solved in units where the load is 1 and φ is O(1)
// (PolishScale), by Newton's chord variant (the Jacobian of the start,
// factored again only where a step gains too little) or by Newton's method
// itself, its steps halved where they do not reduce the residual
// (PolishSettings). A quadratic φ is evaluated once (its Hessian is
// constant); any other smooth φ at every step. Sized by setup(); solve()
// allocates nothing and throws nothing.
#include <cstdint>
#include <limits>
#include <vector>

#include "forcedist/program.hpp"
#include "forcedist/solution.hpp"

namespace forcedist {

/// What a force does at the optimum the polish solves for.
enum class ConeGuess : unsigned char { free, unloaded, on_surface };

/// A guess of the active set: per force of Program::forces() (a friction
/// pyramid's force stays free: its facets are rows), per inequality row.
struct ActiveSetGuess {
  std::vector<ConeGuess> force;
  std::vector<unsigned char> row_active;
  std::vector<unsigned char> flips;  ///< per force: how often flipContradicted changed it
  /// Every force free, every row free, no flips (sized once; no allocation after).
  void reset(const Program& program);
};

/// The active set x suggests: forces within eps (N) of their apex or of
/// their cone's surface, rows within eps of tight.
void guessActiveSet(const Program& program, const VectorXd& x, double eps, ActiveSetGuess& guess);

/// A primal-dual point in the program's units and Solution's conventions.
struct PolishPoint {
  VectorXd x;
  Vector6d wrench_dual = Vector6d::Zero();
  VectorXd equality_dual, inequality_dual, cone_dual;
  void resize(const Program& program);
  void from(const Solution& solution);
  void to(Solution& solution) const;
};

/// The units the polish's system is solved in: x = force · x̃, φ̃ = objective · φ.
struct PolishScale {
  double force = 1, objective = 1;
};

/// How a surface force's multiplier is written: s_j = π n with n = (−f_xy/||f_xy||, μ)
/// the surface's normal (π stays bounded as f_j nears the apex: for starts
/// there), or s_j = γ (−f_x, −f_y, μ² f_z) (bilinear in γ and f_j: fewer chord
/// steps from a start inside the cone, as an interior point's iterate is).
enum class SurfaceMultiplier : unsigned char { per_unit_normal, per_force };

struct PolishSettings {
  SurfaceMultiplier surface_multiplier = SurfaceMultiplier::per_unit_normal;
  int newton_steps = 6;  ///< per solve()
  /// The Jacobian is factored again where a step reduced the residual by less
  /// than this factor (0: every step, Newton's method itself).
  double chord_refactor = 0.5;
  /// Halvings of a step that does not reduce the residual (0: full steps
  /// always; from a start inside the cones they are).
  int step_halvings = 0;
  /// A solve has converged at this residual, relative to its unknowns (scaled units).
  double converged = 1e-15;
  /// Added to the Jacobian's diagonal (not to the fixed point, which stays an
  /// exact KKT point): the optimum need not be unique (ankle effort has a line of optima).
  double regularization = 1e-9;
  /// A guess is contradicted when its constraint is violated by more than this (relative).
  double contradiction = 1e-12;
  /// A surface force this small (relative to the load) is at its apex, where
  /// the surface is not smooth: it is unloaded.
  double apex = 1e-9;
  /// A solve whose residual() ends above this, or that fails (a full step
  /// where φ cannot be evaluated), is repeated from its start by
  /// Newton itself (a Jacobian every step), up to fallback_newton_steps steps
  /// each halved up to fallback_halvings times: a guess far from the start,
  /// or a surface that curves sharply, defeats the cheaper steps. 0: no fallback.
  double fallback_above = 0;
  int fallback_newton_steps = 30, fallback_halvings = 20;
  /// Damped steps stop after stall_steps in a row each leave more than
  /// stall_ratio of the residual: a guess whose system is singular or has no
  /// solution creeps at a fixed fraction of a step (1/8 … 1/4096) or
  /// converges linearly, and the remaining steps would each cost a
  /// factorisation for nothing (0: never stop early).
  int stall_steps = 3;
  double stall_ratio = 0.99;
};

class ActiveSetPolish {
 public:
  /// Sizes the dense system for `program`; beyond max_unknowns unknowns the
  /// polish is off (enabled() false): the system is dense, O(unknowns²) bytes.
  void setup(const Program& program, int max_unknowns, PolishSettings settings = {});
  bool enabled() const { return enabled_; }

  /// The scale setup's program suggests: its force scale, and φ's largest
  /// curvature at x (or its gradient where φ is linear).
  PolishScale suggestScale(const VectorXd& x) noexcept;

  /// Newton on `guess`'s KKT conditions from `start`; `out` receives the
  /// result (multipliers of constraints the guess leaves free are zero).
  /// False when φ cannot be evaluated or the system cannot be factored.
  /// `fallback` false: without the damped Newton fallback (a quick try).
  /// `max_factorizations`: the steps end where they would factor the
  /// Jacobian once more (a caller's budget; the result is as far as they got).
  bool solve(const ActiveSetGuess& guess, const PolishPoint& start, PolishScale scale, PolishPoint& out,
             bool fallback = true, int max_factorizations = std::numeric_limits<int>::max()) noexcept;
  /// The last solve's largest KKT residual in the scaled units (load 1, φ
  /// O(1)), stationarity relative to φ's gradient (at least 1).
  double residual() const { return residual_; }
  /// The Jacobians the last solve factored (its cost: one dense LU each).
  int factorizations() const { return factorizations_; }
  /// Flips every guess the last solve's result contradicts; false when none.
  /// A free force leaving its cone goes to its surface, the second time (or
  /// when it left below the apex) unloaded; a surface force with π < 0
  /// becomes free, the second time unloaded; one at its apex, unloaded; an
  /// unloaded force whose multiplier leaves the dual cone goes to its
  /// surface; a free row beyond its bound becomes active, an active one with
  /// a negative multiplier free. `worst_only`: only the largest violated
  /// constraint, else the largest wrong-signed multiplier (a caller's
  /// rounds that cycle take one change at a time).
  bool flipContradicted(ActiveSetGuess& guess, const PolishPoint& result, bool worst_only = false) const noexcept;
  /// After a solve that did not converge: gives up the guessed constraint
  /// with the largest residual, or, where the wrench's or an equality's is
  /// larger, the one with the largest multiplier (a surface force goes to its
  /// apex, an unloaded force becomes free, an active row is released); false
  /// when nothing is guessed.
  bool relaxWorst(ActiveSetGuess& guess) const noexcept;

 private:
  int layOut(const ActiveSetGuess& guess) noexcept;
  void startUnknowns(const ActiveSetGuess& guess, const PolishPoint& start) noexcept;
  template <class Visit>
  void forEachContradiction(const ActiveSetGuess& guess, const PolishPoint& result, Visit&& visit) const noexcept;
  void seedOffApex(Eigen::Ref<Vector3d> f, const Vector3d& multiplier, double mu) const noexcept;
  bool newton(const ActiveSetGuess& guess, int steps, double chord_refactor, int halvings) noexcept;
  bool evalObjective(bool with_hessian) noexcept;
  bool evalObjectiveAt(const VectorXd& x, bool with_hessian) noexcept;
  void indexHessian() noexcept;
  void assemble(const ActiveSetGuess& guess, bool factor) noexcept;
  bool dampedStep(const ActiveSetGuess& guess, double residual, int halvings) noexcept;
  void addCones(const ActiveSetGuess& guess, bool factor) noexcept;
  void exportResult(const ActiveSetGuess& guess, PolishPoint& out) const noexcept;
  Vector3d surfaceMultiplierDirection(const Vector3d& f, double mu) const noexcept;

  const Program* program_ = nullptr;
  PolishSettings settings_;
  bool enabled_ = false, quadratic_ = true;
  int n_ = 0, m_ = 0, max_unknowns_ = 0, unknowns_ = 0;
  PolishScale scale_;
  int factorizations_ = 0, max_factorizations_ = 0;
  double b_norm_ = 1, residual_ = 0, gradient_scale_ = 1;  ///< gradient_scale_: max |∇φ̃| at the last assembly
  Program::Workspace workspace_;
  VectorXd gradient_, gradient_start_, x_start_, x_original_;  ///< original units
  MatrixXd hessian_;                                            ///< original units
  std::vector<int> hessian_rows_, hessian_column_start_;        ///< a quadratic φ's non-zeros by column
  std::uint64_t evaluated_instance_ = ~std::uint64_t{0};        ///< the instance φ was evaluated at x_start_ for
  MatrixXd jacobian_;
  VectorXd residual_vector_, unknowns_vector_, step_, backup_;
  std::vector<int> pivots_;
  std::vector<int> row_unknown_, force_unknown_;  ///< where a row's z, a force's s_j or π_j is (−1: none)
};

}  // namespace forcedist
