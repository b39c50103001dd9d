#pragma once
// A term's Hessian in its local variables, stored as dense blocks on its
// diagonal: one per run of local variables that the term's hessianPattern()
// couples. A term over many contacts that do not interact (ankle effort,
// force norm) has one block per contact, so memory grows with the sum of the
// blocks' squares — linearly in the number of contacts — and never with the
// square of the term's whole local vector.
//
// Terms write it as they would a dense matrix, in local indices:
// H(i, j), H.block(row, col, rows, cols), H.block<R, C>(row, col). Every
// entry written must lie in one block (the pattern declared it); a write
// elsewhere lands in a scratch area, is lost, and marks the Hessian
// (wroteOutside()), which makes TermBinding::eval fail: a term that writes
// where it did not declare is caught instead of read wrong.
#include <utility>
#include <vector>

#include "forcedist/types.hpp"

namespace forcedist {

class TermHessian {
 public:
  using Pattern = std::vector<std::pair<int, int>>;
  /// A dense block: local variables [offset, offset + size).
  struct Range {
    int offset = 0;
    int size = 0;
    int storage = 0;  ///< index of its (0, 0) entry in data(); column-major, size × size
  };
  using View = Eigen::Map<MatrixXd, 0, Eigen::OuterStride<>>;
  template <int R, int C>
  using FixedView = Eigen::Map<Eigen::Matrix<double, R, C>, 0, Eigen::OuterStride<>>;
  /// The largest fixed-size view (block<R, C>) a term may ask for.
  static constexpr int kLargestFixedView = 16;

  TermHessian() = default;
  /// The blocks that hold every entry of `pattern` (pairs of local indices,
  /// either triangle) over `local_size` variables: variables the pattern
  /// couples, directly or through others, share a block, and a block spans
  /// the run from its smallest to its largest variable. Setup only; throws
  /// std::out_of_range for an entry outside [0, local_size).
  TermHessian(int local_size, const Pattern& pattern);

  int localSize() const { return local_size_; }
  const std::vector<Range>& ranges() const { return ranges_; }
  /// The block holding local variable i, or -1 (no entry of its row is declared).
  int blockOf(int i) const { return block_of_[static_cast<size_t>(i)]; }
  /// Index in data() of entry (i, j), or -1 when it is in no block.
  int storageIndex(int i, int j) const;
  /// Σ size²: the number of entries stored.
  int storageSize() const { return storage_size_; }
  const double* data() const { return data_.data(); }

  /// Entry (i, j) (a reference into its block; outside the blocks a scratch entry, see above).
  double& operator()(int i, int j);
  /// Entry (i, j); 0 outside the blocks.
  double coeff(int i, int j) const;
  /// The rows × cols sub-matrix at (row, col), which must lie in one block.
  View block(int row, int col, int rows, int cols);
  template <int R, int C>
  FixedView<R, C> block(int row, int col) {
    static_assert(R <= kLargestFixedView && C <= kLargestFixedView, "ask for a dynamic-size block");
    const Corner at = locate(row, col, R, C);
    return FixedView<R, C>(at.entry, R, C, Eigen::OuterStride<>(at.stride));
  }

  /// Zeroes every block and clears wroteOutside() (what doEval does first).
  void setZero();
  /// Every stored entry set to v (a derivative check's "unwritten" marker).
  void setConstant(double v);
  bool allFinite() const;
  /// True when a write since the last setZero()/setConstant() fell outside the blocks.
  bool wroteOutside() const { return wrote_outside_; }
  /// The whole localSize()² matrix (tests and small programs only: it allocates).
  MatrixXd toDense() const;

 private:
  friend class TermBinding;  // clears wrote_outside_ before each eval
  /// Where the (row, col) corner of a rows × cols view lies, and the view's
  /// stride: in its block, or the scratch area when it is not inside one.
  struct Corner {
    double* entry;
    int stride;
    bool outside;
  };
  Corner locate(int row, int col, int rows, int cols);

  int local_size_ = 0;
  int storage_size_ = 0;
  std::vector<Range> ranges_;
  std::vector<int> block_of_;
  std::vector<double> data_;  ///< the blocks, then the scratch area
  int scratch_size_ = 0;      ///< the scratch area is scratch_size_ × scratch_size_
  bool wrote_outside_ = false;
};

}  // namespace forcedist
