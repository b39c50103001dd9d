#pragma once
// Independent certificates for a Solution of the convex program (Program.hpp):
//   ∇φ(x) + Aᵀy + Eᵀν + Gᵀz − Σ_j P_jᵀ s_j = 0,  z ≥ 0,  s_j ∈ K_j*,
// (for a program with bilinear wrench rows, A is their Jacobian at x: the
// first-order conditions of a local optimum),
//   A x = w, E x = e, G x ≤ h, x_j ∈ K_j,  zᵀ(h − Gx) = 0,  s_jᵀ x_j = 0,
// with K_j = {||(fx, fy)|| ≤ μ fz} and its dual K_j* = {μ ||(sx, sy)|| ≤ sz}.
#include "forcedist/program.hpp"
#include "forcedist/solution.hpp"

namespace forcedist {

/// Each residual is relative (see docs/formulation.md for the scalings).
struct KktResiduals {
  double primal = 0;           ///< wrench, equality and inequality violation
  double cone = 0;             ///< friction-cone violation
  double stationarity = 0;     ///< gradient of the Lagrangian
  double dual_feasibility = 0; ///< z ≥ 0 and s ∈ K*
  double complementarity = 0;
  double max() const;
};

/// Uses solution.x and its duals. No allocation beyond `workspace`/`scratch`.
KktResiduals kktResiduals(const Program& program, const Solution& solution,
                          Program::Workspace& workspace, VectorXd& scratch_gradient);

/// Recovers multipliers for solution.x from stationarity, given which
/// constraints are active: a force with ||f|| ≤ tol·F is at the cone's apex
/// (its dual is whatever the rest leaves, and must lie in K*), one within tol·F
/// of the cone surface carries a dual along the surface normal, an inequality
/// within tol·F of its bound may carry z ≥ 0, everything else carries none.
/// F is `force_scale` (N). Linear least squares, so the duals are as well
/// conditioned as the 6 wrench rows; the result still has to pass
/// kktResiduals(). Setup-time code: allocates.
void recoverMultipliers(const Program& program, Solution& solution, double force_scale,
                        double tol = 1e-6);

/// inf over admissible contact forces f of yᵀA f, minus yᵀw (A, w as in
/// Program::wrenchMap/wrenchTarget). Positive means y proves the wrench infeasible.
/// Term constraints are ignored (they only tie auxiliaries, always satisfiable).
/// Allocates nothing.
double infeasibilityMargin(const Program& program, const Vector6d& y);
/// The same, and a supergradient of the margin at y (it is concave in y).
/// Where the margin is −∞ (y asks a contact without an upper normal-force
/// bound to pull), the supergradient of that contact's cheapest cost per
/// unit normal force instead, which must rise for the margin to be finite.
/// Zero for a program with a wrench slack. Allocates nothing.
double infeasibilityMargin(const Program& program, const Vector6d& y, Vector6d& supergradient);

/// A certificate y (force rows, then moment rows about Program::momentPoint(),
/// as solvers give it and infeasibilityMargin takes it) re-expressed for
/// moments about `point`, unit length: y' = (y_f + y_m × (point − momentPoint), y_m)
/// normalised, so that y'ᵀ(A' f − w') = yᵀ(A f − w) / ||·|| for every f, with
/// A', w' the wrench map and the wrench about `point`. What users are given:
/// about the wrench's own reference point, it checks against the wrench as they wrote it.
Vector6d certificateAbout(const Program& program, const Vector6d& y, const Vector3d& point);
/// infeasibilityMargin for a certificate given about `point` (as forcedist's
/// outputs give it, about the wrench's reference point); the sign is what proves.
double infeasibilityMarginAbout(const Program& program, const Vector6d& y_about_point, const Vector3d& point);

/// The cause of an infeasibility in words, for a program whose certificate is
/// y: pulling (the mean contact normal is a certificate), shear beyond
/// friction (y without its moment part still is one), the normal-force
/// bounds, or else a moment the contacts cannot produce (for coplanar
/// contacts: the ZMP outside the support polygon). Static text; no allocation.
const char* infeasibilityCause(const Program& program, const Vector6d& y);

}  // namespace forcedist
