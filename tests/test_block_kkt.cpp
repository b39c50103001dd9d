// interior_point's block KKT solver on its own, against a dense solve of the
// same system.
#include <gtest/gtest.h>

#include <random>

#include "block_kkt.hpp"

using namespace forcedist;
using forcedist::plugins::BlockKkt;

namespace {

/// Variables 0 … n−1 split into groups of the given sizes, interleaved (a
/// block's variables need not be contiguous).
std::vector<std::vector<int>> interleavedGroups(const std::vector<int>& sizes) {
  std::vector<std::vector<int>> groups(sizes.size());
  std::vector<int> left = sizes;
  int next = 0;
  for (bool any = true; any;) {
    any = false;
    for (size_t g = 0; g < sizes.size(); ++g)
      if (left[g] > 0) {
        groups[g].push_back(next++);
        --left[g];
        any = true;
      }
  }
  return groups;
}

/// Assembles random SPD blocks and A into `kkt` and the same system densely;
/// returns how far the block solution is from satisfying the dense one.
double blockSolveError(const std::vector<int>& sizes, int m, std::mt19937& rng, double primal_reg, double dual_reg,
                       double soft) {
  std::normal_distribution<double> g;
  const auto groups = interleavedGroups(sizes);
  int n = 0;
  for (int s : sizes) n += s;
  BlockKkt kkt;
  kkt.setup(groups, n, m);
  MatrixXd K = MatrixXd::Zero(n, n), A(m, n);
  for (int i = 0; i < m; ++i)
    for (int j = 0; j < n; ++j) A(i, j) = g(rng);
  for (int b = 0; b < kkt.numBlocks(); ++b) {
    BlockKkt::Block& block = kkt.block(b);
    const int nb = static_cast<int>(block.vars.size());
    MatrixXd M(nb, nb);
    for (int i = 0; i < nb; ++i)
      for (int j = 0; j < nb; ++j) M(i, j) = g(rng);
    const MatrixXd Kb = M * M.transpose() + 0.1 * MatrixXd::Identity(nb, nb);
    block.matrix() = Kb;
    for (int i = 0; i < nb; ++i) {
      for (int j = 0; j < nb; ++j) K(block.vars[i], block.vars[j]) = Kb(i, j);
      block.At.row(i) = A.col(block.vars[i]).transpose();
    }
  }
  if (!kkt.factor(primal_reg, dual_reg, soft)) return std::numeric_limits<double>::infinity();
  VectorXd rx(n), ry(m), dx(n), dy(m);
  for (int i = 0; i < n; ++i) rx[i] = g(rng);
  for (int i = 0; i < m; ++i) ry[i] = g(rng);
  kkt.solve(rx, ry, dx, dy);
  // (K + δ_p I) dx + Aᵀ dy = rx;  A dx − (δ_d + soft on the 6 wrench rows) dy = ry.
  VectorXd dual = VectorXd::Constant(m, dual_reg);
  dual.head(std::min(6, m)).array() += soft;
  const VectorXd r1 = K * dx + primal_reg * dx + A.transpose() * dy - rx;
  const VectorXd r2 = A * dx - dual.cwiseProduct(dy) - ry;
  return std::max(r1.cwiseAbs().maxCoeff(), r2.cwiseAbs().maxCoeff()) /
         std::max({1.0, dx.cwiseAbs().maxCoeff(), dy.cwiseAbs().maxCoeff()});
}

}  // namespace

// Block sizes with fixed-size kernels (3, 12, 14 beside 6 rows) and without
// (5, 1, 20, an 8-vertex foot with cop_margin's auxiliaries 26, 100; or any
// size beside 8 rows), with and without regularisation.
TEST(BlockKkt, SolvesTheSameSystemAsADenseSolve) {
  std::mt19937 rng(5);
  for (int m : {6, 8}) {
    for (const std::vector<int>& sizes :
         {std::vector<int>{3, 12, 14, 5}, std::vector<int>{12, 12}, std::vector<int>{1, 20, 3, 3, 14},
          std::vector<int>{26, 100, 12}}) {
      for (double reg : {0.0, 1e-10, 1e-4}) {
        SCOPED_TRACE("m " + std::to_string(m) + ", reg " + std::to_string(reg));
        EXPECT_LT(blockSolveError(sizes, m, rng, reg, reg, 0.0), 1e-9);
        EXPECT_LT(blockSolveError(sizes, m, rng, reg, reg, 1.0), 1e-9);
      }
    }
  }
}

TEST(BlockKkt, RefusesABlockThatIsNotPositiveDefinite) {
  for (int m : {6, 8}) {
    for (int size : {3, 12, 5, 100}) {
      SCOPED_TRACE("m " + std::to_string(m) + ", size " + std::to_string(size));
      BlockKkt kkt;
      std::vector<int> vars(static_cast<size_t>(size));
      for (int i = 0; i < size; ++i) vars[static_cast<size_t>(i)] = i;
      kkt.setup({vars}, size, m);
      BlockKkt::Block& block = kkt.block(0);
      MatrixXd Kb = MatrixXd::Identity(size, size);
      Kb(size - 1, size - 1) = -1;
      block.matrix() = Kb;
      block.At.setOnes();
      EXPECT_FALSE(kkt.factor(0.0, 0.0));
    }
  }
}
