#include "block_kkt.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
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
    b.Y = MatrixXd::Zero(nb, m);
    b.v = VectorXd::Zero(nb);
    for (int k = 0; k < nb; ++k) {
      block_of_[vars[k]] = static_cast<int>(blocks_.size());
      position_of_[vars[k]] = k;
    }
    blocks_.push_back(std::move(b));
  }
  S_ = MatrixXd::Zero(m, m);
  g_ = VectorXd::Zero(m);
}

bool BlockKkt::factor(double primal_reg, double dual_reg, double soft) {
  S_.setZero();
  for (Block& b : blocks_) {
    b.K.diagonal().array() += primal_reg;
    // In place: L_b overwrites the lower triangle of K_b, nothing is allocated.
    Eigen::LLT<Eigen::Ref<MatrixXd>> llt(b.K);
    if (llt.info() != Eigen::Success) return false;
    b.Y = b.At;
    llt.solveInPlace(b.Y);
    S_.noalias() += b.At.transpose() * b.Y;
  }
  S_.diagonal().array() += dual_reg;
  S_.diagonal().head(std::min<Eigen::Index>(6, S_.rows())).array() += soft;
  Eigen::LLT<Eigen::Ref<MatrixXd>> llt(S_);
  return llt.info() == Eigen::Success;
}

void BlockKkt::solve(const VectorXd& rx, const VectorXd& ry, VectorXd& dx, VectorXd& dy) {
  // dx_b = K_b⁻¹ (rx_b − A_bᵀ dy) and Σ A_b dx_b = ry give S dy = Σ A_b K_b⁻¹ rx_b − ry.
  g_ = -ry;
  for (Block& b : blocks_) {
    for (size_t k = 0; k < b.vars.size(); ++k) b.v[k] = rx[b.vars[k]];
    b.K.triangularView<Eigen::Lower>().solveInPlace(b.v);
    b.K.triangularView<Eigen::Lower>().adjoint().solveInPlace(b.v);
    g_.noalias() += b.At.transpose() * b.v;
  }
  dy = g_;
  S_.triangularView<Eigen::Lower>().solveInPlace(dy);
  S_.triangularView<Eigen::Lower>().adjoint().solveInPlace(dy);
  for (Block& b : blocks_) {
    b.v.noalias() -= b.Y * dy;
    for (size_t k = 0; k < b.vars.size(); ++k) dx[b.vars[k]] = b.v[k];
  }
}

}  // namespace forcedist::plugins
