#pragma once
// Σ_i ‖G_i v_i‖² over blocks v_i of a term's local variables, with G_i at
// most 3 rows: the linear-quadratic part the built-in terms share (the
// moment about an effort point of vertex forces, a load-weighted CoP
// offset). Its Hessian, 2 Σ G_iᵀG_i, is constant and kept from setup. A term
// plugin may use it as the built-in terms do.
#include <utility>
#include <vector>

#include "forcedist/term_hessian.hpp"
#include "forcedist/types.hpp"

namespace forcedist {

class SquaredMaps {
 public:
  using Map = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, Eigen::Dynamic>;

  /// One block: ‖G v‖² with v = x_local.segment(offset, G.cols()).
  void add(int offset, Map G) {
    Block b{offset, std::move(G), MatrixXd()};
    b.hessian = 2.0 * b.G.transpose() * b.G;
    blocks_.push_back(std::move(b));
  }
  bool empty() const { return blocks_.empty(); }
  /// Each block's variables, all pairs: where its Hessian 2 GᵀG may be non-zero.
  void addPattern(std::vector<std::pair<int, int>>& entries) const {
    for (const Block& b : blocks_)
      for (Eigen::Index r = 0; r < b.G.cols(); ++r)
        for (Eigen::Index c = 0; c <= r; ++c)
          entries.emplace_back(b.offset + static_cast<int>(r), b.offset + static_cast<int>(c));
  }

  /// Adds the blocks' value; writes their parts of the gradient and Hessian
  /// (zeroed by the caller). Real-time path: no allocation.
  void eval(const VectorXd& x, double& value, VectorXd* gradient, TermHessian* hessian) const {
    for (const Block& b : blocks_) {
      const int n = static_cast<int>(b.G.cols());
      const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1> y = b.G * x.segment(b.offset, n);
      value += y.squaredNorm();
      if (gradient) gradient->segment(b.offset, n).noalias() = 2.0 * b.G.transpose() * y;
      if (hessian) hessian->block(b.offset, b.offset, n, n) = b.hessian;
    }
  }

 private:
  struct Block {
    int offset;
    Map G;
    MatrixXd hessian;
  };
  std::vector<Block> blocks_;
};

}  // namespace forcedist
