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
    b.K = MatrixXd::Zero(nb, nb);
    b.At = MatrixXd::Zero(nb, m);
    b.Z = MatrixXd::Zero(nb, m);
    b.v = VectorXd::Zero(nb);
    b.inv_diag = VectorXd::Zero(nb);
    b.fixed_size = m == 6 && hasFixedKernel(nb);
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
// wrench rows. Plain loops with
// compile-time bounds: the compiler unrolls them, where Eigen's general
// triangular-solve and GEMM paths cost more in set-up than in arithmetic.
template <int N>
bool choleskyInPlace(double* K) {  // column-major, lower triangle
  for (int j = 0; j < N; ++j) {
    double d = K[j + N * j];
    for (int k = 0; k < j; ++k) d -= K[j + N * k] * K[j + N * k];
    if (!(d > 0)) return false;
    d = std::sqrt(d);
    K[j + N * j] = d;
    const double inv = 1.0 / d;
    for (int i = j + 1; i < N; ++i) {
      double v = K[i + N * j];
      for (int k = 0; k < j; ++k) v -= K[i + N * k] * K[j + N * k];
      K[i + N * j] = v * inv;
    }
  }
  return true;
}

// L⁻¹ (forward) and L⁻ᵀ (backward) applied to the M columns of Y
// (column-major N × M), the diagonal inverted once. Several columns: row by
// row, the inner loops across the independent columns. One column: in column
// form, so that after each unknown the updates of the others are independent
// and the dependent chain per row is one multiply-add rather than a dot product.
template <int N, int M>
void forwardWithFactor(const double* L, const double* inv_diag, double* Y) {
  if constexpr (M == 1) {
    for (int k = 0; k < N; ++k) {
      const double t = Y[k] * inv_diag[k];
      Y[k] = t;
      for (int i = k + 1; i < N; ++i) Y[i] -= L[i + N * k] * t;
    }
  } else {
    for (int i = 0; i < N; ++i) {
      double t[M];
      for (int c = 0; c < M; ++c) t[c] = Y[i + N * c];
      for (int k = 0; k < i; ++k) {
        const double l = L[i + N * k];
        for (int c = 0; c < M; ++c) t[c] -= l * Y[k + N * c];
      }
      for (int c = 0; c < M; ++c) Y[i + N * c] = t[c] * inv_diag[i];
    }
  }
}

template <int N>
void backwardWithFactor(const double* L, const double* inv_diag, double* y) {
  for (int k = N - 1; k >= 0; --k) {
    const double t = y[k] * inv_diag[k];
    y[k] = t;
    for (int i = 0; i < k; ++i) y[i] -= L[k + N * i] * t;
  }
}

// (L Lᵀ)⁻¹ y.
template <int N>
void solveWithFactor(const double* L, const double* inv_diag, double* y) {
  forwardWithFactor<N, 1>(L, inv_diag, y);
  backwardWithFactor<N>(L, inv_diag, y);
}

template <int N, int M>
bool factorFixed(BlockKkt::Block& b, double primal_reg, MatrixXd& S_storage) {
  double* K = b.K.data();
  for (int i = 0; i < N; ++i) K[i + N * i] += primal_reg;
  if (!choleskyInPlace<N>(K)) return false;
  for (int i = 0; i < N; ++i) b.inv_diag[i] = 1.0 / K[i + N * i];
  // Half the work of K⁻¹ A_bᵀ: only the forward substitution, then S += ZᵀZ.
  b.Z = b.At;
  forwardWithFactor<N, M>(K, b.inv_diag.data(), b.Z.data());
  Eigen::Map<const Eigen::Matrix<double, N, M>> Z(b.Z.data());
  Eigen::Map<Eigen::Matrix<double, M, M>> S(S_storage.data());
  S += Z.transpose().lazyProduct(Z);
  return true;
}

// v = L⁻¹ rx_b and g += Zᵀ v (= A_b K_b⁻¹ rx_b).
template <int N, int M>
void forwardFixed(BlockKkt::Block& b, const VectorXd& rx, VectorXd& g) {
  double* v = b.v.data();
  for (int k = 0; k < N; ++k) v[k] = rx[b.vars[k]];
  forwardWithFactor<N, 1>(b.K.data(), b.inv_diag.data(), v);
  Eigen::Map<const Eigen::Matrix<double, N, M>> Z(b.Z.data());
  Eigen::Map<Eigen::Matrix<double, M, 1>>(g.data()) += Z.transpose().lazyProduct(Eigen::Map<const Eigen::Matrix<double, N, 1>>(v));
}

// dx_b = L⁻ᵀ (v − Z dy) = K_b⁻¹ (rx_b − A_bᵀ dy).
template <int N, int M>
void backwardFixed(BlockKkt::Block& b, const VectorXd& dy, VectorXd& dx) {
  Eigen::Map<const Eigen::Matrix<double, N, M>> Z(b.Z.data());
  Eigen::Matrix<double, N, 1> v = Eigen::Map<const Eigen::Matrix<double, N, 1>>(b.v.data());
  v -= Z.lazyProduct(Eigen::Map<const Eigen::Matrix<double, M, 1>>(dy.data()));
  backwardWithFactor<N>(b.K.data(), b.inv_diag.data(), v.data());
  for (int k = 0; k < N; ++k) dx[b.vars[k]] = v[k];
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
    if (!choleskyInPlace<6>(S_.data())) return false;
    for (int i = 0; i < 6; ++i) s_inv_diag_[i] = 1.0 / S_(i, i);
    return true;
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
    solveWithFactor<6>(S_.data(), s_inv_diag_.data(), dy.data());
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
