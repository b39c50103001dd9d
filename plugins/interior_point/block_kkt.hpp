#pragma once
// The Newton system of the interior-point method, solved by its structure:
//
//   [ K  Aᵀ ] [dx]   [rx]      K = block-diagonal (one block per contact and
//   [ A  0  ] [dy] = [ry]      the auxiliaries tied to it), A = the wrench rows
//                              plus the terms' equality rows (few).
//
// Each block is factored on its own (K_b = L_b L_bᵀ), Z_b = L_b⁻¹ A_bᵀ, and
// only the small Schur complement S = Σ Z_bᵀ Z_b couples the blocks, so the
// cost grows linearly with the number of contacts. (Fixed-size blocks keep
// [K_b; A_b] in one matrix, T, and one partial Cholesky leaves L_b, Z_bᵀ and
// −Z_bᵀ Z_b in it.) Storage is sized once by setup(); factor() and solve()
// allocate nothing.
#include <type_traits>
#include <vector>

#include "forcedist/types.hpp"

namespace forcedist::plugins {

/// Groups variables that interact (a Hessian entry, an inequality row, the
/// same contact) with union–find; each group becomes one block.
class VariablePartition {
 public:
  explicit VariablePartition(int n);
  void join(int a, int b);
  /// Groups in order of their smallest variable; each group sorted.
  std::vector<std::vector<int>> groups();

 private:
  int find(int a);
  std::vector<int> parent_;
};

/// The block sizes with fixed-size kernels (with the 6 wrench rows): a point
/// contact (3), a four-vertex polygon (12), and one with cop_margin's two
/// auxiliaries (14).
constexpr int kFixedSizes[] = {3, 12, 14};
inline bool hasFixedKernel(int size) {
  for (int n : kFixedSizes)
    if (n == size) return true;
  return false;
}

/// Calls f(std::integral_constant<int, N>) when `size` is one of kFixedSizes;
/// false otherwise (the caller takes its dynamic-size path).
template <class F>
bool withFixedSize(int size, F&& f) {
  switch (size) {
    case kFixedSizes[0]: f(std::integral_constant<int, kFixedSizes[0]>{}); return true;
    case kFixedSizes[1]: f(std::integral_constant<int, kFixedSizes[1]>{}); return true;
    case kFixedSizes[2]: f(std::integral_constant<int, kFixedSizes[2]>{}); return true;
    default: return false;
  }
}

class BlockKkt {
 public:
  struct Block {
    std::vector<int> vars;  ///< global indices, sorted
    MatrixXd K;             ///< dynamic-size blocks: n_b × n_b; its lower triangle holds L_b after factor()
    MatrixXd At;            ///< n_b × m: the block's columns of A, transposed
    MatrixXd Z;             ///< L_b⁻¹ A_bᵀ, so that A_b K_b⁻¹ A_bᵀ = Zᵀ Z (dynamic-size blocks)
    /// Fixed-size blocks: [K_b; A_b] factored in place, L_b above Zᵀ (n_b + m square).
    MatrixXd T;
    VectorXd v;             ///< scratch for one right-hand side
    VectorXd inv_diag;      ///< 1 / diag(L_b) (fixed-size kernels)
    /// Factored by a fixed-size kernel (sizes 3, 12 and 14 with the 6 wrench
    /// rows: a point, four vertices, four vertices with cop_margin's
    /// auxiliaries), else by Eigen's dynamic-size one.
    bool fixed_size = false;
    /// Where K_b is assembled before factor(): T's top-left corner or K.
    Eigen::Ref<MatrixXd> matrix() {
      const Eigen::Index nb = static_cast<Eigen::Index>(vars.size());
      if (fixed_size) return T.topLeftCorner(nb, nb);
      return K;
    }
  };

  void setup(const std::vector<std::vector<int>>& groups, int num_variables, int num_rows);
  int numBlocks() const { return static_cast<int>(blocks_.size()); }
  Block& block(int b) { return blocks_[b]; }
  const Block& block(int b) const { return blocks_[b]; }
  /// Which block variable i is in, and where.
  int blockOf(int i) const { return block_of_[i]; }
  int positionOf(int i) const { return position_of_[i]; }

  /// Factors every K_b (+ primal_reg·I) and S (+ dual_reg·I, + soft on the
  /// 6 wrench rows). False when a pivot is not positive (the caller raises
  /// the regularisation).
  bool factor(double primal_reg, double dual_reg, double soft = 0.0);
  /// Solves K dx + Aᵀdy = rx, A dx − (dual_reg + soft) dy = ry for (dx, dy).
  void solve(const VectorXd& rx, const VectorXd& ry, VectorXd& dx, VectorXd& dy);

 private:
  std::vector<Block> blocks_;
  std::vector<int> block_of_, position_of_;
  MatrixXd S_;
  VectorXd g_, s_inv_diag_;
};

}  // namespace forcedist::plugins
