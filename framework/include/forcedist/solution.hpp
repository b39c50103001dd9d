#pragma once
#include <limits>
#include <string>
#include <vector>

#include "forcedist/program.hpp"

namespace forcedist {

enum class Status {
  optimal,          ///< KKT conditions certified to the solver's tolerance
  suboptimal,       ///< feasible but not proven optimal
  infeasible,       ///< no admissible forces; `certificate` proves it
  max_iterations,   ///< iteration or time budget exhausted; best iterate returned
  invalid_input,    ///< NaN/Inf in the wrench or a pose, or an invalid rotation
  numerical_error,  ///< the solver failed numerically
  not_applicable,   ///< this solver cannot take this program (see `reason`)
};
const char* toString(Status status);
/// True for statuses whose forces satisfy the constraints.
inline bool isFeasible(Status s) { return s == Status::optimal || s == Status::suboptimal; }

/// What a contact is doing in an instance (ContactSwitching): off carries
/// nothing, ramping carries at most its normal_force_limit, on is unbounded
/// by the switching (contacts that are not switchable are always on).
enum class ContactPhase { off, ramping, on, managed };
const char* toString(ContactPhase phase);

/// Per-contact output, in the contact's own frame.
struct ContactResult {
  Vector3d force = Vector3d::Zero();   ///< net force, N
  Vector3d moment = Vector3d::Zero();  ///< net moment about the contact origin, N·m
  Vector2d cop = Vector2d::Zero();     ///< centre of pressure, local x, y, m (NaN when unloaded)
  /// Signed distance from the CoP to the nearest polygon edge, m, positive
  /// inside (NaN when unloaded or not a polygon).
  double cop_margin = 0;
  double normal_force = 0;             ///< Σ fz, N
  std::vector<Vector3d> point_forces;  ///< one per force point, in vertex order, N
  ContactPhase phase = ContactPhase::on;
  /// Upper bound on normal_force the switching imposed, N (∞ unless ramping, 0 when off).
  double normal_force_limit = std::numeric_limits<double>::infinity();
};

/// Everything a solve produces. Preallocated by makeSolution(); solving only
/// writes numbers into it.
struct Solution {
  Status status = Status::numerical_error;
  const char* reason = "";  ///< static text: why not optimal (never allocated)
  double objective = 0;
  int iterations = 0;
  double solve_us = 0;          ///< wall time of the solver call, µs
  /// ||A x − w||∞ relative: force rows in units of Program::forceScale() F,
  /// moment rows in units of F × Program::lever().
  double wrench_residual = 0;
  /// The desired wrench minus the contacts' (force, world, N; moment about the
  /// desired wrench's reference point, N·m): zero but for rounding unless a
  /// term made the wrench soft (wrench_tracking).
  Vector6d unmet_wrench = Vector6d::Zero();

  VectorXd x;                   ///< primal variables (Program layout)
  Vector6d wrench_dual = Vector6d::Zero();  ///< multipliers of A x = w
  VectorXd equality_dual;       ///< multipliers of E x = e
  VectorXd inequality_dual;     ///< multipliers of G x ≤ h (≥ 0)
  VectorXd cone_dual;           ///< 3 per force, in the dual cone (contact frame)

  /// For `infeasible`: y with yᵀw < inf over admissible forces of yᵀA f (force rows
  /// first, then moments about Program::momentPoint()).
  Vector6d certificate = Vector6d::Zero();
  bool has_certificate = false;

  std::vector<ContactResult> contacts;
  /// With a robot: the actuated joints' torques that realise the forces,
  /// τ_a = S_a (τ̃ − J_cᵀ f_c), Robot::jointNames() order (N·m or N).
  VectorXd joint_torques;

  /// For an `infeasible` instance of a stack with an infeasibility policy
  /// (`infeasibility:`): the answer the policy gives beside the certificate.
  struct Fallback {
    const char* policy = "";  ///< "hold_last" or "least_violation"; empty: no fallback for this instance
    std::vector<ContactResult> contacts;
    Vector6d unmet_wrench = Vector6d::Zero();  ///< as Solution::unmet_wrench, for the fallback's forces
    VectorXd joint_torques;
  } fallback;
};

Solution makeSolution(const Program& program);

/// The desired wrench minus what the contact forces in x produce (force,
/// world; moment about the desired wrench's reference point). No allocation.
Vector6d unmetWrench(const Program& program, const VectorXd& x);

/// Fills contacts[] and wrench_residual from x (framework post-processing,
/// identical for every solver). No allocation.
void computeContactResults(const Program& program, Solution& solution);

}  // namespace forcedist
