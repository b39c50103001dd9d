#pragma once
// The assembled Program as an Ipopt TNLP, in scaled variables x̃ = x / F
// (positions, e.g. a surface contact's CoP, stay in metres: x̃ = x). Rows are
// scaled like their variables; the wrench rows are w(x) / F, bilinear for
// surface contacts (then the objective's Hessian gains Σ λ_r ∇²w_r).
//
// Friction cones are written, by default, as the concave function
//     g(f) = μ fz − (fx² + fy²) / (μ fz) ≥ 0,  with the bound fz ≥ 0,
// which equals the exact cone on fz > 0. Unlike μ²fz² − fx² − fy² ≥ 0, its
// gradient never vanishes (∂g/∂fz ≥ μ) and stays bounded on the cone
// (|∂g/∂(fx,fy)| ≤ 2), so it does not report success at wrong points where an
// unloaded vertex or hand sits at the apex. Ipopt keeps fz strictly inside
// its bound (bound_relax_factor = 0), so g is always defined. Near the apex
// Ipopt's multipliers still depend on the direction from which fz → 0, so the
// solver certifies and polishes iterates itself (docs/formulation.md).
//
// A second exact form, g(f) = √2 μ fz − sqrt(fx² + fy² + μ² fz²) ≥ 0 (square
// it: μ²fz² ≥ fx² + fy², and g ≥ 0 forces fz ≥ 0), needs no bound and is
// smooth everywhere but at f = 0; the solver falls back to it when the
// quotient form does not certify.
#include <IpTNLP.hpp>

#include <functional>
#include <vector>

#include "forcedist/program.hpp"

namespace forcedist::plugins {

class IpoptProgram final : public Ipopt::TNLP {
 public:
  enum class Mode {
    optimize,     ///< the stack's objective subject to every constraint
    feasibility,  ///< min ½||A f − w||² over forces only: finds a certificate when infeasible
  };

  IpoptProgram(const Program& program, Mode mode);

  /// How each cone is written (both are exact; see the header comment).
  enum class ConeForm {
    quotient,  ///< μ fz − (fx² + fy²)/(μ fz) ≥ 0 with the bound fz ≥ 0
    norm,      ///< √2 μ fz − sqrt(fx² + fy² + μ² fz²) ≥ 0, no bound
  };
  ConeForm cone_form = ConeForm::quotient;
  /// ∇g of force j's cone function at f (scaled units).
  Vector3d coneGradient(const ForceBlock& force, const Vector3d& f) const;

  /// Sets the numbers of this instance: scale and starting point.
  void prepare(double scale, const VectorXd* warm_x, const VectorXd* warm_lambda,
               const VectorXd* warm_z);

  /// φ at the starting point set by prepare() (physical units; NaN on failure).
  double startObjective();

  /// Called with each iterate of the main (not restoration) phase with Ipopt's
  /// barrier parameter and its primal and dual infeasibility; returning true
  /// stops Ipopt there (finalize_solution then reports that iterate).
  std::function<bool(const double* x_scaled, double barrier, double inf_pr, double inf_du)> on_iterate;

  // Results of the last solve, scaled.
  Ipopt::SolverReturn status = Ipopt::INTERNAL_ERROR;
  VectorXd x, lambda, z_lower;

  /// x = variableScale(i) · x̃: F for forces, moments and auxiliaries, 1 for positions.
  double variableScale(int i) const { return is_length_[i] ? 1.0 : scale_; }
  /// Equality / inequality row k is divided by this: F for rows over forces, 1 for rows in metres.
  double equalityScale(int k) const { return eq_length_[k] ? 1.0 : scale_; }
  double inequalityScale(int k) const { return ineq_length_[k] ? 1.0 : scale_; }

  int numConstraints() const { return num_wrench_ + num_eq_ + num_ineq_ + num_cones_; }
  int wrenchRow() const { return 0; }
  int equalityRow() const { return num_wrench_; }
  int inequalityRow() const { return num_wrench_ + num_eq_; }
  int coneRow() const { return num_wrench_ + num_eq_ + num_ineq_; }
  /// The forces with a cone row, in row order (a friction pyramid's force has
  /// its facets among the inequality rows instead).
  const std::vector<int>& coneForces() const { return cone_forces_; }

  // --- Ipopt::TNLP ---
  bool get_nlp_info(Ipopt::Index& n, Ipopt::Index& m, Ipopt::Index& nnz_jac,
                    Ipopt::Index& nnz_hess, IndexStyleEnum& style) override;
  bool get_bounds_info(Ipopt::Index n, Ipopt::Number* x_l, Ipopt::Number* x_u, Ipopt::Index m,
                       Ipopt::Number* g_l, Ipopt::Number* g_u) override;
  bool get_starting_point(Ipopt::Index n, bool init_x, Ipopt::Number* x, bool init_z,
                          Ipopt::Number* z_l, Ipopt::Number* z_u, Ipopt::Index m,
                          bool init_lambda, Ipopt::Number* lambda) override;
  bool eval_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number& f) override;
  bool eval_grad_f(Ipopt::Index n, const Ipopt::Number* x, bool new_x,
                   Ipopt::Number* grad) override;
  bool eval_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
              Ipopt::Number* g) override;
  bool eval_jac_g(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Index m,
                  Ipopt::Index nele, Ipopt::Index* rows, Ipopt::Index* cols,
                  Ipopt::Number* values) override;
  bool eval_h(Ipopt::Index n, const Ipopt::Number* x, bool new_x, Ipopt::Number obj_factor,
              Ipopt::Index m, const Ipopt::Number* lambda, bool new_lambda, Ipopt::Index nele,
              Ipopt::Index* rows, Ipopt::Index* cols, Ipopt::Number* values) override;
  bool intermediate_callback(Ipopt::AlgorithmMode mode, Ipopt::Index iter, Ipopt::Number obj,
                             Ipopt::Number inf_pr, Ipopt::Number inf_du, Ipopt::Number mu,
                             Ipopt::Number d_norm, Ipopt::Number regularization,
                             Ipopt::Number alpha_du, Ipopt::Number alpha_pr, Ipopt::Index ls_trials,
                             const Ipopt::IpoptData* data,
                             Ipopt::IpoptCalculatedQuantities* cq) override;
  void finalize_solution(Ipopt::SolverReturn status, Ipopt::Index n, const Ipopt::Number* x,
                         const Ipopt::Number* z_l, const Ipopt::Number* z_u, Ipopt::Index m,
                         const Ipopt::Number* g, const Ipopt::Number* lambda,
                         Ipopt::Number obj_value, const Ipopt::IpoptData* data,
                         Ipopt::IpoptCalculatedQuantities* cq) override;

 private:
  bool coneValue(const ForceBlock& force, const double* f, double& value) const;
  Matrix3d coneHessian(const ForceBlock& force, const Vector3d& f) const;
  /// `hessian`: leave each term's Hessian blocks in workspace_ (eval_h scatters them).
  bool evalObjective(const Ipopt::Number* x, double* value, double* gradient, bool hessian);
  int hessianIndex(int row, int col) const;

  const Program& program_;
  Mode mode_;
  int n_ = 0;  // variables handed to Ipopt (all, or forces only)
  int num_wrench_ = 6, num_eq_ = 0, num_ineq_ = 0, num_cones_ = 0;
  int wrench_columns_ = 0;  // variables the wrench rows are written over
  std::vector<const LinearRow*> eq_rows_, ineq_rows_;
  std::vector<int> cone_forces_;
  std::vector<bool> is_length_, eq_length_, ineq_length_;  // rows in metres keep their scale
  double scale_ = 1;
  VectorXd start_x_, start_lambda_, start_z_;
  bool has_warm_multipliers_ = false;

  // Jacobian: wrench rows are dense over the force columns.
  int nnz_jac_ = 0;
  // Hessian: lower triangle, union of the terms' blocks and the cones' 3 × 3 blocks.
  std::vector<int> hess_rows_, hess_cols_;
  std::vector<std::vector<std::pair<int, int>>> hess_by_row_;  // per row, (col, index) sorted by col
  std::vector<std::vector<int>> term_targets_;  // per term, per TermHessian entry: its index, or -1 (upper triangle)
  Program::Workspace workspace_;
  void unscale(const Ipopt::Number* xs);  // x_full_ = physical x
  VectorXd x_full_, gradient_full_, x_ratio_;
  MatrixXd feasibility_hessian_;  // AᵀA over the forces (the least-violation problem's Hessian)
  Matrix6Xd wrench_jacobian_;
};

}  // namespace forcedist::plugins
