#pragma once
// What an attempt solves, and the rules of the iteration that follow from it.
//
// The stack's objective φ is either quadratic (a constant Hessian, summed once
// at setup: a step follows φ's quadratic model exactly, no line search) or
// smooth and non-linear (its Hessian evaluated at every iterate, steps checked
// by a line search). Phase 1 solves another problem over the same cones and
// rows: the least-violation problem, min ½‖r‖² with the wrench rows
// A x − r = b (r = y at its optimum), which has no objective of the stack; its
// step rules follow the stack's kind, since its iterates become the stack's
// start (InteriorPointSolver's restart attempt). So four models, named below;
// each rule is asked of the attempt's model where it acts.
namespace forcedist::plugins::interior_point {

struct ProblemModel {
  bool stack_objective;  ///< false: phase 1's least-violation problem
  bool quadratic;        ///< the stack's φ has a constant Hessian

  // What the problem is (residuals.cpp, newton_system.cpp, objective_model.cpp).
  /// φ enters the gradient, the Hessian blocks and the measures.
  bool hasObjective() const { return stack_objective; }
  /// The wrench rows carry phase 1's residual r = y (A x − y = b) and its identity block.
  bool wrenchRowsRelaxed() const { return !stack_objective; }
  /// φ's Hessian is evaluated at each iterate (not only at setup).
  bool evaluatesHessian() const { return !quadratic; }

  // How an iterate moves (iteration.cpp).
  /// After a step, φ and its gradient follow from the quadratic model (no evaluation).
  bool followsQuadraticModel() const { return stack_objective && quadratic; }
  /// A step is checked by a line search on the KKT residual.
  bool searchesLine() const { return stack_objective && !quadratic; }
  /// The last step may go to 1 − √μ of the boundary instead of step_fraction.
  bool nearBoundarySteps() const { return quadratic; }
  /// The final affine step and an all-but-full first affine step skip the corrector.
  bool affineShortcuts() const { return stack_objective && quadratic; }
  /// σ is raised while the stationarity residual lags the barrier (φ's Hessian moves).
  bool lagCentring() const { return stack_objective && !quadratic; }
  /// No step may grow the gap (quadratic stacks: such steps can alternate forever).
  bool gapGuard() const { return quadratic; }

  // When an attempt ends (iteration.cpp, interior_point_solver.cpp).
  /// Optimal also within kNonQuadraticToleranceFactor of the tolerance.
  bool relaxedOptimality() const { return stack_objective && !quadratic; }
  /// Every iterate is tried as an infeasibility certificate (not only primal-infeasible ones).
  bool searchesCertificate() const { return !stack_objective; }
  /// A stalled primal residual may end the attempt early (phase 1 then certifies).
  bool mayBail() const { return stack_objective; }
  /// A stalled cold attempt goes on to phase 1 (its forces restart φ).
  bool stallGoesToPhaseOne() const { return !quadratic; }
  /// The active-set polish applies (a constant Hessian).
  bool polishes() const { return stack_objective && quadratic; }

  // Where an attempt starts (starting_points.cpp).
  /// Start from φ's curvature alone and with the forces inside their cones.
  bool startsInsideCones() const { return stack_objective && !quadratic; }
  /// A cold start from φ's equality-constrained minimiser put on the central
  /// path (a constant Hessian: the minimiser is one solve).
  bool centralStart() const { return stack_objective && quadratic; }
};

inline constexpr ProblemModel kQuadraticObjective{true, true};
inline constexpr ProblemModel kNonlinearObjective{true, false};
inline constexpr ProblemModel kPhaseOneOfQuadratic{false, true};
inline constexpr ProblemModel kPhaseOneOfNonlinear{false, false};

}  // namespace forcedist::plugins::interior_point
