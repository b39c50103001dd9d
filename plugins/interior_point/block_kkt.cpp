#include "block_kkt.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <numeric>

namespace forcedist::plugins {

VariablePartition::VariablePartition(int n) : parent_(n) {
  std::iota(parent_.begin(), parent_.end(), 0);
}

int VariablePartition::find(int a) {
  while (parent_[a] != a) a = parent_[a] = parent_[parent_[a]];
  return a;
}

void VariablePartition::join(int a, int b) {
  a = find(a);
  b = find(b);
  if (a != b) parent_[std::max(a, b)] = std::min(a, b);
}

std::vector<std::vector<int>> VariablePartition::groups() {
  std::vector<std::vector<int>> out;
  std::vector<int> index(parent_.size(), -1);
  for (int i = 0; i < static_cast<int>(parent_.size()); ++i) {
    const int root = find(i);
    if (index[root] < 0) {
      index[root] = static_cast<int>(out.size());
      out.emplace_back();
    }
    out[index[root]].push_back(i);
  }
  return out;
}

void BlockKkt::setup(const std::vector<std::vector<int>>& groups, int n, int m) {
  blocks_.clear();
  block_of_.assign(n, -1);
  position_of_.assign(n, -1);
  for (const std::vector<int>& vars : groups) {
    Block b;
    b.vars = vars;
    const int nb = static_cast<int>(vars.size());
    b.fixed_size = m == 6 && hasFixedKernel(nb);
    if (!b.fixed_size) b.K = MatrixXd::Zero(nb, nb);
    b.At = MatrixXd::Zero(nb, m);
    if (!b.fixed_size) b.Z = MatrixXd::Zero(nb, m);
    b.v = VectorXd::Zero(nb);
    b.inv_diag = VectorXd::Zero(nb);
    if (b.fixed_size) b.T = MatrixXd::Zero(nb + m, nb + m);
    for (int k = 0; k < nb; ++k) {
      block_of_[vars[k]] = static_cast<int>(blocks_.size());
      position_of_[vars[k]] = k;
    }
    blocks_.push_back(std::move(b));
  }
  S_ = MatrixXd::Zero(m, m);
  s_inv_diag_ = VectorXd::Zero(m);
  g_ = VectorXd::Zero(m);
}

namespace {

// Fixed-size kernels for the common block sizes (kFixedSizes) with the 6
// wrench rows, and for S. A block factors the augmented matrix [K_b; A_b]
// (R = N + M rows, column-major, lower triangle) by N steps of right-looking
// Cholesky: its first N columns become L_b above Z_bᵀ = A_b L_b⁻ᵀ, and the
// trailing M × M block −Z_bᵀ Z_b. One kernel does what a Cholesky, the forward
// substitution of A_bᵀ and the product ZᵀZ did, in contiguous column
// operations with compile-time bounds that the compiler unrolls and
// vectorises (Eigen's general triangular-solve and GEMM paths cost more in
// set-up than in arithmetic at these sizes). With N = R it is a plain Cholesky.
template <int N, int R>
bool partialCholesky(double* T, double* inv_diag) {
#pragma GCC unroll 14
  for (int j = 0; j < N; ++j) {
    double* cj = T + R * j;
    if (!(cj[j] > 0)) return false;
    const double d = std::sqrt(cj[j]), inv = 1.0 / d;
    cj[j] = d;
    inv_diag[j] = inv;
#pragma GCC unroll 20
    for (int i = j + 1; i < R; ++i) cj[i] *= inv;
#pragma GCC unroll 20
    for (int c = j + 1; c < R; ++c) {
      double* cc = T + R * c;
      const double l = cj[c];
#pragma GCC unroll 20
      for (int i = c; i < R; ++i) cc[i] -= l * cj[i];
    }
  }
  return true;
}

// Forward elimination of v (R entries) through the first N columns of the
// factor: v[0, N) becomes L⁻¹ v[0, N) and v[N, R) loses Z_bᵀ of it. In column
// form: after each unknown the updates of the others are independent.
template <int N, int R>
void eliminateForward(const double* T, const double* inv_diag, double* v) {
#pragma GCC unroll 14
  for (int k = 0; k < N; ++k) {
    const double t = v[k] * inv_diag[k];
    v[k] = t;
#pragma GCC unroll 20
    for (int i = k + 1; i < R; ++i) v[i] -= T[i + R * k] * t;
  }
}

// Back substitution with the factor's transpose: x[N, R) known, x[0, N)
// holding the right-hand side on entry and L⁻ᵀ (x[0, N) − Z_b x[N, R)) on exit.
template <int N, int R>
void substituteBackward(const double* T, const double* inv_diag, double* x) {
#pragma GCC unroll 14
  for (int k = N - 1; k >= 0; --k) {
    double t = x[k];
#pragma GCC unroll 20
    for (int i = k + 1; i < R; ++i) t -= T[i + R * k] * x[i];
    x[k] = t * inv_diag[k];
  }
}

template <int N, int M>
bool factorFixed(BlockKkt::Block& b, double primal_reg, MatrixXd& S) {
  constexpr int R = N + M;
  double* T = b.T.data();  // K_b assembled in its top-left corner
  const double* At = b.At.data();
  for (int j = 0; j < N; ++j) {
    T[j + R * j] += primal_reg;
    for (int c = 0; c < M; ++c) T[N + c + R * j] = At[j + N * c];
  }
  for (int j = N; j < R; ++j)
    for (int i = j; i < R; ++i) T[i + R * j] = 0.0;
  if (!partialCholesky<N, R>(T, b.inv_diag.data())) return false;
  // S += Z_bᵀ Z_b, lower triangle (all that the factorisation of S reads).
  for (int j = 0; j < M; ++j)
    for (int i = j; i < M; ++i) S(i, j) -= T[N + i + R * (N + j)];
  return true;
}

// v = L⁻¹ rx_b and g += Z_bᵀ v: [rx_b; 0] eliminated through the augmented factor.
template <int N, int M>
void forwardFixed(BlockKkt::Block& b, const VectorXd& rx, VectorXd& g) {
  double v[N + M];
  for (int k = 0; k < N; ++k) v[k] = rx[b.vars[k]];
  for (int c = 0; c < M; ++c) v[N + c] = 0.0;
  eliminateForward<N, N + M>(b.T.data(), b.inv_diag.data(), v);
  for (int k = 0; k < N; ++k) b.v[k] = v[k];
  for (int c = 0; c < M; ++c) g[c] -= v[N + c];
}

// dx_b = L⁻ᵀ (v − Z_b dy) = K_b⁻¹ (rx_b − A_bᵀ dy).
template <int N, int M>
void backwardFixed(BlockKkt::Block& b, const VectorXd& dy, VectorXd& dx) {
  double x[N + M];
  for (int k = 0; k < N; ++k) x[k] = b.v[k];
  for (int c = 0; c < M; ++c) x[N + c] = dy[c];
  substituteBackward<N, N + M>(b.T.data(), b.inv_diag.data(), x);
  for (int k = 0; k < N; ++k) dx[b.vars[k]] = x[k];
}

}  // namespace

bool BlockKkt::factor(double primal_reg, double dual_reg, double soft) {
  S_.setZero();
  for (Block& b : blocks_) {
    bool ok = true;
    if (b.fixed_size && withFixedSize(static_cast<int>(b.vars.size()), [&](auto n) { ok = factorFixed<n, 6>(b, primal_reg, S_); })) {
      if (!ok) return false;
      continue;
    }
    b.K.diagonal().array() += primal_reg;
    // In place: L_b overwrites the lower triangle of K_b, nothing is allocated.
    Eigen::LLT<Eigen::Ref<MatrixXd>> llt(b.K);
    if (llt.info() != Eigen::Success) return false;
    b.Z = b.At;
    b.K.triangularView<Eigen::Lower>().solveInPlace(b.Z);
    S_.noalias() += b.Z.transpose() * b.Z;
  }
  S_.diagonal().array() += dual_reg;
  S_.diagonal().head(std::min<Eigen::Index>(6, S_.rows())).array() += soft;
  if (S_.rows() == 6) {
    return partialCholesky<6, 6>(S_.data(), s_inv_diag_.data());
  }
  Eigen::LLT<Eigen::Ref<MatrixXd>> llt(S_);
  return llt.info() == Eigen::Success;
}

void BlockKkt::solve(const VectorXd& rx, const VectorXd& ry, VectorXd& dx, VectorXd& dy) {
  // dx_b = K_b⁻¹ (rx_b − A_bᵀ dy) and Σ A_b dx_b = ry give S dy = Σ A_b K_b⁻¹ rx_b − ry.
  g_ = -ry;
  for (Block& b : blocks_) {
    if (b.fixed_size && withFixedSize(static_cast<int>(b.vars.size()), [&](auto n) { forwardFixed<n, 6>(b, rx, g_); })) continue;
    for (size_t k = 0; k < b.vars.size(); ++k) b.v[k] = rx[b.vars[k]];
    b.K.triangularView<Eigen::Lower>().solveInPlace(b.v);
    g_.noalias() += b.Z.transpose() * b.v;
  }
  dy = g_;
  if (S_.rows() == 6) {
    eliminateForward<6, 6>(S_.data(), s_inv_diag_.data(), dy.data());
    substituteBackward<6, 6>(S_.data(), s_inv_diag_.data(), dy.data());
  } else {
    S_.triangularView<Eigen::Lower>().solveInPlace(dy);
    S_.triangularView<Eigen::Lower>().adjoint().solveInPlace(dy);
  }
  for (Block& b : blocks_) {
    if (b.fixed_size && withFixedSize(static_cast<int>(b.vars.size()), [&](auto n) { backwardFixed<n, 6>(b, dy, dx); })) continue;
    b.v.noalias() -= b.Z * dy;
    b.K.triangularView<Eigen::Lower>().adjoint().solveInPlace(b.v);
    for (size_t k = 0; k < b.vars.size(); ++k) dx[b.vars[k]] = b.v[k];
  }
}

}  // namespace forcedist::plugins
