#include "ipopt_program.hpp"

#include <IpDenseVector.hpp>
#include <IpIpoptData.hpp>
#include <IpIteratesVector.hpp>

#include <algorithm>
#include <cmath>

namespace forcedist::plugins {
using Ipopt::Index;
using Ipopt::Number;

namespace {
constexpr double kInfinity = 1e19;  // Ipopt's default nlp_{lower,upper}_bound_inf
}

IpoptProgram::IpoptProgram(const Program& program, Mode mode)
    : program_(program), mode_(mode), workspace_(program.makeWorkspace()) {
  const bool optimize = mode == Mode::optimize;
  n_ = optimize ? program.numVariables() : program.numForceVariables();
  num_wrench_ = optimize ? 6 : 0;
  for (const LinearRow& row : program.equalities())
    if (optimize) eq_rows_.push_back(&row);
  for (const LinearRow& row : program.inequalities())
    if (optimize || !row.from_term) ineq_rows_.push_back(&row);
  for (int i = 0; i < program.numVariables(); ++i) is_length_.push_back(program.isLengthVariable(i));
  // A row is in metres when its variables are (a CoP inside its polygon); mixed rows would have no scale.
  auto rowInMetres = [&](const LinearRow& row) {
    bool metres = !row.indices.empty() && is_length_[row.indices.front()];
    for (int i : row.indices)
      if (is_length_[i] != metres)
        throw std::invalid_argument("row '" + row.origin + "' mixes positions with forces; Ipopt cannot scale it");
    return metres;
  };
  for (const LinearRow* row : eq_rows_) eq_length_.push_back(rowInMetres(*row));
  for (const LinearRow* row : ineq_rows_) ineq_length_.push_back(rowInMetres(*row));
  num_eq_ = static_cast<int>(eq_rows_.size());
  num_ineq_ = static_cast<int>(ineq_rows_.size());
  for (int j = 0; j < program.numForces(); ++j)
    if (program.forces()[j].cone) cone_forces_.push_back(j);
  num_cones_ = static_cast<int>(cone_forces_.size());

  // The wrench rows' columns: the forces, and in optimize mode also the
  // auxiliaries (a wrench slack's are not zero).
  wrench_columns_ = optimize ? program.numVariables() : program.numForceVariables();
  nnz_jac_ = num_wrench_ * wrench_columns_ + 3 * num_cones_;
  for (const LinearRow* row : eq_rows_) nnz_jac_ += static_cast<int>(row->indices.size());
  for (const LinearRow* row : ineq_rows_) nnz_jac_ += static_cast<int>(row->indices.size());

  hess_by_row_.assign(static_cast<size_t>(n_), {});
  auto addEntry = [&](int r, int c) {
    if (r < c) std::swap(r, c);
    if (hessianIndex(r, c) >= 0) return;
    std::vector<std::pair<int, int>>& row = hess_by_row_[static_cast<size_t>(r)];
    row.insert(std::lower_bound(row.begin(), row.end(), std::make_pair(c, -1)),
               {c, static_cast<int>(hess_rows_.size())});
    hess_rows_.push_back(r);
    hess_cols_.push_back(c);
  };
  if (optimize) {
    // Each term's blocks (TermHessian): where each stored entry of the lower triangle goes.
    term_targets_.resize(program.terms().size());
    for (size_t k = 0; k < program.terms().size(); ++k) {
      const std::vector<int>& idx = program.termIndices(static_cast<int>(k));
      const TermHessian& local = workspace_.local_hessian[k];
      term_targets_[k].assign(static_cast<size_t>(local.storageSize()), -1);
      for (const TermHessian::Range& range : local.ranges())
        for (int j = 0; j < range.size; ++j)
          for (int i = 0; i < range.size; ++i) {
            const int r = idx[static_cast<size_t>(range.offset + i)], c = idx[static_cast<size_t>(range.offset + j)];
            if (r < c) continue;  // its mirror (j, i) is the lower-triangle entry
            addEntry(r, c);
            term_targets_[k][static_cast<size_t>(range.storage + j * range.size + i)] = hessianIndex(r, c);
          }
    }
  } else {
    for (int r = 0; r < n_; ++r)
      for (int c = 0; c <= r; ++c) addEntry(r, c);
  }
  for (int j : cone_forces_)
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c <= r; ++c) addEntry(program.forces()[j].offset + r, program.forces()[j].offset + c);
  if (optimize)
    for (const BilinearEntry& e : program.bilinearWrench()) addEntry(e.i, e.j);
  wrench_jacobian_ = Matrix6Xd::Zero(6, program.numVariables());
  x_ratio_ = VectorXd::Zero(wrench_columns_);

  x = VectorXd::Zero(n_);
  lambda = VectorXd::Zero(numConstraints());
  z_lower = VectorXd::Zero(n_);
  x_full_ = VectorXd::Zero(program.numVariables());
  gradient_full_ = VectorXd::Zero(program.numVariables());
  if (!optimize) feasibility_hessian_ = MatrixXd::Zero(n_, n_);  // as dense as its structure
}

void IpoptProgram::prepare(double scale, const VectorXd* warm_x, const VectorXd* warm_lambda,
                           const VectorXd* warm_z) {
  scale_ = scale;
  if (warm_x) {
    start_x_ = warm_x->head(n_);
    for (int i = 0; i < n_; ++i) start_x_[i] /= variableScale(i);
  } else {
    // Cold start: every force vertical and equal, carrying the net normal load;
    // contact extras where the contact model says (a CoP at the polygon's centroid).
    start_x_ = VectorXd::Zero(n_);
    for (int i = 0; i < n_; ++i) start_x_[i] = program_.startValue(i) / variableScale(i);
    const double share = 1.0 / std::max(1, program_.numForces());
    for (const ForceBlock& force : program_.forces()) start_x_[force.offset + 2] = share;
  }
  for (int j : cone_forces_)
    start_x_[program_.forces()[j].offset + 2] = std::max(start_x_[program_.forces()[j].offset + 2], 1e-8);
  has_warm_multipliers_ = warm_lambda && warm_z;
  if (has_warm_multipliers_) {
    start_lambda_ = *warm_lambda;
    start_z_ = *warm_z;
  }
}

double IpoptProgram::startObjective() {
  double value = 0;
  if (!evalObjective(start_x_.data(), &value, nullptr, false)) return std::nan("");
  return value * scale_ * scale_;
}

bool IpoptProgram::get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_hess,
                                IndexStyleEnum& style) {
  n = n_;
  m = numConstraints();
  nnz_jac = nnz_jac_;
  nnz_hess = static_cast<Index>(hess_rows_.size());
  style = C_STYLE;
  return true;
}

bool IpoptProgram::get_bounds_info(Index n, Number* x_l, Number* x_u, Index, Number* g_l,
                                   Number* g_u) {
  for (Index i = 0; i < n; ++i) {
    x_l[i] = -kInfinity;
    x_u[i] = kInfinity;
  }
  if (cone_form == ConeForm::quotient)
    for (int j : cone_forces_) x_l[program_.forces()[j].offset + 2] = 0.0;
  const Vector6d& w = program_.wrenchTarget();
  for (int r = 0; r < num_wrench_; ++r) g_l[wrenchRow() + r] = g_u[wrenchRow() + r] = w[r] / scale_;
  for (int k = 0; k < num_eq_; ++k)
    g_l[equalityRow() + k] = g_u[equalityRow() + k] = eq_rows_[k]->rhs / equalityScale(k);
  for (int k = 0; k < num_ineq_; ++k) {
    g_l[inequalityRow() + k] = -kInfinity;
    g_u[inequalityRow() + k] = ineq_rows_[k]->rhs / inequalityScale(k);
  }
  for (int j = 0; j < num_cones_; ++j) {
    g_l[coneRow() + j] = 0.0;
    g_u[coneRow() + j] = kInfinity;
  }
  return true;
}

bool IpoptProgram::get_starting_point(Index n, bool init_x, Number* x0, bool init_z,
                                      Number* z_l, Number* z_u, Index m, bool init_lambda,
                                      Number* lambda0) {
  if (init_x)
    for (Index i = 0; i < n; ++i) x0[i] = start_x_[i];
  if (init_z || init_lambda) {
    if (!has_warm_multipliers_) return false;
    if (init_z)
      for (Index i = 0; i < n; ++i) {
        z_l[i] = start_z_[i];
        z_u[i] = 0.0;
      }
    if (init_lambda)
      for (Index i = 0; i < m; ++i) lambda0[i] = start_lambda_[i];
  }
  return true;
}

bool IpoptProgram::evalObjective(const Number* xs, double* value, double* gradient, bool hessian) {
  if (mode_ == Mode::feasibility) {  // (its Hessian AᵀA is constant: eval_h writes it)
    const Eigen::Map<const VectorXd> xf(xs, n_);
    const auto A = program_.wrenchMap().leftCols(n_);
    const Vector6d r = A * xf - program_.wrenchTarget() / scale_;
    if (value) *value = 0.5 * r.squaredNorm();
    if (gradient) Eigen::Map<VectorXd>(gradient, n_) = A.transpose() * r;
    return true;
  }
  // φ̃(x̃) = φ(S x̃) / F² with S = diag(variableScale): ∇φ̃ = S ∇φ / F² and
  // ∇²φ̃ = S ∇²φ S / F² (= ∇φ / F and ∇²φ when every variable is a force).
  unscale(xs);
  double phi = 0;
  if (!program_.evalObjective(x_full_, workspace_, phi, gradient ? &gradient_full_ : nullptr, nullptr, hessian))
    return false;
  if (value) *value = phi / (scale_ * scale_);
  if (gradient)
    for (int i = 0; i < n_; ++i) gradient[i] = gradient_full_[i] / scale_ * (variableScale(i) / scale_);
  return true;
}

void IpoptProgram::unscale(const Number* xs) {
  for (int i = 0; i < n_; ++i) x_full_[i] = variableScale(i) * xs[i];
}

bool IpoptProgram::eval_f(Index, const Number* xs, bool, Number& f) {
  return evalObjective(xs, &f, nullptr, false);
}

bool IpoptProgram::eval_grad_f(Index, const Number* xs, bool, Number* grad) {
  return evalObjective(xs, nullptr, grad, false);
}

bool IpoptProgram::eval_g(Index, const Number* xs, bool, Index, Number* g) {
  if (num_wrench_) {
    // w(x)/F = A (S/F) x̃ + B(S x̃)/F; S/F is exactly 1 on forces, so convex programs see A x̃.
    const int nf = wrench_columns_;
    for (int i = 0; i < nf; ++i) x_ratio_[i] = xs[i] * (variableScale(i) / scale_);
    Vector6d aw = program_.wrenchMap().leftCols(nf) * x_ratio_;
    if (!program_.bilinearWrench().empty()) {
      unscale(xs);
      for (const BilinearEntry& e : program_.bilinearWrench())
        aw[e.row] += e.coefficient * x_full_[e.i] * x_full_[e.j] / scale_;
    }
    for (int r = 0; r < 6; ++r) g[wrenchRow() + r] = aw[r];
  }
  auto row_value = [&](const LinearRow& row) {
    double v = 0;
    for (size_t k = 0; k < row.indices.size(); ++k) v += row.coefficients[k] * xs[row.indices[k]];
    return v;
  };
  for (int k = 0; k < num_eq_; ++k) g[equalityRow() + k] = row_value(*eq_rows_[k]);
  for (int k = 0; k < num_ineq_; ++k) g[inequalityRow() + k] = row_value(*ineq_rows_[k]);
  for (int j = 0; j < num_cones_; ++j) {
    const ForceBlock& force = program_.forces()[cone_forces_[j]];
    double value = 0;
    if (!coneValue(force, xs + force.offset, value)) return false;  // Ipopt shortens the step
    g[coneRow() + j] = value;
  }
  return true;
}

bool IpoptProgram::eval_jac_g(Index, const Number* xs, bool, Index, Index, Index* rows,
                              Index* cols, Number* values) {
  const int nf = wrench_columns_;
  int k = 0;
  if (!values) {
    for (int r = 0; r < num_wrench_; ++r)
      for (int c = 0; c < nf; ++c, ++k) rows[k] = wrenchRow() + r, cols[k] = c;
    for (int e = 0; e < num_eq_; ++e)
      for (int i : eq_rows_[e]->indices) rows[k] = equalityRow() + e, cols[k++] = i;
    for (int e = 0; e < num_ineq_; ++e)
      for (int i : ineq_rows_[e]->indices) rows[k] = inequalityRow() + e, cols[k++] = i;
    for (int j = 0; j < num_cones_; ++j)
      for (int a = 0; a < 3; ++a) rows[k] = coneRow() + j, cols[k++] = program_.forces()[cone_forces_[j]].offset + a;
    return true;
  }
  if (num_wrench_) {
    // J of w(x)/F in x̃: (A + ∂B/∂x) S / F.
    unscale(xs);
    wrench_jacobian_ = program_.wrenchMap();
    for (const BilinearEntry& e : program_.bilinearWrench()) {
      wrench_jacobian_(e.row, e.i) += e.coefficient * x_full_[e.j];
      wrench_jacobian_(e.row, e.j) += e.coefficient * x_full_[e.i];
    }
    for (int r = 0; r < num_wrench_; ++r)
      for (int c = 0; c < nf; ++c) values[k++] = wrench_jacobian_(r, c) * (variableScale(c) / scale_);
  }
  for (int e = 0; e < num_eq_; ++e)
    for (double a : eq_rows_[e]->coefficients) values[k++] = a;
  for (int e = 0; e < num_ineq_; ++e)
    for (double a : ineq_rows_[e]->coefficients) values[k++] = a;
  for (int j = 0; j < num_cones_; ++j) {
    const ForceBlock& force = program_.forces()[cone_forces_[j]];
    const Vector3d dg = coneGradient(force, Vector3d(xs[force.offset], xs[force.offset + 1], xs[force.offset + 2]));
    if (!dg.allFinite()) return false;
    for (int a = 0; a < 3; ++a) values[k++] = dg[a];
  }
  return true;
}

bool IpoptProgram::eval_h(Index, const Number* xs, bool, Number obj_factor, Index,
                          const Number* lambda_in, bool, Index nele, Index* rows, Index* cols,
                          Number* values) {
  if (!values) {
    for (Index k = 0; k < nele; ++k) rows[k] = hess_rows_[k], cols[k] = hess_cols_[k];
    return true;
  }
  for (Index k = 0; k < nele; ++k) values[k] = 0.0;
  if (!evalObjective(xs, nullptr, nullptr, true)) return false;
  if (mode_ == Mode::feasibility) {
    const auto A = program_.wrenchMap().leftCols(n_);
    feasibility_hessian_.noalias() = A.transpose() * A;
    for (Index k = 0; k < nele; ++k) values[k] = obj_factor * feasibility_hessian_(hess_rows_[k], hess_cols_[k]);
  } else {
    for (size_t t = 0; t < term_targets_.size(); ++t) {
      const double w = obj_factor * program_.terms()[t].weight;
      const double* local = workspace_.local_hessian[t].data();
      for (size_t e = 0; e < term_targets_[t].size(); ++e)
        if (term_targets_[t][e] >= 0) values[term_targets_[t][e]] += w * local[e];
    }
  }
  for (Index k = 0; k < nele; ++k)
    values[k] *= (variableScale(hess_rows_[k]) / scale_) * (variableScale(hess_cols_[k]) / scale_);
  if (num_wrench_)  // λ_r ∂²(w_r / F)/∂x̃_i∂x̃_j for w_r ∋ coefficient · x_i x_j
    for (const BilinearEntry& e : program_.bilinearWrench())
      values[hessianIndex(e.i, e.j)] += lambda_in[wrenchRow() + e.row] * e.coefficient * (e.i == e.j ? 2.0 : 1.0) *
                                        variableScale(e.i) * variableScale(e.j) / scale_;
  for (int j = 0; j < num_cones_; ++j) {
    const ForceBlock& force = program_.forces()[cone_forces_[j]];
    const int o = force.offset;
    const Matrix3d Hg = coneHessian(force, Vector3d(xs[o], xs[o + 1], xs[o + 2]));
    if (!Hg.allFinite()) return false;
    const double l = lambda_in[coneRow() + j];
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c <= r; ++c)
        if (Hg(r, c) != 0.0) values[hessianIndex(o + r, o + c)] += l * Hg(r, c);
  }
  return true;
}

bool IpoptProgram::coneValue(const ForceBlock& force, const double* f, double& value) const {
  const double mu = force.friction;
  if (cone_form == ConeForm::quotient) {
    if (!(f[2] > 0)) return false;
    value = mu * f[2] - (f[0] * f[0] + f[1] * f[1]) / (mu * f[2]);
  } else {
    const double r = std::sqrt(f[0] * f[0] + f[1] * f[1] + mu * mu * f[2] * f[2]);
    if (!(r > 0)) return false;
    value = std::sqrt(2.0) * mu * f[2] - r;
  }
  return true;
}

Vector3d IpoptProgram::coneGradient(const ForceBlock& force, const Vector3d& f) const {
  const double mu = force.friction;
  if (cone_form == ConeForm::quotient) {
    const double d = mu * f.z();
    return Vector3d(-2 * f.x() / d, -2 * f.y() / d, mu + f.head<2>().squaredNorm() / (d * f.z()));
  }
  const Vector3d v(f.x(), f.y(), mu * f.z());
  const double r = v.norm();
  return Vector3d(-v.x() / r, -v.y() / r, std::sqrt(2.0) * mu - mu * v.z() / r);
}

Matrix3d IpoptProgram::coneHessian(const ForceBlock& force, const Vector3d& f) const {
  const double mu = force.friction;
  Matrix3d H = Matrix3d::Zero();
  if (cone_form == ConeForm::quotient) {
    // −2/(μ fz) on (fx, fy); 2 f_t/(μ fz²) across; −2||f_t||²/(μ fz³) on fz.
    const double d = mu * f.z();
    H(0, 0) = H(1, 1) = -2 / d;
    H(2, 0) = H(0, 2) = 2 * f.x() / (d * f.z());
    H(2, 1) = H(1, 2) = 2 * f.y() / (d * f.z());
    H(2, 2) = -2 * f.head<2>().squaredNorm() / (d * f.z() * f.z());
    return H;
  }
  // g = √2 μ fz − ||D f|| with D = diag(1, 1, μ): ∇²g = −D (I − v̂v̂ᵀ) D / ||v||.
  const Vector3d d(1.0, 1.0, mu);
  const Vector3d v = d.asDiagonal() * f;
  const double r = v.norm();
  const Vector3d vh = v / r;
  return -(d.asDiagonal() * (Matrix3d::Identity() - vh * vh.transpose()) * d.asDiagonal()) / r;
}

int IpoptProgram::hessianIndex(int row, int col) const {
  if (row < col) std::swap(row, col);
  const std::vector<std::pair<int, int>>& entries = hess_by_row_[static_cast<size_t>(row)];
  const auto at = std::lower_bound(entries.begin(), entries.end(), std::make_pair(col, -1));
  return at != entries.end() && at->first == col ? at->second : -1;
}

bool IpoptProgram::intermediate_callback(Ipopt::AlgorithmMode mode, Index, Number, Number inf_pr,
                                         Number inf_du, Number mu, Number, Number, Number, Number, Index,
                                         const Ipopt::IpoptData* data,
                                         Ipopt::IpoptCalculatedQuantities*) {
  if (!on_iterate || mode != Ipopt::RegularMode || !data || !IsValid(data->curr())) return true;
  // Without fixed variables Ipopt's internal x is the TNLP's x, in order.
  const auto* x_internal = dynamic_cast<const Ipopt::DenseVector*>(Ipopt::GetRawPtr(data->curr()->x()));
  if (!x_internal || x_internal->Dim() != n_) return true;
  return !on_iterate(x_internal->ExpandedValues(), mu, inf_pr, inf_du);
}

void IpoptProgram::finalize_solution(Ipopt::SolverReturn s, Index n, const Number* xs,
                                     const Number* z_l, const Number*, Index m, const Number*,
                                     const Number* lambda_out, Number,
                                     const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) {
  status = s;
  x = Eigen::Map<const VectorXd>(xs, n);
  z_lower = Eigen::Map<const VectorXd>(z_l, n);
  lambda = Eigen::Map<const VectorXd>(lambda_out, m);
}

}  // namespace forcedist::plugins
